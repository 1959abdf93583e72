#include "experiments/method/deployment.h"

#include "experiments/method/decision_domain.h"
#include "experiments/method/deployed_policy.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

DeploymentPlan PlanForDeployment(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                 const Preference& w, const EvaluationOptions& options,
                                 const std::string& where) {
  // The True method plans in the true MDP itself (no lift); a model plans on its own
  // discretisation and its Q is read at the true states through the domain's lift.
  const Problem& planning = theta ? domain.problem() : domain.true_problem();
  const int m = planning.num_actions;
  DeploymentPlan plan;
  plan.tau = options.tau > 0.0 ? options.tau : domain.problem().tau;
  plan.planned_on_truth = !theta;
  plan.num_actions = m;
  TransitionsD P;
  if (theta) {
    domain.model().CheckTheta(*theta, "--theta");
    P = domain.model().Evaluate(*theta);
    ValidateTransitions(P, m, "model transitions");
    CheckTermination(P, planning.termination, m, "model transitions");
  } else {
    P = domain.true_transitions();
  }
  SoftBellmanPlanner planner(options.planner);
  plan.solution = planner.Solve(planning, P, CombineRewards(planning.rewards, w), plan.tau, nullptr, where);
  return plan;
}

Eigen::VectorXd DeployedPolicy(const Domain& domain, const DeploymentPlan& plan,
                               const EvaluationOptions& options) {
  const int m = plan.num_actions;
  const Eigen::VectorXd Q_true = LiftQ(plan.planned_on_truth ? nullptr : domain.q_lift(), plan.solution.Q, m);
  Eigen::VectorXd V, pi;
  if (options.policy == PolicyKind::kGreedy)
    pi = GreedyPolicy(Q_true, m);
  else
    SoftPolicy(Q_true, m, plan.tau, &V, &pi);
  return pi;
}

double DeployedReturn(const Domain& domain, const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                      const EvaluationOptions& options) {
  const std::string where = Cat("evaluation at w = ", FormatPreference(w));
  const DeploymentPlan plan = PlanForDeployment(domain, theta, w, options, where);
  if (auto simulated =
          domain.SimulatedReturn(plan.solution.Q, w, options.policy, plan.tau, plan.planned_on_truth))
    return *simulated;
  const Problem& truth = domain.true_problem();
  PolicyEvaluator evaluator(options.planner.lu);
  return evaluator
      .Evaluate(truth, domain.true_transitions(), CombineRewards(truth.rewards, w),
                DeployedPolicy(domain, plan, options), false, where)
      .J;
}

// The one loop over P(w)'s nodes, for either planner family (experiments/method/decision_domain.h).
DeployedEvaluation EvaluateDeployed(const DecisionDomain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options) {
  DeployedEvaluation out;
  for (std::size_t i = 0; i < quadrature.points.size(); ++i) {
    const double J = domain.DeployedReturn(theta, quadrature.points[i], options);
    out.per_w.push_back({quadrature.points[i], J});
    out.J_avg += quadrature.weights[i] * J;
  }
  return out;
}

// A tabular domain through its DecisionDomain view, whose DeployedReturn is the one above.
DeployedEvaluation EvaluateDeployed(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options) {
  return EvaluateDeployed(*ViewDecisionDomain(domain), theta, quadrature, options);
}

}  // namespace rdfl
