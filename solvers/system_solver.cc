#include "solvers/system_solver.h"

#include <algorithm>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/stopwatch.h"

namespace rdfl {

constexpr EnumName<Preconditioning> kPreconditioningNames[] = {{Preconditioning::kNearbyLu, "nearby-lu"},
                                                               {Preconditioning::kIlu0, "ilu0"}};

Preconditioning ParsePreconditioning(const std::string& text) {
  return ParseEnum(text, kPreconditioningNames, "--preconditioner", "value");
}
std::string ToString(Preconditioning p) { return EnumToString(p, kPreconditioningNames); }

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

SolveStats SolveSummary::Counts() const {
  SolveStats s;
  s.factorizations = factorized ? 1 : 0;
  s.symbolic_factorizations = symbolic ? 1 : 0;
  s.ilu_factorizations = ilu_factorized ? 1 : 0;
  // A fallback ends in a direct solve, counted as one (as it always was).
  s.direct_solves = route == Route::kDirect || route == Route::kFallback ? 1 : 0;
  s.krylov_solves = route == Route::kKrylov ? 1 : 0;
  s.krylov_iterations = krylov_iterations;
  s.krylov_fallbacks = route == Route::kFallback ? 1 : 0;
  s.factorize_seconds = factorize_seconds;
  s.solve_seconds = solve_seconds;
  return s;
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

SolveSummary SystemSolver::Record(const SolveSummary& summary) {
  stats_.Add(summary.Counts());
  return summary;
}

void SystemSolver::Factorize(const CsrMatrix& A, const std::string& where, SolveSummary* summary) {
  const Stopwatch watch;
  const int symbolic_before = lu_->stats().symbolic_factorizations;
  has_reference_ = false;  // a factorisation that throws leaves nothing to solve with
  lu_->Factorize(A, where);
  has_reference_ = true;
  summary->factorized = true;
  summary->symbolic = lu_->stats().symbolic_factorizations > symbolic_before;
  summary->factorize_seconds += watch.Seconds();
}

SolveSummary SystemSolver::Prepare(const CsrMatrix& A, const std::string& where) {
  SolveSummary summary;
  try {
    // A matrix already factorised (the same policy evaluated under each reward basis, the
    // V^π and ρ systems of one policy) keeps its LU: its rcond was checked then.
    if (!iterative_ && !(has_reference_ && lu_->Holds(A))) Factorize(A, where, &summary);
  } catch (...) {
    Record(summary);
    throw;
  }
  return Record(summary);
}

void SystemSolver::SolveDirect(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                               std::vector<double>* x, const std::string& where, SolveSummary* summary) {
  if (!has_reference_ || !lu_->Holds(A)) Factorize(A, where, summary);
  const Stopwatch watch;
  lu_->Solve(b, x, transpose);
  summary->solve_seconds += watch.Seconds();
}

bool SystemSolver::SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                            const GmresOptions& options, std::vector<double>* x, SolveSummary* summary) {
  const Stopwatch watch;
  if (!ilu_valid_ || ilu_values_ != A.val) {  // the V^π and ρ solves share one matrix
    ilu_valid_ = ilu_.Factorize(A);
    ilu_values_ = A.val;
    summary->ilu_factorized = true;
  }
  bool converged = false;
  if (ilu_valid_) {
    GmresOptions budget = ilu_krylov_;
    budget.tolerance = options.tolerance;
    const Preconditioner M = [&](const double* v, double* out) { ilu_.Solve(v, out, transpose); };
    const GmresResult r = Gmres(A, transpose, b, M, budget, x, gmres_workspace_.get());
    summary->krylov_iterations += r.iterations;
    converged = r.converged;
  }
  summary->solve_seconds += watch.Seconds();
  return converged;
}

bool SystemSolver::SolveNearbyLu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                                 const GmresOptions& options, std::vector<double>* x,
                                 const std::string& where, SolveSummary* summary) {
  const Stopwatch watch;
  const SparseLu& lu = *lu_;
  const Preconditioner M = [&](const double* v, double* out) { lu.SolveRaw(v, out, transpose); };
  const GmresResult r = Gmres(A, transpose, b, M, options, x, gmres_workspace_.get());
  summary->krylov_iterations += r.iterations;
  summary->solve_seconds += watch.Seconds();
  if (!r.converged) return false;
  if (r.iterations > refresh_after_) Factorize(A, where, summary);
  return true;
}

SolveSummary SystemSolver::Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                                 const GmresOptions& options, std::vector<double>* x,
                                 const std::string& where) {
  SolveSummary summary;
  try {
    bool missed = false;
    if (iterative_) {
      if (options.max_iterations > 0 && (preconditioning_ == Preconditioning::kIlu0 || has_reference_)) {
        const bool converged = preconditioning_ == Preconditioning::kIlu0
                                   ? SolveIlu(A, transpose, b, options, x, &summary)
                                   : SolveNearbyLu(A, transpose, b, options, x, where, &summary);
        if (converged) {
          summary.route = SolveSummary::Route::kKrylov;
          return Record(summary);
        }
        missed = true;
      }
      // No reference, no budget, or GMRES missed it: A becomes the reference, solved with its own LU.
      Factorize(A, where, &summary);
    }
    SolveDirect(A, transpose, b, x, where, &summary);
    summary.route = missed ? SolveSummary::Route::kFallback : SolveSummary::Route::kDirect;
  } catch (...) {
    Record(summary);  // what the call did before it failed (its route stays kNone)
    throw;
  }
  return Record(summary);
}

}  // namespace rdfl
