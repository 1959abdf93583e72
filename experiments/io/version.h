#pragma once
// What built this rdfl: the release version (CMake's project version) and the commit the
// sources were at ("-dirty" with uncommitted changes), stamped into every JSON output so a
// result names the code that produced it.
#include <nlohmann/json.hpp>
#include <string>

namespace rdfl {

std::string RdflVersion();
std::string GitCommit();
// {"rdfl_version": ..., "git_commit": ...}, merged into a JSON object by Stamp().
nlohmann::json BuildInfo();
// Adds rdfl_version and git_commit to `j` (an object) and returns it.
nlohmann::json& Stamp(nlohmann::json& j);

// A document whose keys changed incompatibly (renamed or removed; new keys do not count)
// carries "schema": N, bumped at each such change, with the migration in CHANGELOG.md.
// Sweep rows: kSweepRowSchema (experiments/sweep/row_schema.h). `rdfl gradcheck --json`:
// 2 since one schema covers both planner families (1: no "schema" key; the LQR family's
// document had other keys).
constexpr int kGradcheckJsonSchema = 2;

}  // namespace rdfl
