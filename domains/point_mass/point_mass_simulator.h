#pragma once
// The point-mass reward-transfer domain's TRUE system (docs/domains/point-mass.md): a
// unit-mass puck on a plane, pushed by a force u, slowed by quadratic (aerodynamic) drag,
//   p' = p + Δt v
//   v' = v + Δt (u / mass − (c_lin + c_quad s(v)) v) + σ_v ε,   ε ~ N(0, I₂)
// with the smoothed speed s(v) = √(‖v‖² + s₀²) (differentiable at rest, so pathwise Jets
// through the simulator are exact). State x = (p_x, p_y, v_x, v_y), control u = (u_x, u_y).
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "solvers/monte_carlo_return.h"

namespace rdfl {

struct PointMassOptions {
  double dt = 0.1;               // s per step
  double mass = 1.0;             // kg
  double quadratic_drag = 1.5;   // c_quad, 1/m: drag deceleration c_quad ‖v‖ v
  double linear_drag = 0.0;      // c_lin, 1/s: with quadratic_drag = 0 the truth is linear
  double speed_floor = 0.01;     // s₀, m/s: smooths ‖v‖ at rest
  double velocity_noise = 0.02;  // σ_v, m/s per step
  int horizon = 40;              // steps (4 s), at most kMaxHorizon
  static constexpr int kMaxHorizon = 50;
  // Two reward bases: reach target A (far, along x) or target B (near, along y).
  Eigen::Vector2d target_a{2.0, 0.0};
  Eigen::Vector2d target_b{0.0, 0.6};
  double position_weight = 1.0;   // per m² and step
  double velocity_weight = 0.05;  // per (m/s)² and step
  double control_weight = 0.02;   // per N² and step
  double tau = 1e-3;              // soft-LQR temperature
  int rollouts = 32;              // Monte Carlo rollouts with common random numbers
  std::uint64_t seed = 1;         // of the rollouts' random numbers
  // Throws InputError naming the field and its accepted range.
  void Validate() const;
};

// The true simulator, written once for double and Jet (MakeSimulator).
Simulator MakePointMassSimulator(const PointMassOptions& options);

}  // namespace rdfl
