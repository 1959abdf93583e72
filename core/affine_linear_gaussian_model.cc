#include "core/affine_linear_gaussian_model.h"

#include "core/error.h"

namespace rdfl {

AffineLinearGaussianModel::AffineLinearGaussianModel(LinearGaussian<double> base,
                                                     std::vector<AffineDirection> directions,
                                                     Eigen::VectorXd default_theta, double bound)
    : base_(std::move(base)),
      directions_(std::move(directions)),
      default_theta_(std::move(default_theta)),
      bound_(bound) {
  ValidateLinearGaussian(base_, "affine model base");
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    const AffineDirection& d = directions_[i];
    if (d.A.rows() != base_.A.rows() || d.A.cols() != base_.A.cols() || d.B.rows() != base_.B.rows() ||
        d.B.cols() != base_.B.cols() || d.c.size() != base_.c.size())
      throw InputError(Cat("affine model: direction ", i, " has shapes different from the base's"));
  }
  if (default_theta_.size() != num_params())
    throw InputError(Cat("affine model: default theta has ", default_theta_.size(), " entries for ",
                         num_params(), " directions"));
  if (!(bound_ > 0)) throw InputError("affine model: bound must be > 0");
}

AffineLinearGaussianModel AffineLinearGaussianModel::AllEntries(const LinearGaussian<double>& at,
                                                                double bound) {
  const int n = at.state_dim(), m = at.control_dim();
  LinearGaussian<double> zero{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, m),
                              Eigen::VectorXd::Zero(n), at.Sigma};
  std::vector<AffineDirection> directions;
  Eigen::VectorXd theta(n * n + n * m + n);
  int i = 0;
  auto unit = [&]() { return AffineDirection{zero.A, zero.B, zero.c}; };
  for (int col = 0; col < n; ++col)
    for (int row = 0; row < n; ++row, ++i) {
      directions.push_back(unit());
      directions.back().A(row, col) = 1.0;
      theta(i) = at.A(row, col);
    }
  for (int col = 0; col < m; ++col)
    for (int row = 0; row < n; ++row, ++i) {
      directions.push_back(unit());
      directions.back().B(row, col) = 1.0;
      theta(i) = at.B(row, col);
    }
  for (int row = 0; row < n; ++row, ++i) {
    directions.push_back(unit());
    directions.back().c(row) = 1.0;
    theta(i) = at.c(row);
  }
  return AffineLinearGaussianModel(zero, std::move(directions), theta, bound);
}

Eigen::VectorXd AffineLinearGaussianModel::lower_bounds() const {
  return Eigen::VectorXd::Constant(num_params(), -bound_);
}
Eigen::VectorXd AffineLinearGaussianModel::upper_bounds() const {
  return Eigen::VectorXd::Constant(num_params(), bound_);
}

template <class T>
void AffineLinearGaussianModel::EvaluateT(const T* theta, LinearGaussian<T>* out) const {
  out->A = base_.A.cast<T>();
  out->B = base_.B.cast<T>();
  out->c = base_.c.cast<T>();
  out->Sigma = base_.Sigma.cast<T>();
  // Entry by entry, skipping zeros: AllEntries' directions are unit matrices, and a
  // cast of each direction to Jets would allocate three Jet matrices per direction.
  auto add = [](const auto& direction, const T& t, auto* target) {
    for (Eigen::Index j = 0; j < direction.size(); ++j)
      if (direction.data()[j] != 0.0) target->data()[j] += direction.data()[j] * t;
  };
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    add(directions_[i].A, theta[i], &out->A);
    add(directions_[i].B, theta[i], &out->B);
    add(directions_[i].c, theta[i], &out->c);
  }
}

RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(AffineLinearGaussianModel)

}  // namespace rdfl
