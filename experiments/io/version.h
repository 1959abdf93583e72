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

}  // namespace rdfl
