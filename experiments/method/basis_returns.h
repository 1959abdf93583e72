#pragma once
// The deployed return of a policy split by reward basis, for multi-objective metrics.
// A policy planned at w and deployed in the true environment earns, along its
// trajectories, a return in every basis: V_k is that same policy's return under r_k
// alone. For a fixed policy the return is linear in the reward, so w·V = the scalar
// deployed return at w (DeployedReturn, tested): V is what the hypervolume and the
// expected utility (mo_metrics.h) compare, without changing what J means.
#include <Eigen/Core>
#include <optional>

#include "experiments/method/deployment.h"

namespace rdfl {

// One entry per reward basis; theta == nullopt plans with the true transitions (True).
Eigen::VectorXd DeployedBasisReturns(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                                     const Preference& w, const EvaluationOptions& options);

}  // namespace rdfl
