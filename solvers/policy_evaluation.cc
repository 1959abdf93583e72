#include "solvers/policy_evaluation.h"

#include <cmath>

#include "core/error.h"

namespace rdfl {

PolicyEvaluator::PolicyEvaluator(LuBackend backend) : lu_(MakeSparseLu(backend)) {}

PolicyEvaluation PolicyEvaluator::Evaluate(const Problem& problem, const TransitionsD& P_true,
                                           const Eigen::VectorXd& R, const Eigen::VectorXd& pi,
                                           bool with_visitation, const std::string& where) {
  const int n = problem.num_states, m = problem.num_actions;
  if (!system_ || &system_->transition_pattern() != P_true.pattern.get())
    system_ = std::make_unique<StateSystem>(P_true.pattern, m);
  system_->Assemble(P_true, pi, problem.gamma, &A_);
  lu_->Factorize(A_, Cat(where, " (policy evaluation in the true MDP)"));
  const Eigen::VectorXd r_pi = ApplyPolicy(pi, m, R);
  std::vector<double> b(r_pi.data(), r_pi.data() + n), x;
  lu_->Solve(b, &x, false);
  PolicyEvaluation out;
  out.V = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  out.J = problem.start.dot(out.V);
  out.Qpi = R + problem.gamma * Multiply(P_true, out.V);
  out.rcond = lu_->stats().rcond;
  if (with_visitation) {
    std::vector<double> d0(problem.start.data(), problem.start.data() + n), rho;
    lu_->Solve(d0, &rho, true);
    out.rho = Eigen::Map<const Eigen::VectorXd>(rho.data(), n);
  }
  if (!std::isfinite(out.J)) throw NumericalError(Cat(where, ": the true return is not finite"));
  return out;
}

Eigen::VectorXd ReturnGradientWrtQ(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int m, double tau) {
  Eigen::VectorXd g(pi.size());
  for (Eigen::Index i = 0; i < pi.size(); ++i) {
    const Eigen::Index s = i / m;
    g[i] = eval.rho[s] * pi[i] * (eval.Qpi[i] - eval.V[s]) / tau;
  }
  return g;
}

}  // namespace rdfl
