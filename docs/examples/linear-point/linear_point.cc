// The linear-point example's model class and problem (declared in linear_point.h; the
// domain and its registration are linear_point_domain.cc). Only installed headers (core/).
#include "linear_point.h"

namespace linear_point {

using namespace rdfl;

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
