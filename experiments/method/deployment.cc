#include "experiments/method/deployment.h"

#include "experiments/method/deployed_policy.h"

#include "core/error.h"
#include "core/soft_bellman.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

DeploymentPlanner::DeploymentPlanner(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                     const EvaluationOptions& options)
    : domain_(domain),
      on_truth_(!theta),
      tau_(options.tau > 0.0 ? options.tau : domain.problem().tau),
      planner_(options.planner) {
  if (theta) {
    domain.model().CheckTheta(*theta, "--theta");
    model_P_ = domain.model().Evaluate(*theta);
    ValidateTransitions(model_P_, domain.problem().num_actions, "model transitions");
    CheckTermination(model_P_, domain.problem().termination, domain.problem().num_actions,
                     "model transitions");
  }
}

DeploymentPlan DeploymentPlanner::Plan(const Preference& w, const std::string& where,
                                       const Eigen::VectorXd* warm_V) {
  // The True method plans in the true MDP itself (no lift); a model plans on its own
  // discretisation and its Q is read at the true states through the domain's lift.
  const Problem& planning = on_truth_ ? domain_.true_problem() : domain_.problem();
  DeploymentPlan plan;
  plan.tau = tau_;
  plan.planned_on_truth = on_truth_;
  plan.num_actions = planning.num_actions;
  plan.solution = planner_.Solve(planning, on_truth_ ? domain_.true_transitions() : model_P_,
                                 CombineRewards(planning.rewards, w), plan.tau, warm_V, where);
  return plan;
}

DeploymentPlan PlanForDeployment(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                 const Preference& w, const EvaluationOptions& options,
                                 const std::string& where, const Eigen::VectorXd* warm_V) {
  return DeploymentPlanner(domain, theta, options).Plan(w, where, warm_V);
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

namespace {

double DeployedReturnOf(const Domain& domain, const DeploymentPlan& plan, const Preference& w,
                        const EvaluationOptions& options, PolicyEvaluator& evaluator,
                        const std::string& where) {
  if (auto simulated =
          domain.SimulatedReturn(plan.solution.Q, w, options.policy, plan.tau, plan.planned_on_truth))
    return *simulated;
  const Problem& truth = domain.true_problem();
  return evaluator
      .Evaluate(truth, domain.true_transitions(), CombineRewards(truth.rewards, w),
                DeployedPolicy(domain, plan, options), false, where)
      .J;
}

std::string EvaluationWhere(const Preference& w) { return Cat("evaluation at w = ", FormatPreference(w)); }

}  // namespace

double DeployedReturn(const Domain& domain, const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                      const EvaluationOptions& options) {
  const std::string where = EvaluationWhere(w);
  PolicyEvaluator evaluator(options.planner.lu);
  return DeployedReturnOf(domain, PlanForDeployment(domain, theta, w, options, where), w, options, evaluator,
                          where);
}

DeployedEvaluation EvaluateDeployed(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options) {
  DeploymentPlanner planner(domain, theta, options);
  PolicyEvaluator evaluator(options.planner.lu);
  return EvaluateAtNodes(quadrature, [&](const Preference& w) {
    const std::string where = EvaluationWhere(w);
    return DeployedReturnOf(domain, planner.Plan(w, where), w, options, evaluator, where);
  });
}

DeployedEvaluation EvaluateAtNodes(const Quadrature& quadrature,
                                   const std::function<double(const Preference& w)>& J) {
  DeployedEvaluation out;
  for (std::size_t i = 0; i < quadrature.points.size(); ++i) {
    const double value = J(quadrature.points[i]);
    out.per_w.push_back({quadrature.points[i], value});
    out.J_avg += quadrature.weights[i] * value;
  }
  return out;
}

}  // namespace rdfl
