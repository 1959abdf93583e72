#include "experiments/cli/command_table.h"

#include <algorithm>
#include <cstring>

#include "experiments/cli/commands.h"

namespace rdfl::cli {

const std::vector<CommandEntry>& Commands() {
  static const std::vector<CommandEntry> commands = {
      {"domains", RunDomains, "list the registered domains"},
      {"train", RunTrain, "learn θ with mle | df | rdf | true and report deployed returns"},
      {"evaluate", RunEvaluate, "true-environment return of the policy planned with a model"},
      {"gradcheck", RunGradcheck, "check the implicit θ-gradient every way"},
      {"compare", RunCompare, "train every method and print the comparison table (the main job)"},
      {"sweep", RunSweep,
       "a resumable, parallel grid of cells: methods x w_train x P(w) x lambda x seeds x axes"},
      {"merge", RunMerge, "merge the folders of a sweep's shards into one sweep folder"},
      {"export", RunExport, "write the problem at θ as Matrix Market files with J_rdf and its gradient"},
      {"bench", RunBench,
       "time one DF and one RDF gradient by phase, with peak memory (docs/performance.md)"},
      {"plot", RunPlot, "render a sweep's figures (J vs w, J(avg) vs lambda, delta vs lambda)"},
      {"select-lambda", RunSelectLambda, "the smallest lambda within a training-return loss delta of DF"},
      {"front", RunFront, "the exact convex coverage set of a tabular domain's true MDP (K >= 2 bases)"},
      {"pareto", RunPareto,
       "the Pareto front of a small deterministic tabular domain, points in the CCS marked"},
      {"quadrature", RunQuadrature, "the P(w) rules' error against a fine reference vs their cost, at one θ"},
      {"reproduce", RunReproduce,
       "the paper's tables and figures into docs/ (table1|table2|table3|table3-classes|table4|figures|all)"},
  };
  return commands;
}

const CommandEntry* FindCommand(const std::string& name) {
  const auto& commands = Commands();
  const auto it =
      std::find_if(commands.begin(), commands.end(), [&](const CommandEntry& c) { return name == c.name; });
  return it == commands.end() ? nullptr : &*it;
}

std::string CommandNameList() {
  std::string list;
  for (const CommandEntry& c : Commands()) list += (list.empty() ? "" : ", ") + std::string(c.name);
  return list;
}

std::string CommandUsage() {
  std::size_t width = 0;
  for (const CommandEntry& c : Commands()) width = std::max(width, std::strlen(c.name));
  std::string usage = "commands:\n";
  for (const CommandEntry& c : Commands())
    usage +=
        "  " + std::string(c.name) + std::string(width + 2 - std::strlen(c.name), ' ') + c.summary + "\n";
  return usage;
}

}  // namespace rdfl::cli
