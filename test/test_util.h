#pragma once
// Small helpers shared by the tests.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace rdfl::test {

// Runs `command` through the shell; returns its exit status and captures stdout and stderr.
struct CommandResult {
  int status = -1;
  std::string out, err;
};
CommandResult RunCommand(const std::string& command);

// A sweep folder's rows as key -> the row's numbers (θ, J_train, J_avg, per_w, objective;
// wall time and commit excluded), so that two runs can be compared; a key that appears
// twice fails the test.
std::map<std::string, std::string> SweepRowNumbers(const std::string& dir);

// A path under /tmp unique to this test process ("/tmp/rdfl_<pid>_<name>"): ctest runs every
// test case in its own process, so two suites (two checkouts) running at once never share
// a scratch file or folder.
std::string Scratch(const std::string& name);

// Option sets of built-in domains that change their number of reward bases K, as
// (domain, options): a test that loops over the registered domains covers these too.
// (The file domain's K is its rewards.mtx's column count: see domain_defaults_test.cc.)
std::vector<std::pair<std::string, std::vector<std::string>>> BasesVariants();

// The whole content of a file ("" if it cannot be read), and whether a path exists.
std::string ReadText(const std::string& path);
bool Exists(const std::string& path);

// Under ASan + UBSan (the sanitized CI phase, RDFL_SANITIZED) the grids that start the
// binary once per flag or option run every kSanitizedStride-th case: each case runs the same
// parser, so a sample finds what the sanitizers can find, while the normal phase runs every
// case (docs/reliability.md, "Which tests run where").
#ifdef RDFL_SANITIZED
inline constexpr int kSanitizedStride = 5;
#else
inline constexpr int kSanitizedStride = 1;
#endif
// Whether case `index` (counted from 0 within one grid) runs in this build.
inline bool InSanitizedSample(int index) { return index % kSanitizedStride == 0; }

// Runs the rdfl binary with the given argument string.
CommandResult RunRdfl(const std::string& args);

// The CLI's promise for bad input: exit status 2 and exactly one line on stderr, which
// contains `needle` (doctest CHECKs, so a failure names the line that called it).
void CheckOneLineInputError(const CommandResult& r, const std::string& needle);

// The message of the exception `f` throws as type E (fails the test if none).
template <class E, class F>
std::string MessageOf(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception thrown>";
}

}  // namespace rdfl::test
