#pragma once
// The exact convex coverage set of a tabular MDP with K reward bases: optimistic linear
// support (solvers/linear_support.h) over the exact deterministic planner
// (solvers/deterministic_planner.h), each solve warm-started from the previous policy.
// Callers pass the domain's true MDP (Domain::true_problem(), true_transitions()).
#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/deterministic_planner.h"
#include "solvers/linear_support.h"

namespace rdfl {

struct ExactFrontOptions {
  LinearSupportOptions support;
  DeterministicPlannerOptions planner;
};

struct ExactFront {
  CcsResult ccs;
  int policy_evaluations = 0;         // exact evaluations (LU + K solves) over all calls
  int policy_iteration_steps = 0;     // improvement steps that changed a policy, over all calls
  double max_bellman_residual = 0.0;  // the largest final residual of any call
};

ExactFront ComputeExactFront(const Problem& problem, const TransitionsD& P,
                             const ExactFrontOptions& options = {});

}  // namespace rdfl
