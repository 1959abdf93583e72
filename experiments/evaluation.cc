#include "experiments/evaluation.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

double DeployedReturn(const Domain& domain, const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                      const EvaluationOptions& options) {
  // The True method plans in the true MDP itself (no lift); a model plans on its own
  // discretisation and its Q is read at the true states through the domain's lift.
  const Problem& truth = domain.true_problem();
  const Problem& planning = theta ? domain.problem() : truth;
  const QLift* lift = theta ? domain.q_lift() : nullptr;
  const int m = planning.num_actions;
  const double tau = options.tau > 0.0 ? options.tau : domain.problem().tau;
  TransitionsD P;
  if (theta) {
    domain.model().CheckTheta(*theta, "--theta");
    P = domain.model().Evaluate(*theta);
    ValidateTransitions(P, m, "model transitions");
  } else {
    P = domain.true_transitions();
  }
  const std::string where = Cat("evaluation at w = ", FormatPreference(w));
  SoftBellmanPlanner planner(options.planner);
  const PlannerSolution sol =
      planner.Solve(planning, P, CombineRewards(planning.rewards, w), tau, nullptr, where);
  if (auto simulated = domain.SimulatedReturn(sol.Q, w, options.policy, tau, /*planned_on_truth=*/!theta))
    return *simulated;
  const Eigen::VectorXd Q_true = LiftQ(lift, sol.Q, m);
  Eigen::VectorXd V, pi;
  if (options.policy == PolicyKind::kGreedy)
    pi = GreedyPolicy(Q_true, m);
  else
    SoftPolicy(Q_true, m, tau, &V, &pi);
  PolicyEvaluator evaluator(options.planner.lu);
  return evaluator
      .Evaluate(truth, domain.true_transitions(), CombineRewards(truth.rewards, w), pi, false, where)
      .J;
}

DeployedEvaluation EvaluateDeployed(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options) {
  DeployedEvaluation out;
  for (std::size_t i = 0; i < quadrature.points.size(); ++i) {
    const double J = DeployedReturn(domain, theta, quadrature.points[i], options);
    out.per_w.push_back({quadrature.points[i], J});
    out.J_avg += quadrature.weights[i] * J;
  }
  return out;
}

}  // namespace rdfl
