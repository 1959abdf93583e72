#pragma once
// What a results.jsonl row must hold for resume, plot and select-lambda to use it. A
// row that lacks a field or has the wrong type (another program's JSON, a hand edit) is
// refused with one line naming the file, the line and the field, never read as garbage
// or left to crash a reader later.
#include <nlohmann/json.hpp>
#include <string>

namespace rdfl {

// The version of the rows written now, in every row as "schema". 1 (rows without the
// field, before rdfl kept learning curves): no "history", "restart_objectives", "EUM" or
// per-basis returns "V"; they are read all the same (plot leaves their metrics out and
// says so). 2: those fields added. A row of a later schema (a newer rdfl) is refused.
constexpr int kSweepRowSchema = 2;

// Throws InputError "WHERE: field 'F' …" when `row` is not a sweep row.
void ValidateSweepRow(const nlohmann::json& row, const std::string& where);

}  // namespace rdfl
