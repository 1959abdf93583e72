#include "experiments/method/basis_returns.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "experiments/method/deployed_policy.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

// Plans as DeployedReturn does (the same PlanForDeployment and DeployedPolicy), then
// evaluates the one policy once per basis; test/experiments/method/mo_metrics_test.cc checks w·V against
// DeployedReturn.
Eigen::VectorXd DeployedBasisReturns(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                     const Preference& w, const EvaluationOptions& options) {
  const Problem& truth = domain.true_problem();
  const int K = truth.num_bases();
  const std::string where = Cat("per-basis evaluation at w = ", FormatPreference(w));
  const DeploymentPlan plan = PlanForDeployment(domain, theta, w, options, where);
  std::optional<Eigen::VectorXd> pi;  // built once, when a basis is not simulated
  PolicyEvaluator evaluator(options.planner.lu);
  Eigen::VectorXd V(K);
  for (int k = 0; k < K; ++k) {
    const Preference basis = Eigen::VectorXd::Unit(K, k);
    if (auto simulated =
            domain.SimulatedReturn(plan.solution.Q, basis, options.policy, plan.tau, plan.planned_on_truth)) {
      V[k] = *simulated;
      continue;
    }
    if (!pi) pi = DeployedPolicy(domain, plan, options);
    V[k] = evaluator.Evaluate(truth, domain.true_transitions(), truth.rewards.col(k), *pi, false, where).J;
  }
  return V;
}

}  // namespace rdfl
