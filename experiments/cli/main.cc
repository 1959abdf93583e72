// The rdfl command-line tool. Exit status: 0 success, 1 a check failed (gradcheck),
// 2 bad input (one line on stderr naming the flag), 3 numerical failure (where and why).
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/plugin_loader.h"
#include "domains/builtin.h"
#include "experiments/api/allocator.h"
#include "experiments/cli/commands.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"

namespace rdfl::cli {
int RunFront(const std::vector<std::string>& args);   // cmd_front.cc
int RunPareto(const std::vector<std::string>& args);  // cmd_pareto.cc
}  // namespace rdfl::cli

namespace {

constexpr const char* kUsage =
    "usage: rdfl [--plugin PATH ...] COMMAND [options]   (rdfl COMMAND --help for its options)\n"
    "       rdfl --version\n"
    "  --plugin PATH  load a domain plugin (repeatable, anywhere in the line; also "
    "RDFL_PLUGIN_PATH=a.so:b.so)\n\n"
    "commands:\n"
    "  domains     list the registered domains\n"
    "  train       learn θ with mle | df | rdf | true and report deployed returns\n"
    "  evaluate    true-environment return of the policy planned with a model\n"
    "  gradcheck   check the implicit θ-gradient every way\n"
    "  compare     train every method and print the comparison table (the main job)\n"
    "  sweep       a resumable, parallel grid of cells: methods x w_train x P(w) x lambda x seeds x axes\n"
    "  merge       merge the folders of a sweep's shards into one sweep folder\n"
    "  export      write the problem at θ as Matrix Market files with J_rdf and its gradient\n"
    "  bench       time one DF and one RDF gradient by phase, with peak memory (docs/performance.md)\n"
    "  plot        render a sweep's figures (J vs w, J(avg) vs lambda, delta vs lambda)\n"
    "  select-lambda  the smallest lambda within a training-return loss delta of DF\n"
    "  front       the exact convex coverage set of a tabular domain's true MDP (K >= 2 bases)\n"
    "  pareto      the Pareto front of a small deterministic tabular domain, points in the CCS marked\n"
    "  quadrature  the P(w) rules' error against a fine reference vs their cost, at one θ\n"
    "  reproduce   the paper's tables and figures into docs/ "
    "(table1|table2|table3|table3-classes|table4|figures|all)\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace rdfl;
  cli::ConfigureAllocator();
  const std::map<std::string, int (*)(const std::vector<std::string>&)> commands = {
      {"domains", cli::RunDomains},     {"train", cli::RunTrain},
      {"evaluate", cli::RunEvaluate},   {"gradcheck", cli::RunGradcheck},
      {"compare", cli::RunCompare},     {"sweep", cli::RunSweep},
      {"bench", cli::RunBench},         {"export", cli::RunExport},
      {"plot", cli::RunPlot},           {"select-lambda", cli::RunSelectLambda},
      {"reproduce", cli::RunReproduce}, {"quadrature", cli::RunQuadrature},
      {"merge", cli::RunMerge},         {"front", cli::RunFront},
      {"pareto", cli::RunPareto},
  };
  // `--plugin PATH` may appear anywhere in argv; take it out before dispatching.
  std::vector<std::string> rest(argv + 1, argv + argc), plugins;
  try {
    plugins = TakePluginFlags(&rest);
  } catch (const InputError& e) {
    std::cerr << "rdfl: error: " << OneLine(e.what()) << "\n";
    return 2;
  }
  if (rest.empty() || rest[0] == "--help" || rest[0] == "-h") {
    std::cout << kUsage;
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
    const auto it = commands.find(command);
    if (it == commands.end()) {
      std::string known;
      for (const auto& [name, fn] : commands) known += (known.empty() ? "" : ", ") + name;
      throw InputError(Cat("unknown command ", Quoted(command), " (accepted: ", known, ")"));
    }
    const int status = it->second(args);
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
