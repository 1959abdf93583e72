#pragma once
// The point-mass decision problem as an LqrTask (experiments/method/lqr_objective.h) for the tests
// that drive LqrObjective on the point mass directly. Test code: the domain library must not
// include experiments/ (the registered domain wires the same pieces, point_mass_domain.cc).
#include "domains/point_mass/point_mass_task.h"
#include "experiments/method/lqr_objective.h"

namespace rdfl {

// Bases, planner (τ, γ = 1, the horizon), soft deployment from PointMassInitialState, and
// the Monte Carlo truth (MakePointMassSimulator, options.rollouts rollouts of common random
// numbers drawn from options.seed). deployment.truth is the truth linearised at rest (drag
// linear_drag + quadratic_drag·speed_floor), needed by LinearDeployment but unused: J is the
// Monte Carlo return. InputError if the options are invalid.
LqrTask MakePointMassTask(const PointMassOptions& options);

}  // namespace rdfl
