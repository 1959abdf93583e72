#include "solvers/exact_front.h"

#include <algorithm>

namespace rdfl {

ExactFront ComputeExactFront(const Problem& problem, const TransitionsD& P,
                             const ExactFrontOptions& options) {
  DeterministicPlanner planner(problem, P, options.planner);
  ExactFront out;
  std::vector<int> previous;
  const ScalarisedPlanner solve = [&](const Preference& w) {
    const DeterministicPolicy policy = planner.Solve(w, previous);
    previous = policy.action;
    out.policy_iteration_steps += policy.iterations;
    out.max_bellman_residual = std::max(out.max_bellman_residual, policy.bellman_residual);
    return PlannedValue{policy.value, policy.action};
  };
  out.ccs = OptimisticLinearSupport(solve, problem.num_bases(), options.support);
  out.policy_evaluations = planner.evaluations();
  return out;
}

}  // namespace rdfl
