#include "domains/point_mass/point_mass_simulator.h"

#include <cmath>

#include "core/error.h"

namespace rdfl {
namespace {

void CheckPositive(double value, const char* field) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(Cat("point mass: ", field, " must be > 0 and finite (got ", value, ")"));
}

void CheckNonNegative(double value, const char* field) {
  if (!(value >= 0) || !std::isfinite(value))
    throw InputError(Cat("point mass: ", field, " must be >= 0 and finite (got ", value, ")"));
}

}  // namespace

void PointMassOptions::Validate() const {
  CheckPositive(dt, "dt");
  CheckPositive(mass, "mass");
  CheckNonNegative(quadratic_drag, "quadratic_drag");
  CheckNonNegative(linear_drag, "linear_drag");
  CheckPositive(speed_floor, "speed_floor");
  CheckNonNegative(velocity_noise, "velocity_noise");
  if (horizon < 1 || horizon > kMaxHorizon)
    throw InputError(Cat("point mass: horizon must be in [1, ", kMaxHorizon, "] (got ", horizon, ")"));
  if (!target_a.allFinite() || !target_b.allFinite())
    throw InputError("point mass: target_a and target_b must be finite");
  CheckPositive(position_weight, "position_weight");
  CheckNonNegative(velocity_weight, "velocity_weight");
  CheckPositive(control_weight, "control_weight");
  CheckNonNegative(tau, "tau");
  if (rollouts < 2) throw InputError(Cat("point mass: rollouts must be >= 2 (got ", rollouts, ")"));
}

Simulator MakePointMassSimulator(const PointMassOptions& o) {
  o.Validate();
  return MakeSimulator(4, 2, 2, [o](const auto& x, const auto& u, const Eigen::VectorXd& e) {
    using T = typename std::decay_t<decltype(x)>::Scalar;
    using std::sqrt;
    const T speed = sqrt(x(2) * x(2) + x(3) * x(3) + T(o.speed_floor * o.speed_floor));
    const T damping = T(o.linear_drag) + T(o.quadratic_drag) * speed;
    VectorX<T> next(4);
    for (int axis = 0; axis < 2; ++axis) {
      const T v = x(2 + axis);
      next(axis) = x(axis) + T(o.dt) * v;
      next(2 + axis) = v + T(o.dt) * (u(axis) / T(o.mass) - damping * v) + T(o.velocity_noise * e(axis));
    }
    return next;
  });
}

}  // namespace rdfl
