// `rdfl evaluate --json`'s document from its settings as text, for the CLI and rdfl.evaluate alike.
#include "core/error.h"
#include "core/parse.h"
#include "experiments/api/settings.h"
#include "experiments/io/version.h"
#include "experiments/method/deployment.h"
#include "experiments/method/regret_json.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

nlohmann::json DeployedEvaluationJson(const Domain& domain, const std::string& domain_name,
                                      const EvaluateSettings& s, const std::optional<Eigen::VectorXd>& theta,
                                      DeployedEvaluation* evaluation) {
  return DeployedEvaluationJson(*ViewDecisionDomain(domain), domain_name, s, theta, evaluation);
}

nlohmann::json DeployedEvaluationJson(const DecisionDomain& domain, const std::string& domain_name,
                                      const EvaluateSettings& s, const std::optional<Eigen::VectorXd>& theta,
                                      DeployedEvaluation* evaluation) {
  if (theta) domain.CheckTheta(*theta, "--theta");
  if (!theta && !domain.has_true_model())
    throw InputError(Cat("--true-model: not applicable to ", Quoted(domain_name),
                         ": its truth is a nonlinear simulator, which the linear planner cannot plan in"));
  domain.CheckApplicable(s.solver.options);
  const int K = domain.num_bases();
  Quadrature q;
  std::optional<PwOptions> pw;  // none: the --w points are the distribution
  if (!s.w.empty()) {
    for (const auto& part : s.w) q.points.push_back(ParsePreference(part, K, "--w"));
    q.weights.assign(q.points.size(), 1.0 / q.points.size());
  } else {
    pw = s.pw.Resolve(domain.defaults(), K, nullptr);
    q = MakeQuadrature(*pw);
  }
  EvaluationOptions options;
  options.policy = ParsePolicyKind(s.policy);
  options.tau = s.solver.Tau();
  options.planner = s.solver.Planner();
  *evaluation = EvaluateDeployed(domain, theta, q, options);
  nlohmann::json j = ToJson(*evaluation);
  j["domain"] = domain_name;
  j["basis_names"] = domain.basis_names();
  j["theta"] = theta ? ToJson(*theta) : nlohmann::json(nullptr);
  j["policy"] = s.policy;
  if (auto regret = RegretJson(domain, theta, q, pw ? &*pw : nullptr, options)) j["regret"] = *regret;
  Stamp(j);
  RequireFinite(j, "evaluate");  // the text output prints the same numbers
  return j;
}

}  // namespace rdfl::cli
