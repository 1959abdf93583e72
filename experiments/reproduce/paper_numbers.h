#pragma once
// The paper's reported numbers (Sharma et al. 2023, Tables 1–3), printed beside ours
// for comparison only: nothing in rdfl is fitted or checked against them.
#include <string>
#include <vector>

namespace rdfl {

struct PaperEntry {
  std::string table, setting, method;
  double J_train, J_train_std, J_avg, J_avg_std;  // std < 0: not reported
  double J_avg_extra = 0.0;                       // Table 2's second region, [.75, 1]
};

inline const std::vector<PaperEntry>& PaperNumbers() {
  static const std::vector<PaperEntry> entries = {
      {"table1", "0.25", "df", -6.4, 1.0, -6.9, 0.9},
      {"table1", "0.25", "mle", -55.4, 0.2, -50.6, 0.1},
      {"table1", "0.25", "rdf", -5.4, 0.7, -5.2, 0.7},
      {"table1", "0.75", "df", 12.4, 0.2, 8.0, 0.9},
      {"table1", "0.75", "mle", -12.2, 0.6, -11.7, 0.2},
      {"table1", "0.75", "rdf", 11.0, 0.2, 10.1, 0.3},
      {"table2", "1", "df", 51.0, -1, -11.0, -1, 5.1},
      {"table2", "1", "mle", 50.0, -1, 224.8, -1, 125.1},
      {"table2", "1", "rdf", 50.0, -1, 225.2, -1, 126.6},
      {"table2", "1", "true", 51.0, -1, 269.9, -1, 154.9},
      {"table3", "0.95", "df", -144.8, 3.3, -158.3, 0.9},
      {"table3", "0.95", "mle", -140.5, 0.6, -155.4, 0.5},
      {"table3", "0.95", "rdf", -140.6, 0.5, -144.0, 3.0},
  };
  return entries;
}

}  // namespace rdfl
