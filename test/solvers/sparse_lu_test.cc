// Sparse LU (solvers/sparse_lu.h): every backend solves in A and in Aᵀ from one
// factorisation, reuses its symbolic analysis, and knows which matrix it holds.
#include "solvers/sparse_lu.h"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"
#include "test/fixtures/solver_test_matrices.h"

using namespace rdfl;

namespace {
constexpr LuBackend kBackends[] = {LuBackend::kUmfpack, LuBackend::kKlu, LuBackend::kEigen};
}  // namespace

TEST_CASE("sparse LU: plain and transposed solves on every backend, symbolic analysis reused") {
  // A small non-symmetric matrix: transpose mistakes show.
  CsrMatrix A;
  A.n = 3;
  A.row_ptr = {0, 2, 4, 6};
  A.col = {0, 1, 1, 2, 0, 2};
  A.val = {4.0, 1.0, 3.0, -1.0, 2.0, 5.0};
  const Eigen::Matrix3d dense = (Eigen::Matrix3d() << 4, 1, 0, 0, 3, -1, 2, 0, 5).finished();
  const std::vector<double> b = {1.0, 2.0, 3.0};
  for (LuBackend backend : kBackends) {
    INFO(ToString(backend));
    auto lu = MakeSparseLu(backend);
    lu->Factorize(A, "test");
    std::vector<double> x, y;
    lu->Solve(b, &x, false);
    lu->Solve(b, &y, true);
    const Eigen::Vector3d bx(b.data());
    CHECK((dense * Eigen::Vector3d(x.data()) - bx).norm() < 1e-12);
    CHECK((dense.transpose() * Eigen::Vector3d(y.data()) - bx).norm() < 1e-12);
    A.val[0] = 5.0;  // same pattern: numeric factorisation only
    lu->Factorize(A, "test");
    A.val[0] = 4.0;
    CHECK(lu->stats().symbolic_factorizations == 1);
    CHECK(lu->stats().numeric_factorizations == 2);
  }
}

TEST_CASE("sparse LU: Holds names the matrix factorised last, pattern and values") {
  const CsrMatrix A = test::DiscountedGrid(4, 0.9, 1);
  for (LuBackend backend : kBackends) {
    INFO(ToString(backend));
    auto lu = MakeSparseLu(backend);
    CHECK_FALSE(lu->Holds(A));
    lu->Factorize(A, "test");
    CHECK(lu->Holds(A));
    CsrMatrix changed = A;
    changed.val[3] += 1e-15;  // any change, however small, is another matrix
    CHECK_FALSE(lu->Holds(changed));
    CsrMatrix other_pattern = A;
    other_pattern.col[1] = other_pattern.col[0];
    CHECK_FALSE(lu->Holds(other_pattern));
  }
}

TEST_CASE("sparse LU: the raw solve (a preconditioner's) equals the checked solve on every backend") {
  const CsrMatrix A = test::DiscountedGrid(5, 0.95, 2);
  const std::vector<double> b = test::Ramp(A.n);
  for (LuBackend backend : kBackends) {
    for (bool transpose : {false, true}) {
      INFO(ToString(backend), " transpose ", transpose);
      auto lu = MakeSparseLu(backend);
      lu->Factorize(A, "test");
      std::vector<double> x, raw(A.n);
      lu->Solve(b, &x, transpose);
      lu->SolveRaw(b.data(), raw.data(), transpose);
      CHECK(test::MaxResidual(A, transpose, x, b) < 1e-12);
      CHECK(test::MaxResidual(A, transpose, raw, b) < 1e-10);
      CHECK(lu->stats().solves == 1);  // SolveRaw is not counted
      CHECK((lu->stats().rcond > 1e-3 ||
             (backend == LuBackend::kEigen && lu->stats().rcond == -1.0)));  // Eigen: none
    }
  }
}
