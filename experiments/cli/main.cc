// The rdfl command-line tool. Exit status: 0 success, 1 a check failed (gradcheck),
// 2 bad input (one line on stderr naming the flag), 3 numerical failure (where and why).
#include <iostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/plugin_loader.h"
#include "domains/builtin.h"
#include "experiments/api/allocator.h"
#include "experiments/cli/command_table.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"

namespace {

// Everything of `rdfl --help` but the commands, which come from the command table.
constexpr const char* kUsageHead =
    "usage: rdfl [--plugin PATH ...] COMMAND [options]   (rdfl COMMAND --help for its options)\n"
    "       rdfl --version\n"
    "  --plugin PATH  load a domain plugin (repeatable, anywhere in the line; also "
    "RDFL_PLUGIN_PATH=a.so:b.so)\n\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace rdfl;
  cli::ConfigureAllocator();
  // `--plugin PATH` may appear anywhere in argv; take it out before dispatching.
  std::vector<std::string> rest(argv + 1, argv + argc), plugins;
  try {
    plugins = TakePluginFlags(&rest);
  } catch (const InputError& e) {
    std::cerr << "rdfl: error: " << OneLine(e.what()) << "\n";
    return 2;
  }
  if (rest.empty() || rest[0] == "--help" || rest[0] == "-h") {
    std::cout << kUsageHead << cli::CommandUsage();
    try {
      FlushStdout();
    } catch (const InputError& e) {
      std::cerr << "rdfl: error: " << e.what() << "\n";
      return 2;
    }
    return rest.empty() ? 2 : 0;
  }
  if (rest[0] == "--version") {
    std::cout << "rdfl " << RdflVersion() << " (commit " << GitCommit() << ")\n";
    return 0;
  }
  const std::string command = rest[0];
  const std::vector<std::string> args(rest.begin() + 1, rest.end());
  try {
    RegisterBuiltinDomains();
    // Plugins after the built-ins, so that a clashing name is refused, and before the
    // command, so that every command sees their domains.
    for (const auto& path : PluginPathsFromEnvironment()) {
      try {
        LoadPlugin(path);
      } catch (const InputError& e) {
        throw InputError(Cat("RDFL_PLUGIN_PATH: ", e.what()));
      }
    }
    for (const auto& path : plugins) LoadPlugin(path);
    const cli::CommandEntry* entry = cli::FindCommand(command);
    if (!entry)
      throw InputError(Cat("unknown command ", Quoted(command), " (accepted: ", cli::CommandNameList(), ")"));
    const int status = entry->run(args);
    FlushStdout();  // output lost to a full disk or a closed stdout is an error, not exit 0
    return status;
  } catch (const InputError& e) {
    std::cerr << "rdfl " << OneLine(command, 40) << ": error: " << OneLine(e.what()) << "\n";
    return 2;
  } catch (const NumericalError& e) {
    std::cerr << "rdfl " << OneLine(command, 40) << ": numerical failure: " << OneLine(e.what()) << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "rdfl " << OneLine(command, 40) << ": internal error: " << OneLine(e.what()) << "\n";
    return 4;
  }
}
