#include "solvers/nearby_solver.h"

#include <chrono>

namespace rdfl {

namespace {
double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
}  // namespace

void NearbySolveStats::Add(const NearbySolveStats& o) {
  factorizations += o.factorizations;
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

void NearbySolver::Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                         const GmresOptions& options, std::vector<double>* x, const std::string& where) {
  if (has_reference_ && options.max_iterations > 0) {
    const auto start = std::chrono::steady_clock::now();
    const SparseLu& lu = *lu_;
    const Preconditioner M = [&](const double* v, double* out) { lu.SolveRaw(v, out, transpose); };
    const GmresResult r = Gmres(A, transpose, b, M, options, x);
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
