// SystemSolver (solvers/system_solver.h), the seam at the linear solve: every kind
// (direct, GMRES with ILU(0), GMRES with a nearby LU) solves op(A) x = b, and each does
// the work its contract promises — counted in its SolveStats.
#include "solvers/system_solver.h"

#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"
#include "test/fixtures/solver_test_matrices.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

const GmresOptions kTight{1e-13, 30, 30};

SystemSolver Make(const std::string& kind) {
  if (kind == "direct") return SystemSolver::Direct(LuBackend::kUmfpack);
  if (kind == "ilu0")
    return SystemSolver::Iterative(LuBackend::kUmfpack, 10, Preconditioning::kIlu0, {1e-13, 300, 60});
  return SystemSolver::Iterative(LuBackend::kUmfpack, 10, Preconditioning::kNearbyLu);
}

// A nearby matrix: A's off-diagonal entries scaled by (1 + ε).
CsrMatrix Perturbed(CsrMatrix A, double eps) {
  for (int i = 0; i < A.n; ++i)
    for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e)
      if (A.col[e] != i) A.val[e] *= 1.0 + eps;
  return A;
}

}  // namespace

TEST_CASE("system solver: every kind solves plain and transposed systems, nearby matrices included") {
  const CsrMatrix A = test::DiscountedGrid(8, 0.95, 11), B = Perturbed(A, 0.01);
  const std::vector<double> b = test::Ramp(A.n);
  for (const std::string kind : {"direct", "ilu0", "nearby-lu"}) {
    SystemSolver solver = Make(kind);
    for (const CsrMatrix* M : {&A, &B})
      for (bool transpose : {false, true}) {
        INFO(kind, " transpose ", transpose);
        std::vector<double> x(A.n, 0.0);
        solver.Solve(*M, transpose, b, kTight, &x, "test");
        CHECK(test::MaxResidual(*M, transpose, x, b) < 1e-11);
      }
    CHECK(solver.iterative() == (kind != "direct"));
  }
}

TEST_CASE("system solver, direct: a prepared matrix is factorised once, any other matrix again") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.9, 12), B = Perturbed(A, 0.01);
  const std::vector<double> b = test::Ramp(A.n);
  SystemSolver solver = Make("direct");
  std::vector<double> x;
  solver.Prepare(A, "test");
  CHECK(solver.stats().factorizations == 1);
  CHECK(solver.rcond() > 0.0);
  solver.Solve(A, false, b, kTight, &x, "test");
  solver.Solve(A, true, b, kTight, &x, "test");
  CHECK(solver.stats().factorizations == 1);
  CHECK(solver.stats().direct_solves == 2);
  solver.Solve(B, false, b, kTight, &x, "test");  // not the prepared matrix: factorised, never a stale LU
  CHECK(test::MaxResidual(B, false, x, b) < 1e-12);
  CHECK(solver.stats().factorizations == 2);
  CHECK(solver.stats().symbolic_factorizations == 1);
  CHECK(solver.stats().krylov_solves == 0);
}

TEST_CASE("system solver, direct: a singular matrix is refused by name and leaves no factorisation behind") {
  const CsrMatrix singular = test::DiscountedGrid(4, 1.0, 13);  // I − M with M stochastic: singular
  const CsrMatrix good = test::DiscountedGrid(4, 0.9, 13);
  const std::vector<double> b = test::Ramp(good.n);
  SystemSolver solver = Make("direct");
  solver.Prepare(good, "good");
  const std::string message =
      test::MessageOf<NumericalError>([&] { solver.Prepare(singular, "the singular one"); });
  CHECK(message.find("the singular one") != std::string::npos);
  std::vector<double> x;
  // What failed to factorise is never solved with: asked again, it is refused again.
  CHECK_THROWS_AS(solver.Solve(singular, false, b, kTight, &x, "singular again"), NumericalError);
  solver.Solve(good, false, b, kTight, &x, "good again");
  CHECK(test::MaxResidual(good, false, x, b) < 1e-12);
}

TEST_CASE(
    "system solver, nearby LU: GMRES from the reference, a miss is factorised and becomes the reference") {
  const CsrMatrix A = test::DiscountedGrid(8, 0.95, 14);
  const std::vector<double> b = test::Ramp(A.n);
  SystemSolver solver = Make("nearby-lu");
  std::vector<double> x(A.n, 0.0);
  solver.Prepare(A, "test");  // iterative: nothing yet
  CHECK(solver.stats().factorizations == 0);
  CHECK(solver.rcond() == -1.0);
  solver.Solve(A, false, b, kTight, &x, "test");  // no reference: factorised, solved directly
  CHECK(solver.stats().factorizations == 1);
  CHECK(solver.stats().direct_solves == 1);
  const CsrMatrix near = Perturbed(A, 1e-3);
  x.assign(A.n, 0.0);
  solver.Solve(near, false, b, kTight, &x, "test");
  CHECK(solver.stats().krylov_solves == 1);
  CHECK(solver.stats().factorizations == 1);
  CHECK(test::MaxResidual(near, false, x, b) < 1e-11);
  const CsrMatrix far = Perturbed(A, 0.5);
  x.assign(A.n, 0.0);
  solver.Solve(far, true, b, {1e-13, 1, 30}, &x, "test");  // a budget of one iteration misses
  CHECK(solver.stats().krylov_fallbacks == 1);
  CHECK(solver.stats().factorizations == 2);
  CHECK(solver.lu().Holds(far));
  CHECK(test::MaxResidual(far, true, x, b) < 1e-12);
  solver.Forget();  // the next solve factorises again
  solver.Solve(near, false, b, kTight, &x, "test");
  CHECK(solver.stats().factorizations == 3);
}

TEST_CASE("system solver, ILU(0): no LU unless GMRES misses, rcond −1 until then, one ILU per matrix") {
  const CsrMatrix A = test::DiscountedGrid(8, 0.95, 15);
  const std::vector<double> b = test::Ramp(A.n);
  SystemSolver solver = Make("ilu0");
  std::vector<double> x(A.n, 0.0), y(A.n, 0.0);
  solver.Solve(A, false, b, kTight, &x, "test");
  solver.Solve(A, true, b, kTight, &y, "test");  // the same matrix: its ILU(0) is kept
  CHECK(solver.stats().ilu_factorizations == 1);
  CHECK(solver.stats().krylov_solves == 2);
  CHECK(solver.stats().factorizations == 0);
  CHECK(solver.rcond() == -1.0);
  const SolveStats before = solver.stats();
  // No budget: factorised and solved directly.
  const SolveStats d = solver.Solve(A, false, b, {1e-13, 0, 30}, &x, "test").Counts();
  CHECK(d.factorizations == 1);
  CHECK(d.direct_solves == 1);
  CHECK(d.krylov_solves == 0);
  CHECK(solver.rcond() > 0.0);
  SolveStats sum = before;
  sum.Add(d);
  CHECK(sum.factorizations == solver.stats().factorizations);
  CHECK(sum.direct_solves == solver.stats().direct_solves);
}

namespace {

// A solver and the sum of the summaries of its calls, which must equal its lifetime totals.
struct Tallied {
  SystemSolver solver;
  SolveStats sum;
  SolveSummary Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                     const GmresOptions& options, std::vector<double>* x) {
    const SolveSummary s = solver.Solve(A, transpose, b, options, x, "test");
    sum.Add(s.Counts());
    CHECK(s.seconds() == s.factorize_seconds + s.solve_seconds);
    CHECK(s.solve_seconds > 0.0);
    return s;
  }
  SolveSummary Prepare(const CsrMatrix& A) {
    const SolveSummary s = solver.Prepare(A, "test");
    sum.Add(s.Counts());
    return s;
  }
  void CheckTotals() const {
    const SolveStats t = solver.stats();
    CHECK(sum.factorizations == t.factorizations);
    CHECK(sum.symbolic_factorizations == t.symbolic_factorizations);
    CHECK(sum.ilu_factorizations == t.ilu_factorizations);
    CHECK(sum.direct_solves == t.direct_solves);
    CHECK(sum.krylov_solves == t.krylov_solves);
    CHECK(sum.krylov_iterations == t.krylov_iterations);
    CHECK(sum.krylov_fallbacks == t.krylov_fallbacks);
    CHECK(sum.factorize_seconds == doctest::Approx(t.factorize_seconds).epsilon(1e-12));
    CHECK(sum.solve_seconds == doctest::Approx(t.solve_seconds).epsilon(1e-12));
  }
};

using Route = SolveSummary::Route;

}  // namespace

TEST_CASE("system solver, direct: each call's summary says what it factorised and solved") {
  const CsrMatrix A = test::DiscountedGrid(6, 0.9, 16), B = Perturbed(A, 0.01);
  const std::vector<double> b = test::Ramp(A.n);
  Tallied t{Make("direct"), {}};
  std::vector<double> x;
  const SolveSummary prepared = t.Prepare(A);
  CHECK(prepared.route == Route::kNone);
  CHECK(prepared.factorized);
  CHECK(prepared.symbolic);
  CHECK(prepared.factorize_seconds > 0.0);
  CHECK(prepared.solve_seconds == 0.0);
  const SolveSummary on_a = t.Solve(A, true, b, kTight, &x);  // A's LU is held: solved only
  CHECK(on_a.route == Route::kDirect);
  CHECK(!on_a.factorized);
  CHECK(on_a.factorize_seconds == 0.0);
  CHECK(on_a.krylov_iterations == 0);
  const SolveSummary on_b = t.Solve(B, false, b, kTight, &x);  // a new matrix, the same pattern
  CHECK(on_b.route == Route::kDirect);
  CHECK(on_b.factorized);
  CHECK(!on_b.symbolic);
  CHECK(!on_b.ilu_factorized);
  CHECK(test::MaxResidual(B, false, x, b) < 1e-12);
  t.CheckTotals();
}

TEST_CASE(
    "system solver, nearby LU: the summaries tell a direct start, GMRES, a refresh and a fallback apart") {
  const CsrMatrix A = test::DiscountedGrid(8, 0.95, 17);
  const std::vector<double> b = test::Ramp(A.n);
  Tallied t{SystemSolver::Iterative(LuBackend::kUmfpack, 3, Preconditioning::kNearbyLu), {}};
  std::vector<double> x(A.n, 0.0);
  CHECK(t.Prepare(A).route == Route::kNone);
  CHECK(!t.Prepare(A).factorized);                              // iterative: nothing yet
  const SolveSummary first = t.Solve(A, false, b, kTight, &x);  // no reference: its own LU
  CHECK(first.route == Route::kDirect);
  CHECK(first.factorized);
  CHECK(first.krylov_iterations == 0);
  const CsrMatrix near = Perturbed(A, 1e-8);
  x.assign(A.n, 0.0);
  const SolveSummary krylov = t.Solve(near, false, b, kTight, &x);
  CHECK(krylov.route == Route::kKrylov);
  CHECK(krylov.krylov_iterations >= 1);
  CHECK(krylov.krylov_iterations <= 3);  // within refresh_after: the reference stays
  CHECK(!krylov.factorized);
  CHECK(test::MaxResidual(near, false, x, b) < 1e-11);
  // Further away GMRES converges but needs more than refresh_after = 3 iterations: the
  // matrix becomes the new reference (factorised) and the route is still GMRES.
  const CsrMatrix further = Perturbed(A, 0.05);  // (1e-4 already needs 4 iterations)
  x.assign(A.n, 0.0);
  const SolveSummary refreshed = t.Solve(further, false, b, kTight, &x);
  CHECK(refreshed.route == Route::kKrylov);
  CHECK(refreshed.krylov_iterations > 3);
  CHECK(refreshed.factorized);
  CHECK(t.solver.lu().Holds(further));
  const CsrMatrix far = Perturbed(A, 0.5);
  x.assign(A.n, 0.0);
  const SolveSummary fallback = t.Solve(far, true, b, {1e-13, 1, 30}, &x);  // one iteration misses
  CHECK(fallback.route == Route::kFallback);
  CHECK(fallback.krylov_iterations == 1);
  CHECK(fallback.factorized);
  CHECK(test::MaxResidual(far, true, x, b) < 1e-12);
  t.CheckTotals();
  CHECK(t.solver.stats().krylov_fallbacks == 1);
}

TEST_CASE("system solver, ILU(0): the summaries show one ILU per matrix and the LU only on a fallback") {
  const CsrMatrix A = test::DiscountedGrid(8, 0.95, 18), B = Perturbed(A, 0.3);
  const std::vector<double> b = test::Ramp(A.n);
  Tallied t{Make("ilu0"), {}};
  std::vector<double> x(A.n, 0.0), y(A.n, 0.0);
  const SolveSummary first = t.Solve(A, false, b, kTight, &x);
  CHECK(first.route == Route::kKrylov);
  CHECK(first.ilu_factorized);
  CHECK(!first.factorized);
  CHECK(first.krylov_iterations >= 1);
  const SolveSummary again = t.Solve(A, true, b, kTight, &y);  // the same matrix: its ILU(0) is kept
  CHECK(again.route == Route::kKrylov);
  CHECK(!again.ilu_factorized);
  // A tolerance GMRES cannot reach in ilu_krylov's budget of 300: a fallback to B's own LU.
  x.assign(A.n, 0.0);
  const SolveSummary missed = t.Solve(B, false, b, {1e-30, 30, 30}, &x);
  CHECK(missed.route == Route::kFallback);
  CHECK(missed.ilu_factorized);
  CHECK(missed.krylov_iterations >= 1);
  CHECK(missed.factorized);
  CHECK(missed.symbolic);
  CHECK(test::MaxResidual(B, false, x, b) < 1e-12);
  const SolveSummary no_budget = t.Solve(A, false, b, {1e-13, 0, 30}, &x);  // straight to A's LU
  CHECK(no_budget.route == Route::kDirect);
  CHECK(no_budget.factorized);
  CHECK(no_budget.krylov_iterations == 0);
  t.CheckTotals();
}

TEST_CASE("system solver: two solvers sharing one GMRES workspace solve bit for bit as two apart") {
  // The reuse path's planner and evaluation solvers share their Krylov storage (they run
  // in turn on one thread): the basis is scratch, so interleaving solves of different
  // matrices, both transposes and restarts must not change a single bit.
  const CsrMatrix A = test::DiscountedGrid(9, 0.99, 21),
                  B = Perturbed(test::DiscountedGrid(9, 0.97, 22), 0.02);
  const std::vector<double> b = test::Ramp(A.n);
  for (const std::string kind : {"ilu0", "nearby-lu"}) {
    SystemSolver alone_a = Make(kind), alone_b = Make(kind), shared_a = Make(kind), shared_b = Make(kind);
    shared_b.ShareGmresWorkspaceWith(shared_a);
    // A short restart makes the solves cycle through the basis more than once.
    const GmresOptions restarted{1e-13, 300, 7};
    for (int round = 0; round < 3; ++round)
      for (bool transpose : {false, true}) {
        INFO(kind, " round ", round, " transpose ", transpose);
        std::vector<double> xa(A.n, 0.0), xb(A.n, 0.0), ya(A.n, 0.0), yb(A.n, 0.0);
        alone_a.Solve(A, transpose, b, restarted, &xa, "test");
        alone_b.Solve(B, !transpose, b, restarted, &xb, "test");
        shared_a.Solve(A, transpose, b, restarted, &ya, "test");
        shared_b.Solve(B, !transpose, b, restarted, &yb, "test");
        CHECK(xa == ya);
        CHECK(xb == yb);
        CHECK(test::MaxResidual(A, transpose, ya, b) < 1e-10);
      }
    CHECK(shared_a.stats().krylov_iterations == alone_a.stats().krylov_iterations);
    CHECK(shared_b.stats().krylov_iterations == alone_b.stats().krylov_iterations);
  }
}
