// ILU(0) (solvers/ilu0.h): exact where LU has no fill, a preconditioner that makes
// GMRES converge on the discounted state-level systems in few iterations otherwise.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "solvers/gmres.h"
#include "solvers/ilu0.h"

using namespace rdfl;

namespace {

// I − γ M for a random row-stochastic M on a pattern given by `neighbours` (with the
// diagonal), columns stored in a scrambled order to exercise the sort.
CsrMatrix Discounted(int n, double gamma, const std::vector<std::vector<int>>& neighbours,
                     std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  CsrMatrix A;
  A.n = n;
  A.row_ptr.push_back(0);
  for (int i = 0; i < n; ++i) {
    std::vector<double> p(neighbours[i].size());
    double sum = 0.0;
    for (double& x : p) sum += (x = u(rng));
    for (std::size_t k = neighbours[i].size(); k-- > 0;) {  // reversed: unsorted columns
      const int j = neighbours[i][k];
      A.col.push_back(j);
      A.val.push_back((i == j ? 1.0 : 0.0) - gamma * p[k] / sum);
    }
    A.row_ptr.push_back(static_cast<int>(A.col.size()));
  }
  return A;
}

// The 5-point stencil of an N × N grid (row-major states), diagonal included.
std::vector<std::vector<int>> GridNeighbours(int N) {
  std::vector<std::vector<int>> nb(N * N);
  for (int s = 0; s < N * N; ++s) {
    const int x = s % N, y = s / N;
    if (y > 0) nb[s].push_back(s - N);
    if (x > 0) nb[s].push_back(s - 1);
    nb[s].push_back(s);
    if (x + 1 < N) nb[s].push_back(s + 1);
    if (y + 1 < N) nb[s].push_back(s + N);
  }
  return nb;
}

double MaxAbsResidual(const CsrMatrix& A, bool transpose, const std::vector<double>& x,
                      const std::vector<double>& b) {
  std::vector<double> y(A.n);
  Apply(A, transpose, x.data(), y.data());
  double r = 0.0;
  for (int i = 0; i < A.n; ++i) r = std::max(r, std::abs(y[i] - b[i]));
  return r;
}

}  // namespace

TEST_CASE("ILU(0) is the exact LU of a tridiagonal matrix: solves in A and in Aᵀ") {
  std::mt19937 rng(3);
  const int n = 50;
  std::vector<std::vector<int>> nb(n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) nb[i].push_back(j);
  const CsrMatrix A = Discounted(n, 0.9, nb, rng);
  Ilu0 ilu;
  REQUIRE(ilu.Factorize(A));
  std::vector<double> b(n), x(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(i + 1.0);
  for (bool transpose : {false, true}) {
    INFO("transpose ", transpose);
    ilu.Solve(b.data(), x.data(), transpose);
    CHECK(MaxAbsResidual(A, transpose, x, b) < 1e-13);
  }
}

TEST_CASE("ILU(0)-preconditioned GMRES solves a 2-D discounted grid system, both ways, in few iterations") {
  std::mt19937 rng(5);
  const int N = 40, n = N * N;
  const CsrMatrix A = Discounted(n, 0.95, GridNeighbours(N), rng);
  Ilu0 ilu;
  REQUIRE(ilu.Factorize(A));
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = std::cos(0.3 * i);
  const GmresOptions options{1e-13, 300, 60};
  for (bool transpose : {false, true}) {
    INFO("transpose ", transpose);
    std::vector<double> with(n, 0.0), without(n, 0.0);
    const Preconditioner M = [&](const double* v, double* out) { ilu.Solve(v, out, transpose); };
    const Preconditioner identity = [&](const double* v, double* out) { std::copy(v, v + n, out); };
    const GmresResult r = Gmres(A, transpose, b, M, options, &with);
    const GmresResult plain = Gmres(A, transpose, b, identity, options, &without);
    REQUIRE(r.converged);
    CHECK(r.relative_residual <= 1e-13);
    CHECK(MaxAbsResidual(A, transpose, with, b) < 1e-11);
    // The preconditioner earns its keep: fewer iterations than plain GMRES.
    CHECK(r.iterations < plain.iterations);
    MESSAGE("ILU(0) GMRES ", r.iterations, " iterations, plain ", plain.iterations,
            std::string(plain.converged ? "" : " (not converged)"));
  }
}

TEST_CASE("modified ILU (relaxation 1) is exact on the constant vector, plain ILU(0) is not") {
  std::mt19937 rng(7);
  const int N = 20, n = N * N;
  const CsrMatrix A = Discounted(n, 0.95, GridNeighbours(N), rng);
  std::vector<double> ones(n, 1.0), A_ones(n), x(n);
  Apply(A, false, ones.data(), A_ones.data());
  auto max_error = [&](double relaxation) {
    Ilu0 ilu(relaxation);
    REQUIRE(ilu.Factorize(A));
    ilu.Solve(A_ones.data(), x.data(), false);
    double e = 0.0;
    for (double v : x) e = std::max(e, std::abs(v - 1.0));
    return e;
  };
  CHECK(max_error(1.0) < 1e-12);
  CHECK(max_error(0.0) > 1e-3);
}

TEST_CASE("ILU(0) reports a zero pivot or a missing diagonal instead of dividing by zero") {
  CsrMatrix A;
  A.n = 2;
  A.row_ptr = {0, 1, 2};
  A.col = {1, 0};  // no diagonal entries
  A.val = {1.0, 1.0};
  Ilu0 ilu;
  CHECK_FALSE(ilu.Factorize(A));
  A.col = {0, 1};
  A.val = {0.0, 1.0};  // zero pivot
  CHECK_FALSE(ilu.Factorize(A));
}
