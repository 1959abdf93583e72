#pragma once
// Solves the soft-Bellman fixed point Q = 𝒯_θ Q (math.md) to a relative sup-norm
// residual of 1e-12, by Newton's method on the state values (soft policy iteration)
// or by plain soft value iteration. Either way the solver ends by factorising the
// Jacobian A = I − γ Π P at the solution, which the implicit gradient reuses.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"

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
};

class SoftBellmanPlanner {
 public:
  explicit SoftBellmanPlanner(PlannerOptions options);

  // `warm_V` (may be null or empty) seeds the iteration. `where` names the caller in errors.
  PlannerSolution Solve(const Problem& problem, const TransitionsD& P, const Eigen::VectorXd& R,
                        double tau, const Eigen::VectorXd* warm_V, const std::string& where);

  // The factorisation of A = I − γ Π P at the last solution.
  const SparseLu& jacobian_lu() const { return *lu_; }
  const PlannerOptions& options() const { return options_; }

 private:
  const StateSystem& SystemFor(const TransitionsD& P, int num_actions);

  PlannerOptions options_;
  std::unique_ptr<SparseLu> lu_;
  std::unique_ptr<StateSystem> system_;
  CsrMatrix A_;
};

}  // namespace rdfl
