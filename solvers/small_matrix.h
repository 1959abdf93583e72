#pragma once
// Workspaces of the soft-LQR double sweeps (soft_lqr.cc, linear_gaussian_return.cc,
// autodiff/lqr_gradient.cc). At n + m ≈ 10 the heap allocation of a temporary costs as
// much as the product that fills it, so up to n + m = kSmallDim the sweeps use matrices
// of bounded size on the stack, and dynamic ones above (one template body, two types).
#include <Eigen/Core>

namespace rdfl {

constexpr int kSmallDim = 16;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSmallDim, kSmallDim>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kSmallDim, 1>;

// *out = lhs · rhs for a product known to be symmetric (X P Xᵀ, Fᵀ W F): only the lower
// triangle is computed (coefficient by coefficient), then mirrored.
template <class Out, class Lhs, class Rhs>
void AssignSymmetricProduct(const Lhs& lhs, const Rhs& rhs, Out* out) {
  out->resize(lhs.rows(), rhs.cols());
  out->template triangularView<Eigen::Lower>() = lhs.lazyProduct(rhs);
  out->template triangularView<Eigen::StrictlyUpper>() = out->transpose();
}

}  // namespace rdfl
