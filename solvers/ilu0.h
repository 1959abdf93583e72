#pragma once
// Incomplete LU without fill, ILU(0) (Saad, Iterative Methods, Alg. 10.4 and §10.3.5 for
// the relaxed variant), of an n × n
// CsrMatrix: L (unit lower) and U share A's sparsity pattern, so factorising and
// applying cost O(nnz(A)) whatever n — unlike a sparse LU, whose fill grows faster than
// n on 2-D grids (docs/performance.md). It is a preconditioner for GMRES on the
// discounted systems A = I − γΠP: their spectrum lies in the disc |z − 1| ≤ γ for every
// size, so preconditioned GMRES needs a number of iterations set by γ, not by n.
#include <vector>

#include "solvers/sparse_lu.h"

namespace rdfl {

class Ilu0 {
 public:
  // relaxation ∈ [0, 1]: 0 is plain ILU(0) (dropped fill discarded), 1 is modified ILU
  // (dropped fill added to the diagonal, keeping row sums).
  explicit Ilu0(double relaxation = 0.95) : relax_(relaxation) {}
  // Factorises A (columns need not be sorted; every diagonal entry must be in the
  // pattern). Returns false, leaving the object unusable, if a pivot is zero or not finite.
  bool Factorize(const CsrMatrix& A);
  // x = (LU)⁻¹ b or (LU)⁻ᵀ b; b and x are n long and may not alias.
  void Solve(const double* b, double* x, bool transpose) const;

 private:
  int n_ = 0;
  std::vector<int> row_ptr_, col_, diag_;    // rows sorted by column; diag_[i]: position of (i, i)
  std::vector<double> val_, inverse_pivot_;  // L below the diagonal (unit diagonal implied), U on and above
  double relax_;
};

}  // namespace rdfl
