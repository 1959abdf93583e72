#include "domains/point_mass/point_mass_model.h"

namespace rdfl {

PointMassModel::PointMassModel(const PointMassOptions& options)
    : dt_(options.dt), mass_(options.mass), velocity_noise_(options.velocity_noise) {
  options.Validate();
}

Eigen::VectorXd PointMassModel::lower_bounds() const { return Eigen::Vector3d(0.0, 0.0, 0.2); }
Eigen::VectorXd PointMassModel::upper_bounds() const { return Eigen::Vector3d(5.0, 5.0, 3.0); }
Eigen::VectorXd PointMassModel::default_theta() const { return Eigen::Vector3d(0.5, 0.5, 1.0 / mass_); }

template <class T>
void PointMassModel::EvaluateT(const T* theta, LinearGaussian<T>* out) const {
  out->A = MatrixX<T>::Identity(4, 4);
  out->B = MatrixX<T>::Zero(4, 2);
  out->c = VectorX<T>::Zero(4);
  out->Sigma = MatrixX<T>::Zero(4, 4);
  for (int axis = 0; axis < 2; ++axis) {
    out->A(axis, 2 + axis) = T(dt_);
    out->A(2 + axis, 2 + axis) = T(1.0) - T(dt_) * theta[axis];
    out->B(2 + axis, axis) = T(dt_) * theta[2];
    out->Sigma(2 + axis, 2 + axis) = T(velocity_noise_ * velocity_noise_);
  }
}

RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(PointMassModel)

}  // namespace rdfl
