#pragma once
// The rdfl commands (one cmd_*.cc each) and the flag parser they share: --help, --config,
// renamed flags, strict values (experiments/api/settings.h has the flag families).
#include <boost/program_options.hpp>
#include <string>
#include <vector>

#include "experiments/api/settings.h"

namespace rdfl::cli {

// Parses args (after the command name). Returns false if --help was printed.
bool Parse(const std::string& command, const std::string& synopsis, const po::options_description& desc,
           const std::vector<std::string>& args, po::variables_map* vm,
           const po::positional_options_description* positional = nullptr);

int RunDomains(const std::vector<std::string>& args);
int RunTrain(const std::vector<std::string>& args);
int RunEvaluate(const std::vector<std::string>& args);
int RunGradcheck(const std::vector<std::string>& args);
int RunCompare(const std::vector<std::string>& args);
int RunSweep(const std::vector<std::string>& args);
int RunMerge(const std::vector<std::string>& args);
int RunPlot(const std::vector<std::string>& args);
int RunBench(const std::vector<std::string>& args);
int RunExport(const std::vector<std::string>& args);
int RunSelectLambda(const std::vector<std::string>& args);
int RunReproduce(const std::vector<std::string>& args);
int RunQuadrature(const std::vector<std::string>& args);
int RunFront(const std::vector<std::string>& args);
int RunPareto(const std::vector<std::string>& args);

}  // namespace rdfl::cli
