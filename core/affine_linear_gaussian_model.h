#pragma once
// The simplest linear-Gaussian model class: (A, B, c) affine in θ, Σ fixed,
//   (A, B, c)(θ) = (A0, B0, c0) + Σ_i θ_i (A_i, B_i, c_i).
// AllEntries() makes θ the entries of A, B and c themselves (p = n² + nm + n), the
// "least-squares" model class; the bench varies p through the number of directions.
#include <vector>

#include "core/linear_gaussian_model.h"

namespace rdfl {

struct AffineDirection {
  Eigen::MatrixXd A, B;
  Eigen::VectorXd c;
};

class AffineLinearGaussianModel : public LinearGaussianModelClass {
 public:
  // Throws InputError if a direction's shapes differ from the base's.
  AffineLinearGaussianModel(LinearGaussian<double> base, std::vector<AffineDirection> directions,
                            Eigen::VectorXd default_theta, double bound = 1e3);
  // θ = (vec(A) column-major, vec(B) column-major, c), default θ = the entries of `at`.
  static AffineLinearGaussianModel AllEntries(const LinearGaussian<double>& at, double bound = 1e3);

  int num_params() const override { return static_cast<int>(directions_.size()); }
  int state_dim() const override { return base_.state_dim(); }
  int control_dim() const override { return base_.control_dim(); }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override { return default_theta_; }
  RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()

 private:
  LinearGaussian<double> base_;
  std::vector<AffineDirection> directions_;
  Eigen::VectorXd default_theta_;
  double bound_;
};

}  // namespace rdfl
