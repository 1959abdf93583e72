#include "solvers/planner.h"

#include <algorithm>
#include <cmath>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/soft_bellman.h"

namespace rdfl {

constexpr EnumName<PlannerMethod> kPlannerMethodNames[] = {
    {PlannerMethod::kNewton, "newton"}, {PlannerMethod::kValueIteration, "value-iteration"}};

PlannerMethod ParsePlannerMethod(const std::string& text) {
  return ParseEnum(text, kPlannerMethodNames, "--planner", "method");
}
std::string ToString(PlannerMethod method) { return EnumToString(method, kPlannerMethodNames); }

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
    : options_(options), solver_(SystemSolver::Direct(options.lu)) {
  options_.Validate();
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

// The relative residual to which an inexact Newton step from residual r is solved.
// η = min(10⁻², r) keeps the convergence quadratic (Eisenstat–Walker "choice 2"-like);
// but the step need not be solved more accurately than the stopping test asks: the next
// residual is about η·r, so η ≥ 0.1·tolerance / r (Eisenstat–Walker's safeguard). Without
// it the last step from r ≈ 1e-10 was solved to 1e-10 when 1e-3 passes the test.
double ForcingTerm(double residual, double tolerance, const GmresOptions& linear) {
  const double eta = std::max(std::min(1e-2, residual), 0.1 * tolerance / residual);
  return std::clamp(eta, linear.tolerance, 1e-2);
}

void CheckInputs(const Problem& problem, const TransitionsD& P, const Eigen::VectorXd& R, double tau,
                 const std::string& where) {
  const int n = problem.num_states, m = problem.num_actions;
  if (P.rows() != n * m || P.cols() != n || R.size() != n * m)
    throw InputError(Cat(where, ": transitions ", P.rows(), " x ", P.cols(), " and rewards ", R.size(),
                         " do not match n = ", n, ", m = ", m));
  if (!(tau > 0.0)) throw InputError(Cat(where, ": tau must be > 0 (got ", tau, ")"));
}

}  // namespace

PlannerSolution Plan(const Problem& problem, const TransitionsD& P, const StateSystem& system,
                     const Eigen::VectorXd& R, double tau, const Eigen::VectorXd* warm_V,
                     const PlannerOptions& options, const GmresOptions& linear, SystemSolver& solver,
                     CsrMatrix* jacobian, const std::string& where) {
  CheckInputs(problem, P, R, tau, where);
  const int n = problem.num_states;
  const bool newton = options.method == PlannerMethod::kNewton;
  const std::string method = !newton ? "value iteration" : solver.iterative() ? "Newton-Krylov" : "Newton";
  const int max_iterations = newton ? options.max_newton_iterations : options.max_value_iterations;
  Eigen::VectorXd V = (warm_V && warm_V->size() == n) ? *warm_V : Eigen::VectorXd::Zero(n);
  PlannerSolution sol;
  std::vector<double> rhs(n), step;
  int it = 0;
  double residual = 0.0;
  for (;; ++it) {
    residual = Apply(problem, P, R, tau, V, &sol);
    CheckFinite(sol.V, where, it);
    if (residual <= options.tolerance) break;
    if (it == max_iterations) {
      if (newton)
        throw NumericalError(Cat(where, ": ", method, " did not converge in ", it,
                                 " iterations (relative residual ", residual, " > ", options.tolerance, ")"));
      throw NumericalError(Cat(where, ": value iteration did not converge in ", it,
                               " iterations (relative residual ", residual,
                               "); with gamma = 1 termination may not be certain: use gamma < 1, a "
                               "horizon, or --planner newton"));
    }
    if (!newton) {
      V = sol.V;
      continue;
    }
    // Newton step on V − F(V) = 0: (I − γΠP) δ = F(V) − V (one soft policy iteration).
    system.Assemble(P, sol.pi, problem.gamma, jacobian);
    for (int s = 0; s < n; ++s) rhs[s] = sol.V[s] - V[s];
    GmresOptions forcing = linear;
    forcing.tolerance = ForcingTerm(residual, options.tolerance, linear);
    step.assign(n, 0.0);
    sol.solves.Add(
        solver.Solve(*jacobian, false, rhs, forcing, &step, Cat(where, " (Newton iteration ", it, ")"))
            .Counts());
    for (int s = 0; s < n; ++s) V[s] += step[s];
  }
  // sol.Q, sol.pi are at V (the converged iterate); report V itself, not F(V), so that
  // Q = R + γ P V holds exactly.
  sol.V = V;
  system.Assemble(P, sol.pi, problem.gamma, jacobian);
  sol.solves.Add(
      solver.Prepare(*jacobian, Cat(where, " (Jacobian at the ", ToString(options.method), " solution)"))
          .Counts());
  sol.health.iterations = it;
  sol.health.residual = residual;
  sol.health.rcond = solver.rcond();
  return sol;
}

PlannerSolution SoftBellmanPlanner::Solve(const Problem& problem, const TransitionsD& P,
                                          const Eigen::VectorXd& R, double tau, const Eigen::VectorXd* warm_V,
                                          const std::string& where) {
  CheckInputs(problem, P, R, tau, where);  // before the state system, which needs the shapes right
  if (!system_ || &system_->transition_pattern() != P.pattern.get())
    system_ = std::make_unique<StateSystem>(P.pattern, problem.num_actions);
  return Plan(problem, P, *system_, R, tau, warm_V, options_, GmresOptions{}, solver_, &A_, where);
}

}  // namespace rdfl
