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

// One method's deployments at many preferences: P_θ evaluated and checked once, and one
// planner (its state system and symbolic analysis) reused for every w. The domain (and
// its transitions) must outlive it. Not thread-safe.
class DeploymentPlanner {
 public:
  DeploymentPlanner(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                    const EvaluationOptions& options);
  // `where` names the caller in planner errors. `warm_V` (may be null): a neighbouring
  // preference's soft values on the same planning problem, where Newton starts (the
  // solution is the same to the planner's tolerance, reached in fewer factorisations).
  DeploymentPlan Plan(const Preference& w, const std::string& where, const Eigen::VectorXd* warm_V = nullptr);

 private:
  const Domain& domain_;
  bool on_truth_;
  double tau_;
  TransitionsD model_P_;  // P_θ (empty for the True method, which plans on the domain's P*)
  SoftBellmanPlanner planner_;
};

// A DeploymentPlanner's one plan.
DeploymentPlan PlanForDeployment(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                 const Preference& w, const EvaluationOptions& options,
                                 const std::string& where, const Eigen::VectorXd* warm_V = nullptr);

// π at the true states (n·m): greedy or softmax(Q/τ) of the lifted Q.
Eigen::VectorXd DeployedPolicy(const Domain& domain, const DeploymentPlan& plan,
                               const EvaluationOptions& options);

}  // namespace rdfl
