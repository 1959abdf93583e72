// "linear-point": a linear-Gaussian model class and its decision problem in one file,
// the starting point for an rdfl domain planned by soft LQR (docs/examples/linear-point/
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

// (A, B, c, Σ) of the cart for a drag, a gain and a wind, for any scalar T.
template <class T>
void Cart(const T& drag, const T& gain, const T& wind, LinearGaussian<T>* out) {
  out->A = MatrixX<T>::Identity(2, 2);
  out->A(0, 1) = T(kDt);
  out->A(1, 1) = T(1.0) - T(kDt) * drag;
  out->B = MatrixX<T>::Zero(2, 1);
  out->B(1, 0) = T(kDt) * gain;
  out->c = VectorX<T>::Zero(2);
  out->c(1) = T(kDt) * wind;
  out->Sigma = MatrixX<T>::Zero(2, 2);
  out->Sigma(1, 1) = T(kNoise * kNoise);
}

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

// Written once: RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS instantiates it for double and Jet.
template <class T>
void LinearPointModel::EvaluateT(const T* theta, LinearGaussian<T>* out) const {
  Cart<T>(theta[0], theta[1], T(0.0), out);
}
RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(LinearPointModel)

// −½ (z − z*)ᵀ diag(weights) (z − z*) over z = (position, velocity, force).
QuadraticReward Tracking(const Eigen::Vector3d& weights, const Eigen::Vector3d& target) {
  const Eigen::Matrix3d D = weights.asDiagonal();
  return {D, D * target, -0.5 * target.dot(D * target)};
}

// Everything of the decision problem but θ and the preference, in core types; an LQR
// domain adapter turns it into the planner's and the deployment's options.
struct LinearPointProblem {
  std::vector<QuadraticReward> bases;
  LinearGaussian<double> truth;
  InitialState initial;
  int horizon = kHorizon;
  double tau = kTemperature;
  double gamma = 1.0;
};

LinearPointProblem MakeLinearPointProblem() {
  LinearPointProblem problem;
  problem.bases = {Tracking({1.0, 0.0, 0.01}, {1.0, 0.0, 0.0}),  // r0: reach position 1
                   Tracking({0.1, 0.5, 1.0}, {0.0, 0.0, 0.0})};  // r1: stay still, little force
  Cart<double>(kTrueDrag, kTrueGain, kWind, &problem.truth);
  problem.initial = {Eigen::Vector2d::Zero(), Eigen::Matrix2d(Eigen::Vector2d(0.01, 0.0).asDiagonal())};
  return problem;
}

std::unique_ptr<LinearGaussianModelClass> MakeLinearPointModel() {
  return std::make_unique<LinearPointModel>();
}

}  // namespace linear_point
