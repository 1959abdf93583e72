#include <doctest/doctest.h>

#include <random>

#include "autodiff/implicit_gradient.h"
#include "core/registry.h"
#include "core/soft_bellman.h"
#include "domains/builtin.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"

using namespace rdfl;

namespace {

// Discounted return of one episode of policy pi in the tabular MDP P (terminates with
// each row's missing mass).
double Rollout(const Problem& pr, const TransitionsD& P, const Eigen::VectorXd& R, const Eigen::VectorXd& pi,
               std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const double* p, int count) {
    double x = u(rng);
    for (int k = 0; k < count; ++k)
      if ((x -= p[k]) < 0) return k;
    return -1;  // the missing mass: termination
  };
  int s = sample(pr.start.data(), pr.num_states);
  double J = 0.0, discount = 1.0;
  for (int t = 0; t < 100000 && s >= 0; ++t) {
    const int a = sample(pi.data() + s * pr.num_actions, pr.num_actions);
    const int i = s * pr.num_actions + a;
    J += discount * R[i];
    discount *= pr.gamma;
    const int begin = P.pattern->row_ptr[i],
              k = sample(P.values.data() + begin, P.pattern->row_ptr[i + 1] - begin);
    s = k < 0 ? -1 : P.pattern->col[begin + k];
  }
  return J;
}

struct Setup {
  std::unique_ptr<Domain> d;
  Eigen::VectorXd R, pi;
  Setup() {
    RegisterBuiltinDomains();
    d = DomainRegistry::Global().Create("slippery-ring");
    R = CombineRewards(d->problem().rewards, PreferenceFromScalar(0.6));
    SoftBellmanPlanner planner(PlannerOptions{});
    pi = planner
             .Solve(d->problem(), d->model().Evaluate(d->model().default_theta()), R, d->problem().tau,
                    nullptr, "t")
             .pi;
  }
};

}  // namespace

TEST_CASE("exact policy evaluation agrees with Monte Carlo rollouts in the true MDP") {
  Setup s;
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  const PolicyEvaluation e =
      evaluator.Evaluate(s.d->problem(), s.d->true_transitions(), s.R, s.pi, true, "test");
  std::mt19937_64 rng(12345);
  const int episodes = 40000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < episodes; ++k) {
    const double J = Rollout(s.d->problem(), s.d->true_transitions(), s.R, s.pi, rng);
    sum += J;
    sum2 += J * J;
  }
  const double mean = sum / episodes, se = std::sqrt((sum2 / episodes - mean * mean) / episodes);
  INFO("exact ", e.J, " Monte Carlo ", mean, " ± ", se);
  CHECK(std::abs(mean - e.J) < 4.0 * se);
  CHECK(se < 0.05 * std::abs(e.J) + 0.02);  // the comparison has power
}

TEST_CASE("the policy gradient ∂J/∂Q through the softmax matches finite differences") {
  Setup s;
  const Problem& pr = s.d->problem();
  const double tau = pr.tau;
  // Q from the policy: any Q with softmax(Q/τ) = π; perturb Q and re-evaluate J.
  Eigen::VectorXd Q = tau * s.pi.array().log().matrix();
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  auto J = [&](const Eigen::VectorXd& q) {
    Eigen::VectorXd V, pi;
    SoftPolicy(q, pr.num_actions, tau, &V, &pi);
    return evaluator.Evaluate(pr, s.d->true_transitions(), s.R, pi, false, "fd").J;
  };
  Eigen::VectorXd V, pi;
  SoftPolicy(Q, pr.num_actions, tau, &V, &pi);
  const PolicyEvaluation e = evaluator.Evaluate(pr, s.d->true_transitions(), s.R, pi, true, "test");
  const Eigen::VectorXd g = ReturnGradientWrtQ(e, pi, pr.num_actions, tau);
  double worst = 0.0;
  for (int i = 0; i < Q.size(); ++i) {
    const double h = 1e-5;
    Eigen::VectorXd qp = Q, qm = Q;
    qp[i] += h;
    qm[i] -= h;
    worst = std::max(worst, std::abs((J(qp) - J(qm)) / (2 * h) - g[i]));
  }
  CHECK(worst < 1e-7 * std::max(1.0, g.cwiseAbs().maxCoeff()));
}
