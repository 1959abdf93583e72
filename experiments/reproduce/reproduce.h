#pragma once
// `rdfl reproduce`: the paper's tables and figures from sweeps run by rdfl itself.
// Every experiment is a sweep cached under --cache (keyed by its definition and the
// git commit, resumable), aggregated over seeds, and written to docs/results.md,
// docs/results.json and docs/figures/*.png.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/report/verdicts.h"
#include "experiments/reproduce/table_settings.h"

namespace rdfl {

struct ReproduceOptions {
  // table1 | table2 | table3 | table3-classes | table4 | figures | map | all
  std::string what = "all";
  int seeds = 10;        // seeds of the tables
  int figure_seeds = 3;  // seeds of the sensitivity figures (λ, P(w), points)
  int jobs = 1;
  std::string cache_dir = "build/reproduce";
  std::string docs_dir = "docs";
  // --only: the ids of the table settings to run (results.json "tables" keys: table1_0.25,
  // table3_physics, …); empty: every setting of the target.
  std::vector<std::string> only;
  VerdictThresholds thresholds;  // the practical floor and δ of the verdicts
  void Validate() const;
};

// A sweep's rows (results.jsonl: completion order, which --jobs > 1 varies) in cell
// order, i.e. seed order within each method: what every table and figure reads.
std::vector<nlohmann::json> RowsInCellOrder(std::vector<nlohmann::json> rows);

// Returns the process exit status.
int Reproduce(const ReproduceOptions& options);
// Throws InputError for an --only id that is not a paper table setting, so the CLI can
// refuse it before it creates --docs and --cache.
void CheckOnlyIds(const ReproduceOptions& options);
// The same with another list of table settings than PaperTableSettings(options.seeds):
// tests run every target's code path on a few cheap settings this way.
int Reproduce(const ReproduceOptions& options, const std::vector<TableSetting>& settings);

}  // namespace rdfl
