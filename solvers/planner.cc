#include "solvers/planner.h"

#include <cmath>

#include "core/error.h"
#include "core/soft_bellman.h"

namespace rdfl {

PlannerMethod ParsePlannerMethod(const std::string& text) {
  if (text == "newton") return PlannerMethod::kNewton;
  if (text == "value-iteration") return PlannerMethod::kValueIteration;
  throw InputError(Cat("--planner: unknown method '", text, "' (accepted: newton, value-iteration)"));
}

std::string ToString(PlannerMethod method) {
  return method == PlannerMethod::kNewton ? "newton" : "value-iteration";
}

void PlannerOptions::Validate() const {
  if (!(tolerance >= kMinTolerance && tolerance <= kMaxTolerance))
    throw InputError(
        Cat("--tolerance: must be in [", kMinTolerance, ", ", kMaxTolerance, "] (got ", tolerance, ")"));
  // No flags: only a library caller sets these.
  if (max_newton_iterations < 1)
    throw InputError(
        Cat("PlannerOptions::max_newton_iterations: must be >= 1 (got ", max_newton_iterations, ")"));
  if (max_value_iterations < 1)
    throw InputError(
        Cat("PlannerOptions::max_value_iterations: must be >= 1 (got ", max_value_iterations, ")"));
}

SoftBellmanPlanner::SoftBellmanPlanner(PlannerOptions options)
    : options_(options), lu_(MakeSparseLu(options.lu)) {
  options_.Validate();
}

const StateSystem& SoftBellmanPlanner::SystemFor(const TransitionsD& P, int num_actions) {
  if (!system_ || &system_->transition_pattern() != P.pattern.get())
    system_ = std::make_unique<StateSystem>(P.pattern, num_actions);
  return *system_;
}

namespace {

// One application of the soft-Bellman operator on state values: Q = R + γPV, F = τ·LSE(Q/τ).
double Apply(const Problem& problem, const TransitionsD& P, const Eigen::VectorXd& R, double tau,
             const Eigen::VectorXd& V, PlannerSolution* out) {
  SoftBackup(P, R, problem.gamma, V, &out->Q);
  SoftPolicy(out->Q, problem.num_actions, tau, &out->V, &out->pi);  // out->V = F(V)
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
  return (out->V - V).cwiseAbs().maxCoeff() / scale;
}

void CheckFinite(const Eigen::VectorXd& V, const std::string& where, int iteration) {
  if (!V.allFinite())
    throw NumericalError(Cat(where, ": soft-Bellman values became NaN or Inf at iteration ", iteration,
                             " (check rewards and transitions for NaN, or use gamma < 1)"));
}

}  // namespace

PlannerSolution SoftBellmanPlanner::Solve(const Problem& problem, const TransitionsD& P,
                                          const Eigen::VectorXd& R, double tau,
                                          const Eigen::VectorXd* warm_V, const std::string& where) {
  const int n = problem.num_states, m = problem.num_actions;
  if (P.rows() != n * m || P.cols() != n || R.size() != n * m)
    throw InputError(Cat(where, ": transitions ", P.rows(), " x ", P.cols(), " and rewards ", R.size(),
                         " do not match n = ", n, ", m = ", m));
  if (!(tau > 0.0)) throw InputError(Cat(where, ": tau must be > 0 (got ", tau, ")"));
  const StateSystem& system = SystemFor(P, m);
  Eigen::VectorXd V = (warm_V && warm_V->size() == n) ? *warm_V : Eigen::VectorXd::Zero(n);
  PlannerSolution sol;
  const std::string method = ToString(options_.method);
  int it = 0;
  double residual = 0.0;
  if (options_.method == PlannerMethod::kNewton) {
    std::vector<double> rhs(n), step;
    for (;; ++it) {
      residual = Apply(problem, P, R, tau, V, &sol);
      CheckFinite(sol.V, where, it);
      if (residual <= options_.tolerance) break;
      if (it == options_.max_newton_iterations)
        throw NumericalError(Cat(where, ": Newton did not converge in ", it, " iterations (relative residual ",
                                 residual, " > ", options_.tolerance, ")"));
      // Newton step on V − F(V) = 0: (I − γΠP) δ = F(V) − V (one soft policy iteration).
      system.Assemble(P, sol.pi, problem.gamma, &A_);
      lu_->Factorize(A_, Cat(where, " (Newton iteration ", it, ")"));
      for (int s = 0; s < n; ++s) rhs[s] = sol.V[s] - V[s];
      lu_->Solve(rhs, &step, false);
      for (int s = 0; s < n; ++s) V[s] += step[s];
    }
  } else {
    for (;; ++it) {
      residual = Apply(problem, P, R, tau, V, &sol);
      CheckFinite(sol.V, where, it);
      if (residual <= options_.tolerance) break;
      if (it == options_.max_value_iterations)
        throw NumericalError(Cat(where, ": value iteration did not converge in ", it, " iterations (relative residual ",
                                 residual, "); with gamma = 1 termination may not be certain: use gamma < 1, a "
                                 "horizon, or --planner newton"));
      V = sol.V;
    }
  }
  // sol.Q, sol.pi are at V (the converged iterate); report V itself, not F(V), so that
  // Q = R + γ P V holds exactly.
  sol.V = V;
  system.Assemble(P, sol.pi, problem.gamma, &A_);
  lu_->Factorize(A_, Cat(where, " (Jacobian at the ", method, " solution)"));
  sol.health.iterations = it;
  sol.health.residual = residual;
  sol.health.rcond = lu_->stats().rcond;
  return sol;
}

}  // namespace rdfl
