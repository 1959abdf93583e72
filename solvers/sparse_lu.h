#pragma once
// Sparse LU of square n x n systems given in compressed-row form, with solves in the
// matrix and in its transpose from one factorisation (the forward and the adjoint solve
// of the implicit gradient). The symbolic analysis is kept and reused for as long as
// the sparsity pattern stays the same (Theseus' analyse-once pattern), so repeated
// factorisations over w, Newton steps and outer iterations pay only the numeric part.
#include <memory>
#include <string>
#include <vector>

namespace rdfl {

enum class LuBackend { kUmfpack, kKlu, kEigen };
LuBackend ParseLuBackend(const std::string& text);  // "umfpack" | "klu" | "eigen"
std::string ToString(LuBackend backend);

// An n x n matrix in compressed-row form.
struct CsrMatrix {
  int n = 0;
  std::vector<int> row_ptr;
  std::vector<int> col;
  std::vector<double> val;
};

struct LuStats {
  int symbolic_factorizations = 0;
  int numeric_factorizations = 0;
  int solves = 0;
  double rcond = 0.0;              // the backend's reciprocal condition estimate (-1: not available)
  double factorize_seconds = 0.0;  // wall time in symbolic + numeric factorisations
  double solve_seconds = 0.0;      // wall time in Solve (including its residual check)
  long long lu_nnz = 0;            // entries of L + U of the last factorisation (0: not reported)
};

class SparseLu {
 public:
  virtual ~SparseLu() = default;
  // Factorises A: the symbolic analysis when A's pattern is not the last one's, then the
  // numeric factorisation. Throws NumericalError naming `where` if A is singular or its
  // reciprocal condition estimate is below 1e-14.
  void Factorize(const CsrMatrix& A, const std::string& where);
  // x = A⁻¹ b (transpose = false) or x = A⁻ᵀ b (transpose = true).
  // Checks the relative residual and throws NumericalError if it exceeds 1e-9.
  void Solve(const std::vector<double>& b, std::vector<double>* x, bool transpose) const;
  // x = op(A)⁻¹ b without the residual check or stats (a preconditioner inside a Krylov
  // method, whose own residual test decides); b and x are A.n long and may not alias.
  void SolveRaw(const double* b, double* x, bool transpose) const { SolveRawImpl(b, x, transpose); }
  const LuStats& stats() const { return stats_; }
  // Whether A (pattern and values) is the matrix factorised last.
  bool Holds(const CsrMatrix& A) const {
    return A.val == matrix_copy_.val && A.col == matrix_copy_.col && A.row_ptr == matrix_copy_.row_ptr;
  }
  virtual LuBackend backend() const = 0;

 protected:
  // The backend's steps on matrix_copy_ (Factorize has just set it to A).
  virtual void Analyse(const std::string& where) = 0;
  virtual void FactorizeNumeric(const std::string& where) = 0;
  virtual void SolveImpl(const double* b, double* x, bool transpose) const = 0;
  // Without iterative refinement where the backend has it (UMFPACK); default: SolveImpl.
  virtual void SolveRawImpl(const double* b, double* x, bool transpose) const { SolveImpl(b, x, transpose); }
  void CheckRcond(double rcond, const std::string& where);

  mutable LuStats stats_;
  CsrMatrix matrix_copy_;  // the last factorised matrix (solves and residual checks)
  std::string where_;

 private:
  bool analysed_ = false;  // a symbolic analysis of matrix_copy_'s pattern exists
};

std::unique_ptr<SparseLu> MakeSparseLu(LuBackend backend);

}  // namespace rdfl
