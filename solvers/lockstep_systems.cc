#include "solvers/lockstep_systems.h"

#include <algorithm>

#include "core/error.h"

namespace rdfl {

LockstepSystems LockstepSystems::Interleave(const std::vector<const CsrMatrix*>& systems,
                                            const std::string& where) {
  const int count = static_cast<int>(systems.size());
  if (count < 1 || count > kMaxCount)
    throw InputError(Cat(where, ": a lockstep block holds 1 to ", kMaxCount, " systems, got ", count));
  const CsrMatrix& first = *systems.front();
  for (int b = 1; b < count; ++b)
    if (systems[b]->n != first.n || systems[b]->row_ptr != first.row_ptr || systems[b]->col != first.col)
      throw InputError(Cat(where, ": system ", b, " of a lockstep block has another sparsity pattern"));
  LockstepSystems out;
  out.n = first.n;
  out.count = count;
  out.row_ptr = first.row_ptr;
  out.col = first.col;
  out.val.resize(first.val.size() * count);
  for (int b = 0; b < count; ++b)
    for (std::size_t e = 0; e < first.val.size(); ++e) out.val[e * count + b] = systems[b]->val[e];
  return out;
}

CsrMatrix LockstepSystems::System(int b) const {
  CsrMatrix A;
  A.n = n;
  A.row_ptr = row_ptr;
  A.col = col;
  A.val.resize(col.size());
  for (std::size_t e = 0; e < col.size(); ++e) A.val[e] = val[e * count + b];
  return A;
}

namespace {

// kWidth = count, or 0 when the count is known at run time only.
template <int kWidth>
void ApplyBlock(const LockstepSystems& A, bool transpose, const double* x, double* y) {
  const int B = kWidth > 0 ? kWidth : A.count;
  const int* row_ptr = A.row_ptr.data();
  const int* col = A.col.data();
  const double* val = A.val.data();
  if (transpose) {
    std::fill(y, y + static_cast<std::size_t>(A.n) * B, 0.0);
    for (int i = 0; i < A.n; ++i) {
      const double* xi = x + static_cast<std::size_t>(i) * B;
      for (int e = row_ptr[i]; e < row_ptr[i + 1]; ++e) {
        const double* v = val + static_cast<std::size_t>(e) * B;
        double* yc = y + static_cast<std::size_t>(col[e]) * B;
        for (int b = 0; b < B; ++b) yc[b] += v[b] * xi[b];
      }
    }
    return;
  }
  double acc[kWidth > 0 ? kWidth : LockstepSystems::kMaxCount];
  for (int i = 0; i < A.n; ++i) {
    for (int b = 0; b < B; ++b) acc[b] = 0.0;
    for (int e = row_ptr[i]; e < row_ptr[i + 1]; ++e) {
      const double* v = val + static_cast<std::size_t>(e) * B;
      const double* xc = x + static_cast<std::size_t>(col[e]) * B;
      for (int b = 0; b < B; ++b) acc[b] += v[b] * xc[b];
    }
    double* yi = y + static_cast<std::size_t>(i) * B;
    for (int b = 0; b < B; ++b) yi[b] = acc[b];
  }
}

}  // namespace

void ApplyLockstep(const LockstepSystems& A, bool transpose, const double* x, double* y) {
  DispatchWidth(A.count, [&](auto width) { ApplyBlock<decltype(width)::value>(A, transpose, x, y); });
}

}  // namespace rdfl
