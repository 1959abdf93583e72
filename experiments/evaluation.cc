#include "experiments/evaluation.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

double DeployedReturn(const Domain& domain, const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                      const EvaluationOptions& options) {
  const Problem& problem = domain.problem();
  const double tau = options.tau > 0.0 ? options.tau : problem.tau;
  TransitionsD P;
  if (theta) {
    domain.model().CheckTheta(*theta, "--theta");
    P = domain.model().Evaluate(*theta);
    ValidateTransitions(P, problem.num_actions, "model transitions");
  } else {
    P = domain.true_transitions();
  }
  const Eigen::VectorXd R = CombineRewards(problem.rewards, w);
  const std::string where = Cat("evaluation at w = ", FormatPreference(w));
  SoftBellmanPlanner planner(options.planner);
  const PlannerSolution sol = planner.Solve(problem, P, R, tau, nullptr, where);
  if (auto simulated = domain.SimulatedReturn(sol.Q, w, options.policy, tau)) return *simulated;
  const Eigen::VectorXd pi =
      options.policy == PolicyKind::kGreedy ? GreedyPolicy(sol.Q, problem.num_actions) : sol.pi;
  PolicyEvaluator evaluator(options.planner.lu);
  return evaluator.Evaluate(problem, domain.true_transitions(), R, pi, false, where).J;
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
