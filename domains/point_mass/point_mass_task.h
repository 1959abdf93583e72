#pragma once
// The point-mass domain's decision problem for the soft-LQR methods (docs/domains/
// point-mass.md): reward bases, planner, deployment by Monte Carlo in the nonlinear truth
// with common random numbers, θ_MLE and the suggested experiment settings. These are the
// pieces an LQR domain adapter (core/domain*) wires together.
#include <cstdint>
#include <vector>

#include "core/domain_defaults.h"
#include "core/linear_gaussian.h"
#include "domains/point_mass/point_mass_model.h"
#include "domains/point_mass/point_mass_simulator.h"
#include "experiments/lqr_objective.h"

namespace rdfl {

// r_A, r_B: −½ (z − z*)ᵀ D (z − z*), z = (p, v, u), z* = (target, 0, 0), D =
// diag(position_weight ×2, velocity_weight ×2, control_weight ×2). Basis 0 is target A.
std::vector<QuadraticReward> PointMassBases(const PointMassOptions& options);

// x0 ~ N(0, diag(0.05², 0.05², 0.02², 0.02²)): at rest near the origin.
InitialState PointMassInitialState();

// Bases, planner (τ, γ = 1, the horizon), soft deployment from PointMassInitialState, and
// the Monte Carlo truth (MakePointMassSimulator, options.rollouts rollouts of common random
// numbers drawn from options.seed). deployment.truth is the truth linearised at rest (drag
// linear_drag + quadratic_drag·speed_floor), needed by LinearDeployment but unused: J is the
// Monte Carlo return. InputError if the options are invalid.
LqrTask MakePointMassTask(const PointMassOptions& options);

// θ_MLE: least squares (affine_least_squares.h) on `episodes` × options.horizon transitions
// of the true simulator under random forces u ~ N(0, 1 N² I), from PointMassInitialState;
// reproducible from `seed`.
Eigen::VectorXd PointMassMle(const PointMassOptions& options, int episodes = 20, std::uint64_t seed = 7);

// w_train 0.75 (towards A), P(w) uniform on [0, 1] (11 trapezoid points), λ = 1, Adam step
// 0.05 (θ is O(1): drags in 1/s, gain in 1/kg), 100 iterations, 4 restarts.
DomainDefaults PointMassDefaults();

}  // namespace rdfl
