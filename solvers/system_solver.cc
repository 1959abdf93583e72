#include "solvers/system_solver.h"

#include <algorithm>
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

SolveStats SolveStats::Since(const SolveStats& before) const {
  SolveStats d;
  d.factorizations = factorizations - before.factorizations;
  d.symbolic_factorizations = symbolic_factorizations - before.symbolic_factorizations;
  d.ilu_factorizations = ilu_factorizations - before.ilu_factorizations;
  d.direct_solves = direct_solves - before.direct_solves;
  d.krylov_solves = krylov_solves - before.krylov_solves;
  d.krylov_iterations = krylov_iterations - before.krylov_iterations;
  d.krylov_fallbacks = krylov_fallbacks - before.krylov_fallbacks;
  d.factorize_seconds = factorize_seconds - before.factorize_seconds;
  d.solve_seconds = solve_seconds - before.solve_seconds;
  d.lu_nnz = lu_nnz;
  return d;
}

void SolveStats::Add(const SolveStats& o) {
  factorizations += o.factorizations;
  symbolic_factorizations += o.symbolic_factorizations;
  ilu_factorizations += o.ilu_factorizations;
  direct_solves += o.direct_solves;
  krylov_solves += o.krylov_solves;
  krylov_iterations += o.krylov_iterations;
  krylov_fallbacks += o.krylov_fallbacks;
  factorize_seconds += o.factorize_seconds;
  solve_seconds += o.solve_seconds;
  lu_nnz = std::max(lu_nnz, o.lu_nnz);
}

SystemSolver::SystemSolver(LuBackend backend, bool iterative, int refresh_after,
                           Preconditioning preconditioning, GmresOptions ilu_krylov)
    : lu_(MakeSparseLu(backend)),
      iterative_(iterative),
      refresh_after_(refresh_after),
      preconditioning_(preconditioning),
      ilu_krylov_(ilu_krylov) {}

SystemSolver SystemSolver::Direct(LuBackend backend) {
  return SystemSolver(backend, false, 0, Preconditioning::kNearbyLu, {});
}

SystemSolver SystemSolver::Iterative(LuBackend backend, int refresh_after, Preconditioning preconditioning,
                                     GmresOptions ilu_krylov) {
  return SystemSolver(backend, true, refresh_after, preconditioning, ilu_krylov);
}

SolveStats SystemSolver::stats() const {
  SolveStats s = stats_;
  s.symbolic_factorizations = lu_->stats().symbolic_factorizations;
  s.lu_nnz = lu_->stats().lu_nnz;
  return s;
}

void SystemSolver::Factorize(const CsrMatrix& A, const std::string& where) {
  const auto start = std::chrono::steady_clock::now();
  has_reference_ = false;  // a factorisation that throws leaves nothing to solve with
  lu_->Factorize(A, where);
  has_reference_ = true;
  ++stats_.factorizations;
  stats_.factorize_seconds += Seconds(start);
}

void SystemSolver::Prepare(const CsrMatrix& A, const std::string& where) {
  if (!iterative_) Factorize(A, where);
}

void SystemSolver::SolveDirect(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                               std::vector<double>* x, const std::string& where) {
  if (!has_reference_ || !lu_->Holds(A)) Factorize(A, where);
  const auto start = std::chrono::steady_clock::now();
  lu_->Solve(b, x, transpose);
  ++stats_.direct_solves;
  stats_.solve_seconds += Seconds(start);
}

bool SystemSolver::SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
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
  if (converged)
    ++stats_.krylov_solves;
  else
    ++stats_.krylov_fallbacks;
  return converged;
}

bool SystemSolver::SolveNearbyLu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                                 const GmresOptions& options, std::vector<double>* x,
                                 const std::string& where) {
  const auto start = std::chrono::steady_clock::now();
  const SparseLu& lu = *lu_;
  const Preconditioner M = [&](const double* v, double* out) { lu.SolveRaw(v, out, transpose); };
  const GmresResult r = Gmres(A, transpose, b, M, options, x, &gmres_workspace_);
  stats_.krylov_iterations += r.iterations;
  stats_.solve_seconds += Seconds(start);
  if (!r.converged) {
    ++stats_.krylov_fallbacks;
    return false;
  }
  ++stats_.krylov_solves;
  if (r.iterations > refresh_after_) Factorize(A, where);
  return true;
}

void SystemSolver::Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                         const GmresOptions& options, std::vector<double>* x, const std::string& where) {
  if (iterative_) {
    if (options.max_iterations > 0) {
      if (preconditioning_ == Preconditioning::kIlu0) {
        if (SolveIlu(A, transpose, b, options, x)) return;
      } else if (has_reference_ && SolveNearbyLu(A, transpose, b, options, x, where)) {
        return;
      }
    }
    // No reference, no budget, or GMRES missed it: A becomes the reference, solved with its own LU.
    Factorize(A, where);
  }
  SolveDirect(A, transpose, b, x, where);
}

}  // namespace rdfl
