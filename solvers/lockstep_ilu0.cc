#include "solvers/lockstep_ilu0.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rdfl {

int LockstepIlu0::Factorize(const LockstepSystems& A) {
  n_ = A.n;
  count_ = A.count;
  const int B = count_;
  row_ptr_ = A.row_ptr;
  col_.resize(A.col.size());
  val_.resize(A.val.size());
  diag_.assign(n_, -1);
  usable_.assign(B, 1);
  std::vector<int> order;
  bool has_diagonal = true;
  for (int i = 0; i < n_; ++i) {  // each row sorted by column, as Ilu0::Factorize
    const int begin = A.row_ptr[i], end = A.row_ptr[i + 1];
    order.resize(end - begin);
    std::iota(order.begin(), order.end(), begin);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return A.col[a] < A.col[b]; });
    for (int k = 0; k < end - begin; ++k) {
      col_[begin + k] = A.col[order[k]];
      std::copy_n(&A.val[static_cast<std::size_t>(order[k]) * B], B,
                  &val_[static_cast<std::size_t>(begin + k) * B]);
      if (col_[begin + k] == i) diag_[i] = begin + k;
    }
    if (diag_[i] < 0) has_diagonal = false;
  }
  if (!has_diagonal) {
    usable_.assign(B, 0);
    std::fill(val_.begin(), val_.end(), 0.0);
    for (int i = 0; i < n_; ++i) diag_[i] = std::max(diag_[i], row_ptr_[i]);  // any in-row slot; unused
    inverse_pivot_.assign(static_cast<std::size_t>(n_) * B, 1.0);
    // Without a diagonal the identity factors are not L·U of anything: Solve copies b.
    return 0;
  }
  DispatchWidth(B, [&](auto width) { FactorizeBlock<decltype(width)::value>(); });
  return static_cast<int>(std::count(usable_.begin(), usable_.end(), 1));
}

template <int kWidth>
void LockstepIlu0::FactorizeBlock() {
  const int B = kWidth > 0 ? kWidth : count_;
  double* val = val_.data();
  auto at = [&](int e) { return val + static_cast<std::size_t>(e) * B; };
  // The IKJ elimination of Ilu0::Factorize, with each multiplier and update done for the B
  // systems side by side (the same operations in the same order for each of them).
  std::vector<int> position(n_, -1);
  double l[kWidth > 0 ? kWidth : LockstepSystems::kMaxCount];
  for (int i = 0; i < n_; ++i) {
    for (int e = row_ptr_[i]; e < row_ptr_[i + 1]; ++e) position[col_[e]] = e;
    double* d = at(diag_[i]);
    for (int e = row_ptr_[i]; e < diag_[i]; ++e) {
      const int k = col_[e];
      double* v = at(e);
      const double* pivot = at(diag_[k]);
      for (int b = 0; b < B; ++b) v[b] = l[b] = v[b] / pivot[b];
      for (int f = diag_[k] + 1; f < row_ptr_[k + 1]; ++f) {
        const double* u = at(f);
        if (position[col_[f]] >= 0) {
          double* t = at(position[col_[f]]);
          for (int b = 0; b < B; ++b) t[b] -= l[b] * u[b];
        } else {
          for (int b = 0; b < B; ++b) d[b] -= relax_ * l[b] * u[b];
        }
      }
    }
    for (int e = row_ptr_[i]; e < row_ptr_[i + 1]; ++e) position[col_[e]] = -1;
    for (int b = 0; b < B; ++b)
      if (!std::isfinite(d[b]) || d[b] == 0.0) usable_[b] = 0;
  }
  inverse_pivot_.resize(static_cast<std::size_t>(n_) * B);
  for (int i = 0; i < n_; ++i)
    for (int b = 0; b < B; ++b) inverse_pivot_[static_cast<std::size_t>(i) * B + b] = 1.0 / at(diag_[i])[b];
  // An unusable system (its elimination may have produced Inf or NaN) gets identity factors,
  // so that solving with it is harmless to the block and its values are never looked at.
  for (int b = 0; b < B; ++b) {
    if (usable_[b]) continue;
    for (int i = 0; i < n_; ++i) {
      for (int e = row_ptr_[i]; e < row_ptr_[i + 1]; ++e) at(e)[b] = e == diag_[i] ? 1.0 : 0.0;
      inverse_pivot_[static_cast<std::size_t>(i) * B + b] = 1.0;
    }
  }
}

void LockstepIlu0::Solve(const double* b, double* x, bool transpose) const {
  DispatchWidth(count_, [&](auto width) { SolveBlock<decltype(width)::value>(b, x, transpose); });
}

template <int kWidth>
void LockstepIlu0::SolveBlock(const double* rhs, double* x, bool transpose) const {
  const int B = kWidth > 0 ? kWidth : count_;
  const double* val = val_.data();
  const double* inv = inverse_pivot_.data();
  auto at = [B](const double* p, int i) { return p + static_cast<std::size_t>(i) * B; };
  auto at_mut = [B](double* p, int i) { return p + static_cast<std::size_t>(i) * B; };
  double s[kWidth > 0 ? kWidth : LockstepSystems::kMaxCount];
  if (!transpose) {
    for (int i = 0; i < n_; ++i) {  // L y = b
      for (int k = 0; k < B; ++k) s[k] = at(rhs, i)[k];
      for (int e = row_ptr_[i]; e < diag_[i]; ++e) {
        const double *v = at(val, e), *xc = at(x, col_[e]);
        for (int k = 0; k < B; ++k) s[k] -= v[k] * xc[k];
      }
      for (int k = 0; k < B; ++k) at_mut(x, i)[k] = s[k];
    }
    for (int i = n_ - 1; i >= 0; --i) {  // U x = y
      for (int k = 0; k < B; ++k) s[k] = at(x, i)[k];
      for (int e = diag_[i] + 1; e < row_ptr_[i + 1]; ++e) {
        const double *v = at(val, e), *xc = at(x, col_[e]);
        for (int k = 0; k < B; ++k) s[k] -= v[k] * xc[k];
      }
      for (int k = 0; k < B; ++k) at_mut(x, i)[k] = s[k] * at(inv, i)[k];
    }
    return;
  }
  std::copy(rhs, rhs + static_cast<std::size_t>(n_) * B, x);
  for (int i = 0; i < n_; ++i) {  // Uᵀ z = b, column-oriented over the rows of U
    double* xi = at_mut(x, i);
    for (int k = 0; k < B; ++k) xi[k] *= at(inv, i)[k];
    for (int e = diag_[i] + 1; e < row_ptr_[i + 1]; ++e) {
      const double* v = at(val, e);
      double* xc = at_mut(x, col_[e]);
      for (int k = 0; k < B; ++k) xc[k] -= v[k] * xi[k];
    }
  }
  for (int i = n_ - 1; i >= 0; --i) {  // Lᵀ x = z
    const double* xi = at(x, i);
    for (int e = row_ptr_[i]; e < diag_[i]; ++e) {
      const double* v = at(val, e);
      double* xc = at_mut(x, col_[e]);
      for (int k = 0; k < B; ++k) xc[k] -= v[k] * xi[k];
    }
  }
}

}  // namespace rdfl
