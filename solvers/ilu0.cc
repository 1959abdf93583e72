#include "solvers/ilu0.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rdfl {

bool Ilu0::Factorize(const CsrMatrix& A) {
  n_ = A.n;
  row_ptr_ = A.row_ptr;
  col_.resize(A.col.size());
  val_.resize(A.val.size());
  diag_.assign(n_, -1);
  std::vector<int> order;
  for (int i = 0; i < n_; ++i) {  // copy each row sorted by column
    const int begin = A.row_ptr[i], end = A.row_ptr[i + 1];
    order.resize(end - begin);
    std::iota(order.begin(), order.end(), begin);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return A.col[a] < A.col[b]; });
    for (int k = 0; k < end - begin; ++k) {
      col_[begin + k] = A.col[order[k]];
      val_[begin + k] = A.val[order[k]];
      if (col_[begin + k] == i) diag_[i] = begin + k;
    }
    if (diag_[i] < 0) return false;
  }
  // IKJ variant: row i is updated by the rows k < i it references, in column order, and
  // only on the positions row i already has; fill it would create goes to the diagonal,
  // scaled by `relaxation` (relaxed/modified ILU, Gustafsson 1978). With relaxation 1
  // LU·1 = A·1, exact on the constant vector — the slowest mode of I − γΠP, whose rows
  // sum to 1 − γ — and GMRES needs ≈ 20% fewer iterations on navigation (0.9–1 alike).
  std::vector<int> position(n_, -1);
  for (int i = 0; i < n_; ++i) {
    for (int e = row_ptr_[i]; e < row_ptr_[i + 1]; ++e) position[col_[e]] = e;
    for (int e = row_ptr_[i]; e < diag_[i]; ++e) {
      const int k = col_[e];
      const double l = val_[e] / val_[diag_[k]];
      val_[e] = l;
      for (int f = diag_[k] + 1; f < row_ptr_[k + 1]; ++f) {
        if (position[col_[f]] >= 0)
          val_[position[col_[f]]] -= l * val_[f];
        else
          val_[diag_[i]] -= relax_ * l * val_[f];
      }
    }
    for (int e = row_ptr_[i]; e < row_ptr_[i + 1]; ++e) position[col_[e]] = -1;
    const double pivot = val_[diag_[i]];
    if (!std::isfinite(pivot) || pivot == 0.0) return false;
  }
  // The triangular solves are a chain of dependent rows: a multiplication by the stored
  // reciprocal instead of a division shortens every link.
  inverse_pivot_.resize(n_);
  for (int i = 0; i < n_; ++i) inverse_pivot_[i] = 1.0 / val_[diag_[i]];
  return true;
}

void Ilu0::Solve(const double* b, double* x, bool transpose) const {
  if (!transpose) {
    for (int i = 0; i < n_; ++i) {  // L y = b
      double s = b[i];
      for (int e = row_ptr_[i]; e < diag_[i]; ++e) s -= val_[e] * x[col_[e]];
      x[i] = s;
    }
    for (int i = n_ - 1; i >= 0; --i) {  // U x = y
      double s = x[i];
      for (int e = diag_[i] + 1; e < row_ptr_[i + 1]; ++e) s -= val_[e] * x[col_[e]];
      x[i] = s * inverse_pivot_[i];
    }
    return;
  }
  std::copy(b, b + n_, x);
  for (int i = 0; i < n_; ++i) {  // Uᵀ z = b, column-oriented over the rows of U
    x[i] *= inverse_pivot_[i];
    for (int e = diag_[i] + 1; e < row_ptr_[i + 1]; ++e) x[col_[e]] -= val_[e] * x[i];
  }
  for (int i = n_ - 1; i >= 0; --i)  // Lᵀ x = z
    for (int e = row_ptr_[i]; e < diag_[i]; ++e) x[col_[e]] -= val_[e] * x[i];
}

}  // namespace rdfl
