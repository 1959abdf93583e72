#include "test/test_util.h"
#include "test/test_paths.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/sweep/results_store.h"

namespace rdfl::test {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool Exists(const std::string& path) { return std::filesystem::exists(path); }

namespace {
// A command's captured output file, read and removed.
std::string Slurp(const std::string& path) {
  std::string text = ReadText(path);
  std::remove(path.c_str());
  return text;
}
}  // namespace

CommandResult RunCommand(const std::string& command) {
  static int counter = 0;
  const std::string base = Cat("/tmp/rdfl_test_", ::getpid(), "_", counter++);
  const int raw = std::system((command + " >" + base + ".out 2>" + base + ".err").c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(base + ".out");
  r.err = Slurp(base + ".err");
  return r;
}

std::string Scratch(const std::string& name) { return Cat("/tmp/rdfl_", ::getpid(), "_", name); }

CommandResult RunRdfl(const std::string& args) { return RunCommand(std::string(RDFL_BINARY) + " " + args); }

void CheckOneLineInputError(const CommandResult& r, const std::string& needle) {
  INFO("stderr: ", r.err);
  CHECK(r.status == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(needle) != std::string::npos);
}

std::map<std::string, std::string> SweepRowNumbers(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& row : ResultsStore::ReadRows(dir)) {
    const std::string key = row["key"];
    CHECK_MESSAGE(out.count(key) == 0, "cell ", key, " appears twice in ", dir);
    out[key] =
        nlohmann::json{row["theta"], row["J_train"], row["J_avg"], row["per_w"], row["objective"]}.dump();
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<std::string>>> BasesVariants() {
  return {{"toy", {"bases=3"}}};
}

}  // namespace rdfl::test
