#pragma once
// Deployed returns: plan with a model (P_θ, or P* for the True method) under
// preference w, deploy the policy in the true environment, and measure its return —
// in the domain's own simulator where it has one, else exactly in P*.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "core/domain.h"
#include "core/pw_spec.h"
#include "solvers/planner.h"

namespace rdfl {

struct ReturnAtW {
  Preference w;
  double J = 0.0;
};

struct DeployedEvaluation {
  std::vector<ReturnAtW> per_w;
  double J_avg = 0.0;  // Σ c_w J_w with the quadrature's weights
};

struct EvaluationOptions {
  PolicyKind policy = PolicyKind::kGreedy;
  double tau = 0.0;  // 0: the domain's default
  PlannerOptions planner;
};

// theta == nullopt plans with the true transitions (the "True" method).
double DeployedReturn(const Domain& domain, const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                      const EvaluationOptions& options);

DeployedEvaluation EvaluateDeployed(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options);

// J(w) at each of the quadrature's nodes, in order, and Σ c_w J(w): the one loop behind
// both families' EvaluateDeployed (this file's and decision_domain.h's).
DeployedEvaluation EvaluateAtNodes(const Quadrature& quadrature,
                                   const std::function<double(const Preference& w)>& J);

}  // namespace rdfl
