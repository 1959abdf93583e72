#include "solvers/nearby_solver.h"

#include <chrono>

#include "core/error.h"

namespace rdfl {

namespace {
double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
}  // namespace

Preconditioning ParsePreconditioning(const std::string& text) {
  if (text == "nearby-lu") return Preconditioning::kNearbyLu;
  if (text == "ilu0") return Preconditioning::kIlu0;
  throw InputError(Cat("--preconditioner: unknown value '", text, "' (accepted: nearby-lu, ilu0)"));
}

std::string ToString(Preconditioning preconditioning) {
  return preconditioning == Preconditioning::kIlu0 ? "ilu0" : "nearby-lu";
}

void NearbySolveStats::Add(const NearbySolveStats& o) {
  factorizations += o.factorizations;
  ilu_factorizations += o.ilu_factorizations;
  direct_solves += o.direct_solves;
  krylov_solves += o.krylov_solves;
  krylov_iterations += o.krylov_iterations;
  krylov_fallbacks += o.krylov_fallbacks;
  factorize_seconds += o.factorize_seconds;
  solve_seconds += o.solve_seconds;
}

void NearbySolver::Refactorize(const CsrMatrix& A, const std::string& where) {
  const auto start = std::chrono::steady_clock::now();
  lu_->Factorize(A, where);
  has_reference_ = true;
  ++stats_.factorizations;
  stats_.factorize_seconds += Seconds(start);
}

bool NearbySolver::SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                            const GmresOptions& options, std::vector<double>* x) {
  const auto start = std::chrono::steady_clock::now();
  if (!ilu_valid_ || ilu_values_ != A.val) {  // the V^π and ρ solves share one matrix
    ilu_valid_ = ilu_.Factorize(A);
    ilu_values_ = A.val;
    ++stats_.ilu_factorizations;
  }
  bool converged = false;
  if (ilu_valid_) {
    GmresOptions budget = ilu_krylov_;
    budget.tolerance = options.tolerance;
    const Preconditioner M = [&](const double* v, double* out) { ilu_.Solve(v, out, transpose); };
    const GmresResult r = Gmres(A, transpose, b, M, budget, x, &gmres_workspace_);
    stats_.krylov_iterations += r.iterations;
    converged = r.converged;
  }
  stats_.solve_seconds += Seconds(start);
  if (converged) ++stats_.krylov_solves;
  else ++stats_.krylov_fallbacks;
  return converged;
}

void NearbySolver::Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                         const GmresOptions& options, std::vector<double>* x, const std::string& where) {
  if (preconditioning_ == Preconditioning::kIlu0 && options.max_iterations > 0) {
    if (SolveIlu(A, transpose, b, options, x)) return;
  } else if (has_reference_ && options.max_iterations > 0) {
    const auto start = std::chrono::steady_clock::now();
    const SparseLu& lu = *lu_;
    const Preconditioner M = [&](const double* v, double* out) { lu.SolveRaw(v, out, transpose); };
    const GmresResult r = Gmres(A, transpose, b, M, options, x, &gmres_workspace_);
    stats_.krylov_iterations += r.iterations;
    stats_.solve_seconds += Seconds(start);
    if (r.converged) {
      ++stats_.krylov_solves;
      if (r.iterations > refresh_after_) Refactorize(A, where);
      return;
    }
    ++stats_.krylov_fallbacks;
  }
  Refactorize(A, where);
  const auto start = std::chrono::steady_clock::now();
  lu_->Solve(b, x, transpose);
  ++stats_.direct_solves;
  stats_.solve_seconds += Seconds(start);
}

}  // namespace rdfl
