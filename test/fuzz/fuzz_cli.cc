// Fuzz harness: the real command-line parsers of rdfl's commands, called in-process as
// main.cc calls them. The first input byte picks the command, the rest is its argv, one
// argument per line. Every argument a user can type goes through the command's own
// parser, its --config reader and its flag validation; bad input must end in InputError
// (exit 2) or NumericalError (exit 3). Any other exception — what main.cc reports as
// "internal error", exit 4 — or a crash is a finding.
//
// The commands: `sweep` (with --dry-run added: it parses and validates every training flag,
// every axis and the P(w) of each cell, resolves the domains and enumerates the cells, then
// runs nothing), `plot`, `select-lambda`, `merge` and `domains`. train, compare, gradcheck,
// evaluate, export, bench, quadrature and reproduce share sweep's flag parsers
// (train_settings.h, sweep_flags.h) but start their work as soon as the flags are valid,
// which no fuzzer's time budget allows; their refusals are tested flag by flag in
// test/integration/cli_inputs_test.cc. The harness runs in a scratch working folder, so that relative
// paths it makes up land there.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "domains/builtin.h"
#include "experiments/api/settings.h"
#include "experiments/cli/commands.h"

namespace {

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_cli: %s\n", what.c_str());
  std::abort();
}

void Setup() {
  static bool done = false;
  if (done) return;
  done = true;
  rdfl::RegisterBuiltinDomains();
  char scratch[] = "/tmp/rdfl_fuzz_cli_XXXXXX";
  if (!::mkdtemp(scratch) || ::chdir(scratch) != 0) Fail("cannot make a scratch folder");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Setup();
  if (size == 0) return 0;
  using Command = int (*)(const std::vector<std::string>&);
  static const std::pair<const char*, Command> kCommands[] = {{"sweep", rdfl::cli::RunSweep},
                                                              {"plot", rdfl::cli::RunPlot},
                                                              {"select-lambda", rdfl::cli::RunSelectLambda},
                                                              {"merge", rdfl::cli::RunMerge},
                                                              {"domains", rdfl::cli::RunDomains},
                                                              {"sweep", rdfl::cli::RunSweep}};
  const auto& [name, run] = kCommands[data[0] % (sizeof kCommands / sizeof kCommands[0])];
  std::vector<std::string> args;
  std::string arg;
  for (std::size_t i = 1; i < size; ++i) {
    if (data[i] == '\n') {
      args.push_back(arg);
      arg.clear();
    } else {
      arg += static_cast<char>(data[i]);
    }
  }
  if (!arg.empty()) args.push_back(arg);
  if (std::string(name) == "sweep") args.push_back("--dry-run");
  std::ostringstream sink;  // the commands' output is not the point, and slows the fuzzer
  std::streambuf* const saved = std::cout.rdbuf(sink.rdbuf());
  try {
    run(args);
  } catch (const rdfl::InputError& e) {
    if (std::string(e.what()).empty()) Fail(std::string(name) + ": an empty InputError");
  } catch (const rdfl::NumericalError& e) {
    if (std::string(e.what()).empty()) Fail(std::string(name) + ": an empty NumericalError");
  } catch (const std::exception& e) {
    std::cout.rdbuf(saved);
    Fail(std::string(name) + ": internal error (exit 4): " + e.what());
  }
  std::cout.rdbuf(saved);
  return 0;
}
