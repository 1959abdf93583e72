#pragma once
// Part 3 and 4 of issue 21 as sections of docs/results.md, from rows the tables already
// ran: "Disjoint seed sets" (a setting's verdicts on seeds 0…S−1, on S…2S−1 and pooled,
// and where the two sets disagree) and "Where RDF helps" (one row per domain, model
// class and deployed policy: RDF − DF and True − DF paired by seed, and the verdicts).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/report/verdicts.h"
#include "experiments/reproduce/table_settings.h"

namespace rdfl {

struct SettingRows {
  const TableSetting* setting = nullptr;
  std::vector<nlohmann::json> rows;         // the table's sweep, in cell order
  std::vector<nlohmann::json> second_rows;  // its second seed set (empty if it has none)
};

// The map's row of one setting and deployed policy ("greedy" reads J_train and J_avg, what
// the tables print; "soft" reads the rows' deployed.soft). RDF is at the λ the table kept
// (best mean greedy J(avg)). Fills `json` with the row's numbers and verdicts; returns
// false (and writes nothing) when a row lacks that policy's returns.
bool EvidenceRow(const SettingRows& s, const std::string& deployment, const VerdictThresholds& t,
                 nlohmann::json* json);

// The "Where RDF helps" section; `json` gets its rows (results.json "evidence_map").
std::string EvidenceMapMarkdown(const std::vector<SettingRows>& settings, const VerdictThresholds& t,
                                const std::string& command, nlohmann::json* json);

// The "Disjoint seed sets" section for the settings with a second set; `json` gets, per
// setting id, the three sets' numbers and verdicts and the verdicts the sets disagree on.
std::string SeedSetsMarkdown(const std::vector<SettingRows>& settings, const VerdictThresholds& t,
                             const std::string& command, nlohmann::json* json);

// The verdicts of one setting's rows (RDF: the λ with the best mean J(avg), or `lambda` if
// given) as JSON: numbers, floors and yes/no. Throws NumericalError naming `where` if the
// rows are not one group with DF and RDF.
nlohmann::json VerdictJson(const std::vector<nlohmann::json>& rows, const VerdictThresholds& t,
                           const std::string& where, const double* lambda = nullptr);

}  // namespace rdfl
