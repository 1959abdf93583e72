#pragma once
// A sweep row as the flat columns of results.csv: one column per scalar, so that a
// spreadsheet, pandas or R reads the numbers without parsing JSON inside cells. Lists
// (θ, per_w, the optimisation history, the restart objectives) stay in results.jsonl.
//
//  - the domain's options `dir=…`, `bases=3` become columns `domain.dir`, `domain.bases`;
//  - each `--eval-pw` region's J(avg) becomes `J_avg[SPEC]`;
//  - a K-vector preference (w_train for K > 2) is one text column, "0.2/0.3/0.5";
//  - nested objects (shared settings, health, deployed) become dotted names
//    (`shared.iterations`, `health.min_rcond`, `deployed.soft.J_avg`).
// The leading columns are fixed (the cell, its swept settings, its headline numbers);
// the rest follow sorted by name, so every row of one sweep has the same columns.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace rdfl {

using FlatRow = std::vector<std::pair<std::string, nlohmann::json>>;  // column, scalar (or null)

FlatRow FlattenRow(const nlohmann::json& row);

// The columns of `rows` in order of first appearance (FlattenRow's order).
std::vector<std::string> FlatColumns(const std::vector<nlohmann::json>& rows);

// The CSV header and lines; a column a row lacks is an empty field.
std::string CsvHeaderLine(const std::vector<std::string>& columns);
std::string CsvRowLine(const nlohmann::json& row, const std::vector<std::string>& columns);
// The column names of a header line written by CsvHeaderLine (quoted names included).
std::vector<std::string> ParseCsvHeader(const std::string& line);

}  // namespace rdfl
