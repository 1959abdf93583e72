#include "solvers/nearby_planner.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/soft_bellman.h"

namespace rdfl {

namespace {

// Q = R + γPV, F(V) = τ·LSE(Q/τ) into out->V; returns ‖F(V) − V‖∞ / max(1, ‖V‖∞).
double ApplyOperator(const Problem& problem, const TransitionsD& P, const Eigen::VectorXd& R, double tau,
                     const Eigen::VectorXd& V, PlannerSolution* out) {
  SoftBackup(P, R, problem.gamma, V, &out->Q);
  SoftPolicy(out->Q, problem.num_actions, tau, &out->V, &out->pi);
  const double scale = std::max(1.0, V.cwiseAbs().maxCoeff());
  return (out->V - V).cwiseAbs().maxCoeff() / scale;
}

std::vector<double> ToStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

PlannerSolution PlanNearby(const Problem& problem, const TransitionsD& P, const StateSystem& system,
                           const Eigen::VectorXd& R, double tau, const Eigen::VectorXd* warm_V,
                           const PlannerOptions& options, const GmresOptions& linear, NearbySolver& solver,
                           CsrMatrix* jacobian, const std::string& where) {
  const int n = problem.num_states, m = problem.num_actions;
  if (P.rows() != n * m || P.cols() != n || R.size() != n * m)
    throw InputError(Cat(where, ": transitions ", P.rows(), " x ", P.cols(), " and rewards ", R.size(),
                         " do not match n = ", n, ", m = ", m));
  if (options.method != PlannerMethod::kNewton)
    throw InputError(Cat(where, ": the nearby-reuse planner is Newton only (use reuse off for value iteration)"));
  Eigen::VectorXd V = (warm_V && warm_V->size() == n) ? *warm_V : Eigen::VectorXd::Zero(n);
  PlannerSolution sol;
  std::vector<double> rhs(n), step;
  int it = 0;
  double residual = 0.0;
  for (;; ++it) {
    residual = ApplyOperator(problem, P, R, tau, V, &sol);
    if (!sol.V.allFinite())
      throw NumericalError(Cat(where, ": soft-Bellman values became NaN or Inf at Newton iteration ", it,
                               " (check rewards and transitions for NaN, or use gamma < 1)"));
    if (residual <= options.tolerance) break;
    if (it == options.max_newton_iterations)
      throw NumericalError(Cat(where, ": Newton-Krylov did not converge in ", it, " iterations (relative residual ",
                               residual, " > ", options.tolerance, ")"));
    system.Assemble(P, sol.pi, problem.gamma, jacobian);
    for (int s = 0; s < n; ++s) rhs[s] = sol.V[s] - V[s];
    GmresOptions forcing = linear;
    // η_k = min(10⁻², r_k) keeps the convergence quadratic; but the step need not be
    // solved more accurately than the stopping test asks: the next residual is about
    // η_k·r_k, so η_k ≥ 0.1·tolerance / r_k (Eisenstat–Walker's safeguard). Without it the
    // last step from r_k ≈ 1e-10 was solved to 1e-10 when 1e-3 passes the test.
    const double eta = std::max(std::min(1e-2, residual), 0.1 * options.tolerance / residual);
    forcing.tolerance = std::clamp(eta, linear.tolerance, 1e-2);
    step.assign(n, 0.0);
    solver.Solve(*jacobian, false, rhs, forcing, &step, Cat(where, " (Newton iteration ", it, ")"));
    for (int s = 0; s < n; ++s) V[s] += step[s];
  }
  sol.V = V;  // Q, π are at V, so Q = R + γ P V holds exactly (as in planner.cc)
  system.Assemble(P, sol.pi, problem.gamma, jacobian);
  sol.health.iterations = it;
  sol.health.residual = residual;
  sol.health.rcond = solver.rcond();
  return sol;
}

PolicyEvaluation EvaluateNearby(const Problem& truth, const TransitionsD& P_true, const StateSystem& system,
                                const Eigen::VectorXd& R, const Eigen::VectorXd& pi, bool with_visitation,
                                const GmresOptions& linear, NearbySolver& solver, const PolicyEvaluation* guess,
                                const std::string& where) {
  const int n = truth.num_states, m = truth.num_actions;
  CsrMatrix A;
  system.Assemble(P_true, pi, truth.gamma, &A);
  const std::string what = Cat(where, " (policy evaluation in the true MDP)");
  std::vector<double> x = guess ? ToStd(guess->V) : std::vector<double>(n, 0.0);
  solver.Solve(A, false, ToStd(ApplyPolicy(pi, m, R)), linear, &x, what);
  PolicyEvaluation out;
  out.V = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  out.J = truth.start.dot(out.V);
  out.Qpi = R + truth.gamma * Multiply(P_true, out.V);
  out.rcond = solver.rcond();
  if (with_visitation) {
    std::vector<double> rho = guess && guess->rho.size() == n ? ToStd(guess->rho) : std::vector<double>(n, 0.0);
    solver.Solve(A, true, ToStd(truth.start), linear, &rho, Cat(what, ", visitation"));
    out.rho = Eigen::Map<const Eigen::VectorXd>(rho.data(), n);
  }
  if (!std::isfinite(out.J)) throw NumericalError(Cat(where, ": the true return is not finite"));
  return out;
}

Eigen::VectorXd AdjointSolveNearby(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                   const CsrMatrix& jacobian, const Eigen::VectorXd& g, const GmresOptions& linear,
                                   NearbySolver& solver, std::vector<double>* u, const std::string& where) {
  const Eigen::VectorXd Ptg = MultiplyTranspose(P, g);
  solver.Solve(jacobian, true, ToStd(Ptg), linear, u, Cat(where, " (adjoint solve)"));
  return g + gamma * ApplyPolicyTranspose(pi, m, Eigen::Map<const Eigen::VectorXd>(u->data(), u->size()));
}

}  // namespace rdfl
