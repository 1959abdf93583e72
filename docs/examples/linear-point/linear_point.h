#pragma once
// "linear-point": a linear-Gaussian model class and its decision problem, the starting
// point for an rdfl domain planned by soft LQR (docs/examples/linear-point/
// README.md). It uses only the installed headers (core/).
//
// A cart on a rail, state x = (position, velocity), force u, time step dt:
//   truth:  v' = v + dt (g* u − d* v + wind) + noise,   p' = p + dt v
//   model:  v' = v + dt (θ1 u − θ0 v)          + noise,   p' = p + dt v
// The model has a drag θ0 and a gain θ1 but no wind, so no θ is right: which θ plans
// best depends on the reward. Both are linear, so the return in the truth is exact.
// Reward bases (trading off): r0 tracks the position 1 with a small force cost,
// r1 keeps the cart still near 0 and penalises force strongly.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/linear_gaussian.h"        // LinearGaussian, QuadraticReward, InitialState
#include "core/linear_gaussian_model.h"  // LinearGaussianModelClass, RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS

namespace linear_point {

using namespace rdfl;

constexpr double kDt = 0.1;            // s
constexpr double kNoise = 0.02;        // velocity noise per step, m/s
constexpr double kTrueDrag = 0.6;      // d*, 1/s
constexpr double kTrueGain = 0.8;      // g*, 1/kg
constexpr double kWind = -0.3;         // m/s², unmodelled
constexpr int kHorizon = 30;           // steps
constexpr double kTemperature = 0.01;  // soft-LQR τ

class LinearPointModel final : public LinearGaussianModelClass {
 public:
  RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()
  int num_params() const override { return 2; }
  int state_dim() const override { return 2; }
  int control_dim() const override { return 1; }
  std::vector<std::string> param_names() const override { return {"drag", "gain"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector2d(0.0, 0.1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector2d(3.0, 3.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::Vector2d(0.5, 1.0); }
};

// Everything of the decision problem but θ and the preference, in core types
// (linear_point_domain.cc turns it into an LqrDomain).
struct LinearPointProblem {
  std::vector<QuadraticReward> bases;
  LinearGaussian<double> truth;
  InitialState initial;
  int horizon = kHorizon;
  double tau = kTemperature;
  double gamma = 1.0;
};

LinearPointProblem MakeLinearPointProblem();
std::unique_ptr<LinearGaussianModelClass> MakeLinearPointModel();

}  // namespace linear_point
