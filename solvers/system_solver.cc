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

void SolveStats::Accumulate(const SolveStats& o, int sign) {
  factorizations += sign * o.factorizations;
  symbolic_factorizations += sign * o.symbolic_factorizations;
  ilu_factorizations += sign * o.ilu_factorizations;
  direct_solves += sign * o.direct_solves;
  krylov_solves += sign * o.krylov_solves;
  krylov_iterations += sign * o.krylov_iterations;
  krylov_fallbacks += sign * o.krylov_fallbacks;
  factorize_seconds += sign * o.factorize_seconds;
  solve_seconds += sign * o.solve_seconds;
}

SolveStats SolveStats::Since(const SolveStats& before) const {
  SolveStats d = *this;  // lu_nnz stays this one's
  d.Accumulate(before, -1);
  return d;
}

void SolveStats::Add(const SolveStats& o) {
  Accumulate(o, 1);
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
  const Stopwatch watch;
  has_reference_ = false;  // a factorisation that throws leaves nothing to solve with
  lu_->Factorize(A, where);
  has_reference_ = true;
  ++stats_.factorizations;
  stats_.factorize_seconds += watch.Seconds();
}

void SystemSolver::Prepare(const CsrMatrix& A, const std::string& where) {
  // A matrix already factorised (the same policy evaluated under each reward basis, the
  // V^π and ρ systems of one policy) keeps its LU: its rcond was checked then.
  if (!iterative_ && !(has_reference_ && lu_->Holds(A))) Factorize(A, where);
}

void SystemSolver::SolveDirect(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                               std::vector<double>* x, const std::string& where) {
  if (!has_reference_ || !lu_->Holds(A)) Factorize(A, where);
  const Stopwatch watch;
  lu_->Solve(b, x, transpose);
  ++stats_.direct_solves;
  stats_.solve_seconds += watch.Seconds();
}

bool SystemSolver::SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                            const GmresOptions& options, std::vector<double>* x) {
  const Stopwatch watch;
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
    const GmresResult r = Gmres(A, transpose, b, M, budget, x, gmres_workspace_.get());
    stats_.krylov_iterations += r.iterations;
    converged = r.converged;
  }
  stats_.solve_seconds += watch.Seconds();
  if (converged)
    ++stats_.krylov_solves;
  else
    ++stats_.krylov_fallbacks;
  return converged;
}

bool SystemSolver::SolveNearbyLu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                                 const GmresOptions& options, std::vector<double>* x,
                                 const std::string& where) {
  const Stopwatch watch;
  const SparseLu& lu = *lu_;
  const Preconditioner M = [&](const double* v, double* out) { lu.SolveRaw(v, out, transpose); };
  const GmresResult r = Gmres(A, transpose, b, M, options, x, gmres_workspace_.get());
  stats_.krylov_iterations += r.iterations;
  stats_.solve_seconds += watch.Seconds();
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
