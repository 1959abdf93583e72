#include "experiments/gradcheck.h"

#include "autodiff/implicit_gradient.h"
#include "core/error.h"
#include "core/rng.h"
#include "solvers/planner.h"

namespace rdfl {

namespace {

Eigen::VectorXd GradientBy(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                           const Eigen::VectorXd& theta, ObjectiveOptions options, GradMode mode,
                           const Eigen::MatrixXd* directions, ObjectiveValue* value = nullptr) {
  options.grad_mode = mode;
  DecisionObjective objective(domain, terms, options);
  ObjectiveValue v = objective.Evaluate(theta, true, directions);
  if (value) *value = v;
  return v.gradient;
}

}  // namespace

GradientCheckReport CheckGradient(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                                  const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                  const GradientCheckOptions& check) {
  GradientCheckReport r;
  r.theta = theta;
  ObjectiveValue v;
  const int p = static_cast<int>(theta.size());
  Eigen::MatrixXd D;
  r.directional = p > check.max_full_params;
  if (r.directional) {
    Rng rng(0xd1ec);
    D.resize(p, check.directions);
    for (int c = 0; c < D.cols(); ++c)
      for (int j = 0; j < p; ++j) D(j, c) = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
  }
  const Eigen::MatrixXd* dirs = r.directional ? &D : nullptr;
  r.ift = GradientBy(domain, terms, theta, options, GradMode::kIft, dirs, &v);
  r.value = v.value;
  r.health = v.health;
  r.unrolled = GradientBy(domain, terms, theta, options, GradMode::kUnroll, dirs);
  r.fd = GradientBy(domain, terms, theta, options, GradMode::kFd, dirs);
  r.rel_error_fd = RelativeError(r.ift, r.fd);
  r.rel_error_unrolled = RelativeError(r.ift, r.unrolled);

  // M·dQ*/dθ = B at the first term.
  const Problem& problem = domain.problem();
  const ModelClass& model = domain.model();
  const double tau = options.tau > 0 ? options.tau : problem.tau;
  const TransitionsD P = model.Evaluate(theta);
  SoftBellmanPlanner planner(options.planner);
  const PlannerSolution sol =
      planner.Solve(problem, P, CombineRewards(problem.rewards, terms.front().w), tau, nullptr, "gradcheck");
  const SeedPlan plan(model);
  Eigen::MatrixXd B = BellmanParameterJacobian(model, plan, theta, sol.V, problem.gamma);
  if (r.directional) B = B * D;
  const Eigen::MatrixXd X = ImplicitQJacobian(P, sol.pi, problem.num_actions, problem.gamma, planner.jacobian_lu(), B);
  r.identity_residual = ImplicitIdentityResidual(P, sol.pi, problem.num_actions, problem.gamma, X, B);

  // Taylor test along a fixed pseudo-random direction scaled to the bounds.
  Rng rng(0x7a11);
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  Eigen::VectorXd d(theta.size());
  for (int j = 0; j < d.size(); ++j) d[j] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  d /= d.cwiseAbs().maxCoeff();
  double room = 1.0;  // the largest step that keeps θ + h d inside the bounds
  for (int j = 0; j < d.size(); ++j) {
    if (d[j] > 0) room = std::min(room, (hi[j] - theta[j]) / d[j]);
    if (d[j] < 0) room = std::min(room, (lo[j] - theta[j]) / d[j]);
  }
  ObjectiveOptions value_options = options;
  value_options.grad_mode = GradMode::kIft;
  DecisionObjective objective(domain, terms, value_options);
  auto f = [&](const Eigen::VectorXd& x) { return objective.Evaluate(x, false).value; };
  const Eigen::VectorXd full_gradient = r.directional ? objective.Evaluate(theta, true).gradient : r.ift;
  r.taylor = TaylorRemainderTest(f, theta, full_gradient, d, std::min(0.05, 0.5 * room), 16);

  auto fmt = [](const Eigen::VectorXd& x) {
    std::string s;
    for (int j = 0; j < std::min<int>(x.size(), 6); ++j) s += Cat(j ? ", " : "", x[j]);
    return s + (x.size() > 6 ? ", ..." : "");
  };
  if (!(r.rel_error_fd <= check.fd_tolerance))
    r.log.push_back(Cat("IFT (adjoint) [", fmt(r.ift), "] vs central finite differences [", fmt(r.fd),
                        "]: relative error ", r.rel_error_fd, " > ", check.fd_tolerance));
  if (!(r.rel_error_unrolled <= check.unroll_tolerance))
    r.log.push_back(Cat("IFT (adjoint) [", fmt(r.ift), "] vs unrolled Jets [", fmt(r.unrolled),
                        "]: relative error ", r.rel_error_unrolled, " > ", check.unroll_tolerance));
  if (!(r.identity_residual <= check.identity_tolerance))
    r.log.push_back(Cat("identity M dQ/dtheta = B: residual ", r.identity_residual, " > ", check.identity_tolerance));
  if (!r.taylor.passed) r.log.push_back(Cat("Taylor remainder test (IFT gradient): ", r.taylor.verdict));
  r.ok = r.log.empty();
  return r;
}

}  // namespace rdfl
