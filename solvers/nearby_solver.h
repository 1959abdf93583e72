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
#include "solvers/sparse_lu.h"

namespace rdfl {

struct NearbySolveStats {
  int factorizations = 0;      // new references (the symbolic analysis is reused by SparseLu)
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
  NearbySolver(LuBackend backend, int refresh_after) : lu_(MakeSparseLu(backend)), refresh_after_(refresh_after) {}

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
  const NearbySolveStats& stats() const { return stats_; }

 private:
  std::unique_ptr<SparseLu> lu_;
  int refresh_after_;
  bool has_reference_ = false;
  NearbySolveStats stats_;
};

}  // namespace rdfl
