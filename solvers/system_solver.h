#pragma once
// The one seam at the linear solve. The planner's Newton steps, the exact policy
// evaluation and the adjoint of the implicit gradient all solve n × n systems
// op(A) x = b with A = I − γ Π P (solvers/state_system.h); they take a SystemSolver by
// reference and never know which kind runs (jaxopt's `solve=` argument, Ceres'
// LinearSolver):
//  - direct: every new matrix is factorised by sparse LU (solvers/sparse_lu.h, with its
//    rcond and residual checks) and solved exactly; the straightforward path;
//  - iterative (the reuse path): GMRES preconditioned by ILU(0) of the system's own
//    matrix, or by the LU of an earlier, nearby matrix (the *reference*: M⁻¹A = I + small
//    when A is near it). Only when GMRES misses its budget is A itself factorised,
//    becoming the new reference, and solved directly. Every decision depends on
//    iteration counts only, never on timings, so results are reproducible bit for bit.
#include <memory>
#include <string>
#include <vector>

#include "solvers/gmres.h"
#include "solvers/ilu0.h"
#include "solvers/sparse_lu.h"

namespace rdfl {

// What preconditions GMRES. kNearbyLu: the reference LU of an earlier, nearby matrix
// (its cost grows with the LU's fill). kIlu0: the ILU(0) of the system's own matrix,
// O(nnz) to build and apply, so a solve costs O(n) times an iteration count set by γ —
// the choice for large grids, where one sparse factorisation costs hundreds of ILU
// iterations (docs/performance.md, "Scaling").
enum class Preconditioning { kNearbyLu, kIlu0 };
Preconditioning ParsePreconditioning(const std::string& text);  // "nearby-lu" | "ilu0"
std::string ToString(Preconditioning preconditioning);

// What SystemSolver calls did, as counters: a solver's lifetime totals (stats()), or the
// sum of the SolveSummary of the calls of one phase (SolveSummary::Counts, Add).
struct SolveStats {
  int factorizations = 0;           // numeric sparse LU factorisations
  int symbolic_factorizations = 0;  // symbolic analyses (reused while the pattern stays)
  int ilu_factorizations = 0;       // ILU(0)s built (kIlu0)
  int direct_solves = 0;            // triangular solves with A's own LU
  int krylov_solves = 0;            // systems solved by preconditioned GMRES
  int krylov_iterations = 0;
  int krylov_fallbacks = 0;  // GMRES missed the budget: factorised and solved directly
  double factorize_seconds = 0.0;
  double solve_seconds = 0.0;         // triangular solves and GMRES (including its preconditioner)
  long long lu_nnz = 0;               // L + U of the last factorisation (0: none or not reported)
  void Add(const SolveStats& other);  // counters and times summed, lu_nnz the larger
};

// What one SystemSolver::Prepare or Solve did (Ceres' LinearSolver::Summary): the route the
// system took and what it cost. A solver's stats() are the sum of its calls' summaries.
struct SolveSummary {
  enum class Route {
    kNone,      // nothing solved: Prepare
    kDirect,    // A's own LU (a direct solver, or no reference / no GMRES budget)
    kKrylov,    // preconditioned GMRES met the tolerance
    kFallback,  // GMRES missed its budget (or ILU(0) met a zero pivot): A factorised, solved directly
  };
  Route route = Route::kNone;
  int krylov_iterations = 0;    // GMRES iterations, a missed attempt's included
  bool factorized = false;      // A's numeric LU computed by this call (at most one per call)
  bool symbolic = false;        // ... after a new symbolic analysis
  bool ilu_factorized = false;  // A's ILU(0) built by this call (kIlu0)
  double factorize_seconds = 0.0;
  double solve_seconds = 0.0;  // triangular solves and GMRES (including its preconditioner)
  double seconds() const { return factorize_seconds + solve_seconds; }
  // This call as counters (lu_nnz 0: the fill is a level of the solver, read from stats()).
  SolveStats Counts() const;
};

class SystemSolver {
 public:
  // Factorises every new matrix and solves it directly (tolerances are ignored).
  static SystemSolver Direct(LuBackend backend);
  // GMRES first. A solve that needed more than `refresh_after` iterations makes its
  // matrix the new reference (the next systems are nearer to it than to the old one).
  // With kIlu0 every system gets its own ILU(0) and GMRES runs up to `ilu_krylov`'s
  // budget and restart (the tolerance is the caller's); a miss or a zero pivot falls
  // back to the sparse LU of A, as with kNearbyLu.
  static SystemSolver Iterative(LuBackend backend, int refresh_after, Preconditioning preconditioning,
                                GmresOptions ilu_krylov = {});

  bool iterative() const { return iterative_; }
  // Announces A as the matrix of the next solves. Direct: factorises it now, so that
  // its rcond (and a singular A, named by `where`) is known before any solve; iterative:
  // nothing (a reference is made only when GMRES needs one).
  SolveSummary Prepare(const CsrMatrix& A, const std::string& where);
  // Solves op(A) x = b. Iterative: to `options.tolerance` (relative true residual),
  // x the initial guess; direct: exactly, with A's LU (factorised here unless A is the
  // matrix factorised last), x's content ignored. Returns what this call did.
  SolveSummary Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                     const GmresOptions& options, std::vector<double>* x, const std::string& where);
  // Drops the reference (the next solve factorises) but keeps the symbolic analysis.
  void Forget() { has_reference_ = false; }
  // The last LU's reciprocal condition estimate, or −1 if there is none (kIlu0 without
  // a fallback: ILU(0) gives no estimate).
  double rcond() const { return lu_->stats().numeric_factorizations > 0 ? lu_->stats().rcond : -1.0; }
  const SparseLu& lu() const { return *lu_; }
  // The totals over this solver's lifetime: the sum of every call's summary, and the fill
  // of its last factorisation.
  SolveStats stats() const;
  // Makes this solver's GMRES use `other`'s Krylov basis storage from now on, for two
  // solvers that never solve at the same time (one thread, one after the other) on
  // systems of the same size: their bases are scratch, so sharing one halves that memory
  // (an (n × restart) block each: 122 MB at 2.5·10⁵ states) without changing a bit.
  void ShareGmresWorkspaceWith(const SystemSolver& other) { gmres_workspace_ = other.gmres_workspace_; }

 private:
  SystemSolver(LuBackend backend, bool iterative, int refresh_after, Preconditioning preconditioning,
               GmresOptions ilu_krylov);
  // Each step records what it did in *summary.
  void Factorize(const CsrMatrix& A, const std::string& where, SolveSummary* summary);
  void SolveDirect(const CsrMatrix& A, bool transpose, const std::vector<double>& b, std::vector<double>* x,
                   const std::string& where, SolveSummary* summary);
  bool SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const GmresOptions& options,
                std::vector<double>* x, SolveSummary* summary);
  bool SolveNearbyLu(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                     const GmresOptions& options, std::vector<double>* x, const std::string& where,
                     SolveSummary* summary);
  // Adds a call's summary to the lifetime totals, also when the call throws.
  SolveSummary Record(const SolveSummary& summary);

  std::unique_ptr<SparseLu> lu_;
  bool iterative_;
  int refresh_after_;
  Preconditioning preconditioning_;
  GmresOptions ilu_krylov_;
  bool has_reference_ = false;  // lu_ holds a factorisation usable for solves
  Ilu0 ilu_;
  std::shared_ptr<GmresWorkspace> gmres_workspace_ = std::make_shared<GmresWorkspace>();
  bool ilu_valid_ = false;
  std::vector<double> ilu_values_;  // the values ilu_ factorised (the pattern is fixed per solver)
  SolveStats stats_;                // the sum of the summaries; lu_nnz is read from lu_ in stats()
};

}  // namespace rdfl
