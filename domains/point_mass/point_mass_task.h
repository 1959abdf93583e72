#pragma once
// The point-mass domain's pieces for the soft-LQR methods (docs/domains/point-mass.md):
// reward bases, initial state, θ_MLE and the suggested experiment settings, which
// point_mass_domain.cc wires into an LQR domain. (The same problem as an experiments/
// LqrTask, for tests that drive LqrObjective directly, is test/fixtures/point_mass_lqr_task.h: the
// domain library does not include experiments/.)
#include <cstdint>
#include <vector>

#include "core/domain_defaults.h"
#include "core/linear_gaussian.h"
#include "domains/point_mass/point_mass_model.h"
#include "domains/point_mass/point_mass_simulator.h"

namespace rdfl {

// r_A, r_B: −½ (z − z*)ᵀ D (z − z*), z = (p, v, u), z* = (target, 0, 0), D =
// diag(position_weight ×2, velocity_weight ×2, control_weight ×2). Basis 0 is target A.
std::vector<QuadraticReward> PointMassBases(const PointMassOptions& options);

// x0 ~ N(0, diag(0.05², 0.05², 0.02², 0.02²)): at rest near the origin.
InitialState PointMassInitialState();

// θ_MLE: least squares (domains/common/lqr_mle.h) on `episodes` × options.horizon
// transitions of the true simulator under random forces u ~ N(0, 1 N² I), from
// PointMassInitialState, one random stream per episode; reproducible from `seed`.
Eigen::VectorXd PointMassMle(const PointMassOptions& options, int episodes = 20, std::uint64_t seed = 7);

// w_train 0.75 (towards A), P(w) uniform on [0, 1] (11 trapezoid points), λ = 1, Adam step
// 0.05 (θ is O(1): drags in 1/s, gain in 1/kg), 100 iterations, 4 restarts.
DomainDefaults PointMassDefaults();

}  // namespace rdfl
