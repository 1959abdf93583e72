#pragma once
// ILU(0) of B matrices with one sparsity pattern (solvers/lockstep_systems.h): one sorted
// pattern, B interleaved value sets. System b's factors and solves are exactly those of
// Ilu0 (solvers/ilu0.h) on system b alone, bit for bit; a zero pivot in one system marks
// that system unusable and leaves the others alone.
#include <vector>

#include "solvers/lockstep_systems.h"

namespace rdfl {

class LockstepIlu0 {
 public:
  explicit LockstepIlu0(double relaxation = 0.95) : relax_(relaxation) {}
  // Factorises every system of A; returns how many succeeded (usable(b) says which).
  // A missing diagonal entry (a pattern property) fails them all.
  int Factorize(const LockstepSystems& A);
  bool usable(int b) const { return usable_[b] != 0; }
  int count() const { return count_; }
  // x = (L_b U_b)⁻¹ b or (L_b U_b)⁻ᵀ b for every b, interleaved (n · count, may not alias).
  // An unusable system's factors are the identity, so its part of x is its part of b.
  void Solve(const double* b, double* x, bool transpose) const;

 private:
  template <int kWidth>
  void FactorizeBlock();
  template <int kWidth>
  void SolveBlock(const double* b, double* x, bool transpose) const;

  int n_ = 0, count_ = 0;
  std::vector<int> row_ptr_, col_, diag_;    // rows sorted by column; diag_[i]: position of (i, i)
  std::vector<double> val_, inverse_pivot_;  // interleaved as LockstepSystems::val
  std::vector<char> usable_;
  double relax_;
};

}  // namespace rdfl
