#include "solvers/sparse_lu.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

extern "C" {
#include <klu.h>
#include <umfpack.h>
}

#include "core/enum_names.h"
#include "core/error.h"
#include "core/stopwatch.h"

namespace rdfl {

constexpr EnumName<LuBackend> kLuBackendNames[] = {
    {LuBackend::kUmfpack, "umfpack"}, {LuBackend::kKlu, "klu"}, {LuBackend::kEigen, "eigen"}};

LuBackend ParseLuBackend(const std::string& text) {
  return ParseEnum(text, kLuBackendNames, "--lu", "backend");
}
std::string ToString(LuBackend backend) { return EnumToString(backend, kLuBackendNames); }

void SparseLu::Factorize(const CsrMatrix& A, const std::string& where) {
  const ScopedSeconds timer(&stats_.factorize_seconds);
  where_ = where;
  const bool same_pattern = analysed_ && A.row_ptr == matrix_copy_.row_ptr && A.col == matrix_copy_.col;
  matrix_copy_ = A;
  if (!same_pattern) {
    analysed_ = false;  // an analysis that throws leaves none
    Analyse(where);
    analysed_ = true;
    ++stats_.symbolic_factorizations;
  }
  FactorizeNumeric(where);
  ++stats_.numeric_factorizations;
}

void SparseLu::CheckRcond(double rcond, const std::string& where) {
  stats_.rcond = rcond;
  if (!(rcond >= 1e-14))
    throw NumericalError(
        Cat(where, ": the linear system is singular or ill-conditioned (reciprocal condition ", rcond,
            "); with gamma = 1 this means termination is not certain under the "
            "policy: use gamma < 1 or a finite horizon"));
}

void SparseLu::Solve(const std::vector<double>& b, std::vector<double>* x, bool transpose) const {
  const ScopedSeconds timer(&stats_.solve_seconds);
  const CsrMatrix& A = matrix_copy_;
  if (static_cast<int>(b.size()) != A.n)
    throw NumericalError(Cat(where_, ": right-hand side has the wrong size"));
  x->assign(A.n, 0.0);
  SolveImpl(b.data(), x->data(), transpose);
  ++stats_.solves;
  // Relative residual ‖op(A) x − b‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞): catches NaN and a bad solve.
  std::vector<double> r(b);
  double norm_a = 0.0;
  for (int i = 0; i < A.n; ++i) {
    double row_abs = 0.0;
    for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) {
      row_abs += std::abs(A.val[e]);
      if (transpose)
        r[A.col[e]] -= A.val[e] * (*x)[i];
      else
        r[i] -= A.val[e] * (*x)[A.col[e]];
    }
    norm_a = std::max(norm_a, row_abs);
  }
  double rmax = 0.0, xmax = 0.0, bmax = 0.0;
  for (int i = 0; i < A.n; ++i) {
    rmax = std::max(rmax, std::abs(r[i]));
    xmax = std::max(xmax, std::abs((*x)[i]));
    bmax = std::max(bmax, std::abs(b[i]));
  }
  const double rel = rmax / (norm_a * xmax + bmax + 1e-300);
  if (!std::isfinite(rel) || rel > 1e-9)
    throw NumericalError(Cat(where_, ": ", transpose ? "transposed " : "",
                             "solve is inaccurate (relative residual ", rel, ")"));
}

namespace {

// The CSR arrays of A are the CSC arrays of Aᵀ: UMFPACK and KLU are given Aᵀ in CSC and
// asked for the transposed solve to solve with A, and for the plain solve to solve with Aᵀ.
class UmfpackLu final : public SparseLu {
 public:
  UmfpackLu() {
    umfpack_di_defaults(control_);
    umfpack_di_defaults(raw_control_);
    // A preconditioner inside GMRES needs no iterative refinement (GMRES corrects the
    // error); refinement would triple the cost of every iteration.
    raw_control_[UMFPACK_IRSTEP] = 0;
  }
  ~UmfpackLu() override { Free(); }
  LuBackend backend() const override { return LuBackend::kUmfpack; }

  void Analyse(const std::string& where) override {
    Free();
    const CsrMatrix& A = matrix_copy_;
    const int status = umfpack_di_symbolic(A.n, A.n, A.row_ptr.data(), A.col.data(), A.val.data(), &symbolic_,
                                           control_, info_);
    if (status != UMFPACK_OK)
      throw NumericalError(Cat(where, ": UMFPACK symbolic analysis failed (status ", status, ")"));
  }

  void FactorizeNumeric(const std::string& where) override {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    const int status = umfpack_di_numeric(matrix_copy_.row_ptr.data(), matrix_copy_.col.data(),
                                          matrix_copy_.val.data(), symbolic_, &numeric_, control_, info_);
    if (status == UMFPACK_WARNING_singular_matrix) CheckRcond(0.0, where);
    if (status != UMFPACK_OK)
      throw NumericalError(Cat(where, ": UMFPACK numeric factorisation failed (status ", status, ")"));
    stats_.lu_nnz = static_cast<long long>(info_[UMFPACK_LNZ] + info_[UMFPACK_UNZ]);
    CheckRcond(info_[UMFPACK_RCOND], where);
  }

 protected:
  void SolveImpl(const double* b, double* x, bool transpose) const override {
    Run(b, x, transpose, control_);
  }
  void SolveRawImpl(const double* b, double* x, bool transpose) const override {
    Run(b, x, transpose, raw_control_);
  }

 private:
  void Run(const double* b, double* x, bool transpose, const double* control) const {
    double info[UMFPACK_INFO];
    const int sys = transpose ? UMFPACK_A : UMFPACK_At;
    const int status = umfpack_di_solve(sys, matrix_copy_.row_ptr.data(), matrix_copy_.col.data(),
                                        matrix_copy_.val.data(), x, b, numeric_, control, info);
    if (status != UMFPACK_OK)
      throw NumericalError(Cat(where_, ": UMFPACK solve failed (status ", status, ")"));
  }

 private:
  void Free() {
    if (numeric_) umfpack_di_free_numeric(&numeric_);
    if (symbolic_) umfpack_di_free_symbolic(&symbolic_);
    numeric_ = symbolic_ = nullptr;
  }
  double control_[UMFPACK_CONTROL];
  double raw_control_[UMFPACK_CONTROL];
  double info_[UMFPACK_INFO];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
};

class KluLu final : public SparseLu {
 public:
  KluLu() { klu_defaults(&common_); }
  ~KluLu() override { Free(); }
  LuBackend backend() const override { return LuBackend::kKlu; }

  void Analyse(const std::string& where) override {
    Free();
    auto& M = matrix_copy_;
    symbolic_ = klu_analyze(M.n, M.row_ptr.data(), M.col.data(), &common_);
    if (!symbolic_)
      throw NumericalError(Cat(where, ": KLU symbolic analysis failed (status ", common_.status, ")"));
  }

  void FactorizeNumeric(const std::string& where) override {
    auto& M = matrix_copy_;
    // Same pattern: klu_refactor keeps the pivot sequence of the last klu_factor, about
    // 3x cheaper. The matrices rdfl factorises (I − γΠP, γ < 1 or terminating rows) are
    // diagonally dominant, so partial pivoting picks the diagonal anyway; the rcond
    // estimate and the residual check of every solve guard the rest.
    if (numeric_ &&
        klu_refactor(M.row_ptr.data(), M.col.data(), M.val.data(), symbolic_, numeric_, &common_)) {
      stats_.lu_nnz = static_cast<long long>(numeric_->lnz) + numeric_->unz;
      klu_rcond(symbolic_, numeric_, &common_);
      if (common_.rcond >= 1e-10) {
        CheckRcond(common_.rcond, where);
        return;
      }
      ++stats_.numeric_factorizations;  // this refactorisation, replaced by the klu_factor below
    }
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    numeric_ = klu_factor(M.row_ptr.data(), M.col.data(), M.val.data(), symbolic_, &common_);
    if (!numeric_ || common_.status == KLU_SINGULAR) CheckRcond(0.0, where);
    stats_.lu_nnz = static_cast<long long>(numeric_->lnz) + numeric_->unz;
    klu_rcond(symbolic_, numeric_, &common_);
    CheckRcond(common_.rcond, where);
  }

 protected:
  void SolveImpl(const double* b, double* x, bool transpose) const override {
    std::copy(b, b + matrix_copy_.n, x);
    auto* common = const_cast<klu_common*>(&common_);
    const int ok = transpose ? klu_solve(symbolic_, numeric_, matrix_copy_.n, 1, x, common)
                             : klu_tsolve(symbolic_, numeric_, matrix_copy_.n, 1, x, common);
    if (!ok) throw NumericalError(Cat(where_, ": KLU solve failed (status ", common_.status, ")"));
  }

 private:
  void Free() {
    if (numeric_) klu_free_numeric(&numeric_, &common_);
    if (symbolic_) klu_free_symbolic(&symbolic_, &common_);
    numeric_ = nullptr;
    symbolic_ = nullptr;
  }
  klu_common common_;
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
};

class EigenLu final : public SparseLu {
 public:
  LuBackend backend() const override { return LuBackend::kEigen; }

  void Analyse(const std::string&) override {
    CopyColumnMajor();
    lu_.analyzePattern(matrix_);
  }

  void FactorizeNumeric(const std::string& where) override {
    CopyColumnMajor();
    lu_.factorize(matrix_);
    if (lu_.info() != Eigen::Success) CheckRcond(0.0, where);
    // SparseLU has no condition estimate; singularity shows in info() and in the
    // residual check of every solve.
    stats_.rcond = -1.0;
  }

 protected:
  void SolveImpl(const double* b, double* x, bool transpose) const override {
    const Eigen::Map<const Eigen::VectorXd> rhs(b, matrix_copy_.n);
    Eigen::VectorXd sol =
        transpose ? Eigen::VectorXd(
                        const_cast<Eigen::SparseLU<Eigen::SparseMatrix<double>>&>(lu_).transpose().solve(rhs))
                  : Eigen::VectorXd(lu_.solve(rhs));
    std::copy(sol.data(), sol.data() + sol.size(), x);
  }

 private:
  void CopyColumnMajor() {
    const CsrMatrix& A = matrix_copy_;
    matrix_ = Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor, int>>(
        A.n, A.n, static_cast<int>(A.col.size()), A.row_ptr.data(), A.col.data(), A.val.data());
  }
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;
};

}  // namespace

std::unique_ptr<SparseLu> MakeSparseLu(LuBackend backend) {
  switch (backend) {
    case LuBackend::kUmfpack:
      return std::make_unique<UmfpackLu>();
    case LuBackend::kKlu:
      return std::make_unique<KluLu>();
    case LuBackend::kEigen:
      return std::make_unique<EigenLu>();
  }
  throw InputError("unknown LU backend");
}

}  // namespace rdfl
