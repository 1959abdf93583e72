#pragma once
// Solves with a sequence of nearby n × n matrices — the Newton Jacobians A = I − γΠP_θ
// of neighbouring preferences, Newton steps and θ-iterates, or the policy-evaluation
// matrices I − γΠP* of neighbouring policies — paying for as few sparse factorisations
// as possible. It keeps one *reference* factorisation; each system op(A) x = b is solved
// by GMRES preconditioned with it (M⁻¹A = I + small when A is near the reference), and
// only when GMRES misses the tolerance within its iteration budget is A itself
// factorised, becoming the new reference, and solved directly. Every decision depends on
// iteration counts only, never on timings, so results are reproducible bit for bit.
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

struct NearbySolveStats {
  int factorizations = 0;      // new references (the symbolic analysis is reused by SparseLu)
  int ilu_factorizations = 0;  // ILU(0)s built (kIlu0)
  int direct_solves = 0;
  int krylov_solves = 0;       // systems solved by preconditioned GMRES
  int krylov_iterations = 0;
  int krylov_fallbacks = 0;    // GMRES missed the budget: factorised and solved directly
  double factorize_seconds = 0.0;
  double solve_seconds = 0.0;  // triangular solves and GMRES (including its preconditioner)
  void Add(const NearbySolveStats& o);
};

class NearbySolver {
 public:
  // A GMRES solve that needed more than `refresh_after` iterations makes its matrix the
  // new reference: the next systems (the next Newton step, the next preference) are
  // nearer to it than to the old one.
  // With kIlu0 every system gets its own ILU(0) and GMRES runs up to `ilu_krylov`'s
  // budget and restart (the tolerance is the caller's); a miss or a zero pivot falls
  // back to the sparse LU of A, as with kNearbyLu.
  NearbySolver(LuBackend backend, int refresh_after, Preconditioning preconditioning = Preconditioning::kNearbyLu,
               GmresOptions ilu_krylov = {})
      : lu_(MakeSparseLu(backend)), refresh_after_(refresh_after), preconditioning_(preconditioning),
        ilu_krylov_(ilu_krylov) {}

  // Solves op(A) x = b to `options.tolerance` (GMRES) or by a direct solve with A's own
  // LU (then SparseLu's residual check applies). x is the initial guess for GMRES.
  void Solve(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const GmresOptions& options,
             std::vector<double>* x, const std::string& where);
  // Makes A the reference (factorises it) whatever the state.
  void Refactorize(const CsrMatrix& A, const std::string& where);
  // Drops the reference (the next solve factorises) but keeps the symbolic analysis.
  void Forget() { has_reference_ = false; }
  bool has_reference() const { return has_reference_; }
  const SparseLu& reference() const { return *lu_; }
  // The reference LU's reciprocal condition estimate, or −1 if there is none (kIlu0
  // without a fallback): ILU(0) gives no estimate.
  double rcond() const { return lu_->stats().numeric_factorizations > 0 ? lu_->stats().rcond : -1.0; }
  const NearbySolveStats& stats() const { return stats_; }

 private:
  std::unique_ptr<SparseLu> lu_;
  bool SolveIlu(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const GmresOptions& options,
                std::vector<double>* x);

  int refresh_after_;
  Preconditioning preconditioning_;
  GmresOptions ilu_krylov_;
  bool has_reference_ = false;
  Ilu0 ilu_;
  GmresWorkspace gmres_workspace_;
  bool ilu_valid_ = false;
  std::vector<double> ilu_values_;  // the values ilu_ factorised (the pattern is fixed per solver)
  NearbySolveStats stats_;
};

}  // namespace rdfl
