#include <iostream>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/api/train_settings.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/interrupt.h"
#include "experiments/io/json_io.h"
#include "experiments/method/regret_json.h"

namespace rdfl::cli {

namespace {

// A return as the text has always printed it (6 significant digits), or why there is none.
std::string Return(const TrainResult& result, double J) {
  if (!result.scored) return "not scored (interrupted twice)";
  std::ostringstream text;
  text << J;
  return text.str();
}

}  // namespace

int RunTrain(const std::vector<std::string>& args) {
  po::options_description desc("rdfl train: learn θ with one method and report its deployed returns");
  TrainFlags flags;
  std::string method, out;
  desc.add_options()("method", po::value(&method)->required(), "mle | df | rdf | true")(
      "out", po::value(&out), "write the result as JSON to this file (atomically)")(
      "json", po::bool_switch(), "print the result as JSON on stdout");
  flags.Add(desc);
  po::variables_map vm;
  if (!Parse("train", "--domain D --method mle|df|rdf|true [options]", desc, args, &vm)) return 0;
  const Method m = ParseMethod(method);
  auto domain = flags.solver.MakeDecisionDomain();
  const TrainSettings settings = flags.Resolve(*domain, m);
  // Ctrl-C / SIGTERM: training stops after its current step and keeps the best θ so far
  // (experiments/cli/interrupt.h); the result is written as usual, the exit status says so.
  const TrainResult result = Train(*domain, settings, InstallCooperativeStop("rdfl train"));
  if (const std::string warning = TrainingWarning(settings, result); !warning.empty())
    std::cerr << "rdfl train: " << warning << "\n";
  const nlohmann::json j =
      TrainResultJson(*domain, flags.solver.domain, flags.solver.domain_options, settings, result);
  RequireFinite(j, Cat("train ", ToString(m)));  // the text below prints the same numbers
  if (!out.empty()) WriteFileAtomic(out, j.dump(2) + "\n");
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << flags.solver.domain << " " << ToString(m) << ": "
              << (result.theta ? FormatTheta(*result.theta, *domain) : std::string("true dynamics")) << "\n"
              << "  J(w_train = " << FormatPreference(settings.w_train)
              << ") = " << Return(result, result.J_train) << "\n"
              << "  J(avg over " << settings.pw.spec << ") = " << Return(result, result.test.J_avg) << "\n";
    if (j.contains("regret") && j["regret"].is_object())
      std::cout << "  " << RegretSummary(j["regret"]) << " (docs/cli.md, Regret)\n";
    if (std::isfinite(result.objective)) std::cout << "  training objective = " << result.objective << "\n";
    std::cout << "  " << result.seconds << " s\n";
  }
  if (result.interrupted) {
    std::cout.flush();
    std::cerr << "rdfl train: interrupted by " << InterruptSignalName() << " "
              << InterruptionSummary(settings, result) << (out.empty() ? "" : Cat("; written to ", out))
              << "\n";
    return InterruptExitCode();
  }
  return 0;
}

}  // namespace rdfl::cli
