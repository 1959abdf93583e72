#include "experiments/sweep/basis_returns.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

// Plans exactly as DeployedReturn does (experiments/evaluation.cc), then evaluates the one
// policy once per basis; test/basis_returns_test.cc checks w·V against DeployedReturn so
// that the two stay the same computation.
Eigen::VectorXd DeployedBasisReturns(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                     const Preference& w, const EvaluationOptions& options) {
  const Problem& truth = domain.true_problem();
  const Problem& planning = theta ? domain.problem() : truth;
  const QLift* lift = theta ? domain.q_lift() : nullptr;
  const int m = planning.num_actions, K = truth.num_bases();
  const double tau = options.tau > 0.0 ? options.tau : domain.problem().tau;
  TransitionsD P;
  if (theta) {
    domain.model().CheckTheta(*theta, "--theta");
    P = domain.model().Evaluate(*theta);
    ValidateTransitions(P, m, "model transitions");
  } else {
    P = domain.true_transitions();
  }
  const std::string where = Cat("per-basis evaluation at w = ", FormatPreference(w));
  SoftBellmanPlanner planner(options.planner);
  const PlannerSolution sol =
      planner.Solve(planning, P, CombineRewards(planning.rewards, w), tau, nullptr, where);
  Eigen::VectorXd V(K);
  for (int k = 0; k < K; ++k) {
    const Preference basis = Eigen::VectorXd::Unit(K, k);
    if (auto simulated =
            domain.SimulatedReturn(sol.Q, basis, options.policy, tau, /*planned_on_truth=*/!theta)) {
      V[k] = *simulated;
      continue;
    }
    const Eigen::VectorXd Q_true = LiftQ(lift, sol.Q, m);
    Eigen::VectorXd value, pi;
    if (options.policy == PolicyKind::kGreedy)
      pi = GreedyPolicy(Q_true, m);
    else
      SoftPolicy(Q_true, m, tau, &value, &pi);
    PolicyEvaluator evaluator(options.planner.lu);
    V[k] = evaluator.Evaluate(truth, domain.true_transitions(), truth.rewards.col(k), pi, false, where).J;
  }
  return V;
}

}  // namespace rdfl
