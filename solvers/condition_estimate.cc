#include "solvers/condition_estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rdfl {

namespace {

double Norm1(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += std::abs(v);
  return s;
}

}  // namespace

double NormInf(const CsrMatrix& A) {
  double norm = 0.0;
  for (int i = 0; i < A.n; ++i) {
    double row = 0.0;
    for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) row += std::abs(A.val[e]);
    norm = std::max(norm, row);
  }
  return norm;
}

double EstimateInverseNormInf(const CsrMatrix& A, SystemSolver& solver, const GmresOptions& options,
                              const std::string& where, SolveStats* solves) {
  SolveStats own;
  if (!solves) solves = &own;
  // Hager's iteration for ‖B‖₁ with B = A⁻ᵀ: B x solves Aᵀ y = x, Bᵀ ξ solves A z = ξ.
  const int n = A.n;
  if (n == 0) return 0.0;
  std::vector<double> x(n, 1.0 / n), y(n, 0.0), xi(n), z(n, 0.0);
  double estimate = 0.0;
  int last_j = -1;
  for (int iteration = 0; iteration < 5; ++iteration) {
    std::fill(y.begin(), y.end(), 0.0);
    solves->Add(solver.Solve(A, true, x, options, &y, where).Counts());
    const double norm = Norm1(y);
    if (iteration > 0 && norm <= estimate) break;
    estimate = norm;
    for (int i = 0; i < n; ++i) xi[i] = y[i] >= 0.0 ? 1.0 : -1.0;
    std::fill(z.begin(), z.end(), 0.0);
    solves->Add(solver.Solve(A, false, xi, options, &z, where).Counts());
    int j = 0;
    for (int i = 1; i < n; ++i)
      if (std::abs(z[i]) > std::abs(z[j])) j = i;
    double ztx = 0.0;
    for (int i = 0; i < n; ++i) ztx += z[i] * x[i];
    if (iteration > 0 && (std::abs(z[j]) <= ztx || j == last_j)) break;
    last_j = j;
    std::fill(x.begin(), x.end(), 0.0);
    x[j] = 1.0;
  }
  // Higham's extra test vector, which catches the matrices Hager's iteration misses.
  for (int i = 0; i < n; ++i) x[i] = (i % 2 ? -1.0 : 1.0) * (1.0 + (n > 1 ? double(i) / (n - 1) : 0.0));
  std::fill(y.begin(), y.end(), 0.0);
  solves->Add(solver.Solve(A, true, x, options, &y, where).Counts());
  return std::max(estimate, 2.0 * Norm1(y) / (3.0 * n));
}

double ConditionInf(const CsrMatrix& A, double gamma, SystemSolver& solver, const GmresOptions& options,
                    const std::string& where, SolveStats* solves) {
  const double inverse =
      gamma < 1.0 ? 1.0 / (1.0 - gamma) : EstimateInverseNormInf(A, solver, options, where, solves);
  return NormInf(A) * inverse;
}

}  // namespace rdfl
