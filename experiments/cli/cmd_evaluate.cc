#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/commands.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "experiments/method/deployment.h"
#include "experiments/method/regret_json.h"

namespace rdfl::cli {

int RunEvaluate(const std::vector<std::string>& args) {
  po::options_description desc("rdfl evaluate: true-environment return of the policy planned with a model");
  SolverFlags solver;
  PwFlags pw;
  std::string theta, w, policy = "greedy";
  solver.Add(desc);
  pw.Add(desc, "evaluate over the quadrature of this P(w) (instead of --w)");
  desc.add_options()("theta", po::value(&theta), "model parameters v1,v2,...")(
      "true-model", po::bool_switch(), "plan with the true dynamics instead of a model")(
      "w", po::value(&w), "preferences W1,W2,... (weights equal)")(
      "policy", po::value(&policy)->default_value(policy), "deployed policy: greedy | soft")(
      "json", po::bool_switch(), "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("evaluate", "--domain D (--theta v1,v2,... | --true-model) (--w W1,W2,... | --pw SPEC)", desc,
             args, &vm))
    return 0;
  const bool true_model = vm["true-model"].as<bool>();
  if (true_model == !theta.empty())
    throw InputError("rdfl evaluate: give exactly one of --theta v1,v2,... or --true-model");
  if (w.empty() == pw.pw.empty())
    throw InputError("rdfl evaluate: give exactly one of --w W1,W2,... or --pw SPEC");
  if (pw.pw.size() > 1) throw InputError("--pw: rdfl evaluate takes one P(w) spec");
  auto domain = solver.MakeDecisionDomain();
  std::optional<Eigen::VectorXd> th;
  if (!true_model) th = ParseTheta(theta, *domain);
  const EvaluateSettings settings{solver, pw, w.empty() ? std::vector<std::string>{} : Split(w, ','), policy};
  DeployedEvaluation e;
  const nlohmann::json j = DeployedEvaluationJson(*domain, solver.domain, settings, th, &e);
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
  } else {
    for (const auto& r : e.per_w) std::cout << "w = " << FormatPreference(r.w) << "  J = " << r.J << "\n";
    std::cout << "J_avg = " << e.J_avg << "\n";
    if (j.contains("regret")) std::cout << RegretSummary(j["regret"]) << " (docs/cli.md, Regret)\n";
  }
  return 0;
}

}  // namespace rdfl::cli
