#include "solvers/policy_evaluation.h"

#include <cmath>

#include "core/error.h"

namespace rdfl {

namespace {
std::vector<double> ToStd(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
}  // namespace

PolicyEvaluation EvaluatePolicy(const Problem& truth, const TransitionsD& P_true, const StateSystem& system,
                                const Eigen::VectorXd& R, const Eigen::VectorXd& pi, bool with_visitation,
                                const GmresOptions& linear, SystemSolver& solver,
                                const PolicyEvaluation* guess, const std::string& where) {
  const int n = truth.num_states, m = truth.num_actions;
  CsrMatrix A;
  system.Assemble(P_true, pi, truth.gamma, &A);
  const std::string what = Cat(where, " (policy evaluation in the true MDP)");
  PolicyEvaluation out;
  out.solves.Add(solver.Prepare(A, what).Counts());  // V^π and ρ share A: a direct solver factorises it once
  std::vector<double> x = guess ? ToStd(guess->V) : std::vector<double>(n, 0.0);
  out.solves.Add(solver.Solve(A, false, ToStd(ApplyPolicy(pi, m, R)), linear, &x, what).Counts());
  out.V = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  out.J = truth.start.dot(out.V);
  out.Qpi = R + truth.gamma * Multiply(P_true, out.V);
  out.rcond = solver.rcond();
  if (with_visitation) {
    std::vector<double> rho =
        guess && guess->rho.size() == n ? ToStd(guess->rho) : std::vector<double>(n, 0.0);
    out.solves.Add(
        solver.Solve(A, true, ToStd(truth.start), linear, &rho, Cat(what, ", visitation")).Counts());
    out.rho = Eigen::Map<const Eigen::VectorXd>(rho.data(), n);
  }
  if (!std::isfinite(out.J)) throw NumericalError(Cat(where, ": the true return is not finite"));
  return out;
}

PolicyEvaluator::PolicyEvaluator(LuBackend backend) : solver_(SystemSolver::Direct(backend)) {}

PolicyEvaluation PolicyEvaluator::Evaluate(const Problem& problem, const TransitionsD& P_true,
                                           const Eigen::VectorXd& R, const Eigen::VectorXd& pi,
                                           bool with_visitation, const std::string& where) {
  if (!system_ || &system_->transition_pattern() != P_true.pattern.get())
    system_ = std::make_unique<StateSystem>(P_true.pattern, problem.num_actions);
  return EvaluatePolicy(problem, P_true, *system_, R, pi, with_visitation, GmresOptions{}, solver_, nullptr,
                        where);
}

}  // namespace rdfl
