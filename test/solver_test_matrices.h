#pragma once
// Small discounted systems I − γ M (M row-stochastic on a 5-point grid stencil) shared by
// the tests of the linear solvers (sparse LU, GMRES, SystemSolver).
#include <random>
#include <vector>

#include "solvers/sparse_lu.h"

namespace rdfl::test {

// I − γ M on an N × N grid, M's rows random positive weights over the stencil (diagonal
// included), so A is non-symmetric and diagonally dominant for γ < 1.
inline CsrMatrix DiscountedGrid(int N, double gamma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  CsrMatrix A;
  A.n = N * N;
  A.row_ptr.push_back(0);
  for (int s = 0; s < N * N; ++s) {
    const int x = s % N, y = s / N;
    std::vector<int> cols;
    if (y > 0) cols.push_back(s - N);
    if (x > 0) cols.push_back(s - 1);
    cols.push_back(s);
    if (x + 1 < N) cols.push_back(s + 1);
    if (y + 1 < N) cols.push_back(s + N);
    std::vector<double> p(cols.size());
    double sum = 0.0;
    for (double& v : p) sum += (v = u(rng));
    for (std::size_t k = 0; k < cols.size(); ++k) {
      A.col.push_back(cols[k]);
      A.val.push_back((cols[k] == s ? 1.0 : 0.0) - gamma * p[k] / sum);
    }
    A.row_ptr.push_back(static_cast<int>(A.col.size()));
  }
  return A;
}

// max_i |(op(A) x − b)_i|.
inline double MaxResidual(const CsrMatrix& A, bool transpose, const std::vector<double>& x,
                          const std::vector<double>& b) {
  std::vector<double> r(b);
  for (int i = 0; i < A.n; ++i)
    for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) {
      if (transpose)
        r[A.col[e]] -= A.val[e] * x[i];
      else
        r[i] -= A.val[e] * x[A.col[e]];
    }
  double m = 0.0;
  for (double v : r) m = std::max(m, std::abs(v));
  return m;
}

inline std::vector<double> Ramp(int n) {
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + 0.01 * i;
  return b;
}

}  // namespace rdfl::test
