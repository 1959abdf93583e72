#pragma once
// The policy a method deploys for a preference w: planned with the model P_θ on the
// model's discretisation (or, for the True method, in the true MDP itself), its Q read at
// the true states through the domain's lift, greedy or soft. Shared by DeployedReturn
// (experiments/method/deployment.cc) and the per-basis returns of sweep rows
// (experiments/method/basis_returns.cc), so the two deploy the same policy.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "core/domain.h"
#include "experiments/method/deployment.h"
#include "solvers/planner.h"

namespace rdfl {

struct DeploymentPlan {
  PlannerSolution solution;  // on the planning problem (the model's, or the truth's for True)
  double tau = 0.0;          // the resolved temperature
  bool planned_on_truth = false;
  int num_actions = 0;  // of the planning problem
};

// `where` names the caller in planner errors.
DeploymentPlan PlanForDeployment(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                 const Preference& w, const EvaluationOptions& options,
                                 const std::string& where);

// π at the true states (n·m): greedy or softmax(Q/τ) of the lifted Q.
Eigen::VectorXd DeployedPolicy(const Domain& domain, const DeploymentPlan& plan,
                               const EvaluationOptions& options);

}  // namespace rdfl
