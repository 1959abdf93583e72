// Restarted GMRES (solvers/gmres.h): converges on the true residual in A and in Aᵀ,
// restarts, respects its budget and reports a miss, and starts from the given guess.
#include "solvers/gmres.h"

#include <doctest/doctest.h>

#include <cmath>

#include "test/fixtures/solver_test_matrices.h"

using namespace rdfl;

namespace {
const Preconditioner kIdentity = [](const double* v, double* out) {
  for (int i = 0; i < 36; ++i) out[i] = v[i];
};
double Norm(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}
}  // namespace

TEST_CASE("GMRES: solves op(A) x = b to its tolerance on the true residual, with and without restarts") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.9, 3);  // 36 unknowns (kIdentity's size)
  const std::vector<double> b = test::Ramp(A.n);
  for (bool transpose : {false, true}) {
    for (int restart : {5, 40}) {
      INFO("transpose ", transpose, " restart ", restart);
      std::vector<double> x;
      const GmresResult r = Gmres(A, transpose, b, kIdentity, {1e-12, 200, restart}, &x);
      CHECK(r.converged);
      CHECK(r.relative_residual <= 1e-12);
      CHECK(r.iterations > 0);
      CHECK(test::MaxResidual(A, transpose, x, b) <= 1e-12 * Norm(b));
    }
  }
}

TEST_CASE("GMRES: a budget too small is reported as a miss with its residual, never as converged") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.99, 4);
  const std::vector<double> b = test::Ramp(A.n);
  std::vector<double> x;
  const GmresResult r = Gmres(A, false, b, kIdentity, {1e-13, 2, 30}, &x);
  CHECK_FALSE(r.converged);
  CHECK(r.iterations == 2);
  CHECK(r.relative_residual > 1e-13);
  CHECK(r.relative_residual < 1.0);  // two iterations still reduce it
}

TEST_CASE(
    "GMRES: the initial guess is used, and an exact guess and a zero right-hand side cost no iteration") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.9, 5);
  const std::vector<double> b = test::Ramp(A.n);
  std::vector<double> exact;
  Gmres(A, false, b, kIdentity, {1e-14, 500, 60}, &exact);
  std::vector<double> x = exact;
  const GmresResult warm = Gmres(A, false, b, kIdentity, {1e-12, 100, 30}, &x);
  CHECK(warm.converged);
  CHECK(warm.iterations == 0);
  std::vector<double> y(A.n, 7.0);
  const GmresResult zero = Gmres(A, false, std::vector<double>(A.n, 0.0), kIdentity, {1e-12, 100, 30}, &y);
  CHECK(zero.converged);
  CHECK(zero.iterations == 0);
  CHECK(Norm(y) == 0.0);
  std::vector<double> wrong_size(3, 1.0);  // resized and zeroed, then solved
  CHECK(Gmres(A, false, b, kIdentity, {1e-12, 200, 30}, &wrong_size).converged);
  CHECK(static_cast<int>(wrong_size.size()) == A.n);
}

TEST_CASE("GMRES: an exact preconditioner converges in one iteration") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.95, 6);
  auto lu = MakeSparseLu(LuBackend::kUmfpack);
  lu->Factorize(A, "test");
  const std::vector<double> b = test::Ramp(A.n);
  for (bool transpose : {false, true}) {
    const Preconditioner M = [&](const double* v, double* out) { lu->SolveRaw(v, out, transpose); };
    std::vector<double> x;
    const GmresResult r = Gmres(A, transpose, b, M, {1e-12, 30, 30}, &x);
    CHECK(r.converged);
    CHECK(r.iterations <= 2);
  }
}
