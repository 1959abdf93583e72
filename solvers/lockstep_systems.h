#pragma once
// B linear systems with one sparsity pattern, stored for lockstep solves. The preference
// terms of one θ share P_θ's and P*'s patterns and differ only in their policies, so their
// state-level matrices A_w = I − γ Π_w P (solvers/state_system.h) have one pattern and B
// value sets. Storing the values interleaved, val[e·B + b] for entry e of system b, and
// vectors the same way, x[i·B + b], lets one pass over the pattern serve all B systems:
// each column index is loaded once for B products, a gather x[col] becomes B contiguous
// loads, and the dependent chain of a triangular sweep is walked once for B systems.
//
// Every kernel does, for each system b, exactly the arithmetic of its single-system twin
// (solvers/gmres.cc Apply, solvers/ilu0.cc) in the same order: the inner loop over b only
// runs B independent copies side by side, so system b's result does not depend on B nor
// on which systems share the block.
#include <string>
#include <type_traits>
#include <vector>

#include "solvers/sparse_lu.h"

namespace rdfl {

struct LockstepSystems {
  // More systems than this in one block would not vectorise better and only multiply the
  // working set (a block's vectors are B·n long).
  static constexpr int kMaxCount = 64;

  int n = 0, count = 0;  // count = B
  std::vector<int> row_ptr, col;
  std::vector<double> val;  // val[e * count + b]

  // Interleaves `systems` (1 ≤ B ≤ kMaxCount, all with the pattern of the first: the same n,
  // row_ptr and col, else InputError naming `where`).
  static LockstepSystems Interleave(const std::vector<const CsrMatrix*>& systems, const std::string& where);
  CsrMatrix System(int b) const;  // system b on its own (tests, fallbacks)
};

// y = op(A_b) x_b for every b, x and y interleaved (n · count, may not alias).
void ApplyLockstep(const LockstepSystems& A, bool transpose, const double* x, double* y);

// Calls f(std::integral_constant<int, W>) with W = count for the widths the kernels are
// compiled for (1, 2, 4, 8: the inner loop over b unrolled and vectorised), W = 0 (the
// count known at run time only) otherwise.
template <class F>
void DispatchWidth(int count, F&& f) {
  switch (count) {
    case 1:
      f(std::integral_constant<int, 1>{});
      break;
    case 2:
      f(std::integral_constant<int, 2>{});
      break;
    case 4:
      f(std::integral_constant<int, 4>{});
      break;
    case 8:
      f(std::integral_constant<int, 8>{});
      break;
    default:
      f(std::integral_constant<int, 0>{});
      break;
  }
}

}  // namespace rdfl
