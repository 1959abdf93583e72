#pragma once
// Solves the soft-Bellman fixed point Q = 𝒯_θ Q (math.md) to a relative sup-norm
// residual of 1e-12, by Newton's method on the state values (soft policy iteration)
// or by plain soft value iteration (the same loop without the linear solve). Either
// way the planner ends by assembling the Jacobian A = I − γ Π P at the solution and
// handing it to its SystemSolver (a direct solver factorises it there), which the
// adjoint of the implicit gradient then reuses. With an iterative SystemSolver, Newton
// is inexact Newton–Krylov: step k is solved only as accurately as the forcing term
// η_k asks (planner.cc); the stopping test is the same, so is the fixed point's accuracy.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/gmres.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"
#include "solvers/system_solver.h"

namespace rdfl {

enum class PlannerMethod { kNewton, kValueIteration };
PlannerMethod ParsePlannerMethod(const std::string& text);  // "newton" | "value-iteration"
std::string ToString(PlannerMethod method);

struct PlannerOptions {
  PlannerMethod method = PlannerMethod::kNewton;
  LuBackend lu = LuBackend::kUmfpack;
  // Converged when ‖𝒯V − V‖∞ ≤ tolerance · max(1, ‖V‖∞).
  double tolerance = 1e-12;
  int max_newton_iterations = 100;
  int max_value_iterations = 1000000;
  // --tolerance's range: ε·10 … the loosest fixed point still useful for a gradient.
  static constexpr double kMinTolerance = 1e-15, kMaxTolerance = 1e-3;
  // Throws InputError naming the flag (or, for fields without one, the field) and its range.
  void Validate() const;
};

struct PlannerHealth {
  int iterations = 0;
  double residual = 0.0;  // final relative sup-norm residual
  double rcond = 0.0;     // reciprocal condition estimate of A at the solution
};

struct PlannerSolution {
  Eigen::VectorXd V;   // n: V*(s)
  Eigen::VectorXd Q;   // n·m: Q*(s,a) = R + γ P V*
  Eigen::VectorXd pi;  // n·m: softmax(Q*/τ)
  PlannerHealth health;
  SolveStats solves;  // the summaries of this plan's Newton solves and its final Prepare, summed
};

// The one Newton loop. `warm_V` (may be null or empty) seeds the iteration; `linear`
// bounds the Newton steps' GMRES (an iterative `solver` only); `jacobian` receives
// A = I − γ Π P at the solution, already handed to solver.Prepare. `where` names the
// caller in errors.
PlannerSolution Plan(const Problem& problem, const TransitionsD& P, const StateSystem& system,
                     const Eigen::VectorXd& R, double tau, const Eigen::VectorXd* warm_V,
                     const PlannerOptions& options, const GmresOptions& linear, SystemSolver& solver,
                     CsrMatrix* jacobian, const std::string& where);

// Plan with a direct solver and the state system of its own: the straightforward planner.
class SoftBellmanPlanner {
 public:
  explicit SoftBellmanPlanner(PlannerOptions options);

  PlannerSolution Solve(const Problem& problem, const TransitionsD& P, const Eigen::VectorXd& R, double tau,
                        const Eigen::VectorXd* warm_V, const std::string& where);

  // The factorisation of A = I − γ Π P at the last solution.
  const SparseLu& jacobian_lu() const { return solver_.lu(); }
  const PlannerOptions& options() const { return options_; }

 private:
  PlannerOptions options_;
  SystemSolver solver_;
  std::unique_ptr<StateSystem> system_;
  CsrMatrix A_;
};

}  // namespace rdfl
