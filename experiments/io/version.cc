#include "experiments/io/version.h"

#include "rdfl_git_commit.h"  // generated at every build (cmake/WriteGitCommit.cmake)

namespace rdfl {

std::string RdflVersion() { return RDFL_VERSION; }
std::string GitCommit() { return RDFL_GIT_COMMIT; }

nlohmann::json BuildInfo() { return {{"rdfl_version", RdflVersion()}, {"git_commit", GitCommit()}}; }

nlohmann::json& Stamp(nlohmann::json& j) {
  j["rdfl_version"] = RdflVersion();
  j["git_commit"] = GitCommit();
  return j;
}

}  // namespace rdfl
