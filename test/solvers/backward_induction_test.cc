#include <doctest/doctest.h>

#include "autodiff/finite_difference.h"
#include "core/error.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "solvers/backward_induction.h"

using namespace rdfl;

TEST_CASE("finite-horizon backward induction over Jets gives exact θ-derivatives of the start value") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  const ModelClass& model = d->model();
  const Problem& pr = d->problem();
  const Eigen::VectorXd R = CombineRewards(pr.rewards, PreferenceFromScalar(0.4));
  const int H = 12;
  auto start_value = [&](const Eigen::VectorXd& theta) {
    const auto Q = SoftBackwardInduction(model.Evaluate(theta), R, pr.gamma, pr.tau, pr.num_actions, H);
    VectorT<double> V;
    SoftValue(Q[0], pr.num_actions, pr.tau, &V);
    return pr.start.dot(V);
  };
  const Eigen::VectorXd theta = model.default_theta();
  Eigen::VectorXd jet_grad(theta.size());
  for (int begin = 0; begin < theta.size(); begin += kJetStride) {
    std::vector<Jet> tj(theta.size());
    for (int j = 0; j < theta.size(); ++j)
      tj[j] = (j >= begin && j < begin + kJetStride) ? Jet(theta[j], j - begin) : Jet(theta[j]);
    Transitions<Jet> P;
    P.pattern = model.pattern();
    P.values.assign(P.pattern->nnz(), Jet(0.0));
    model.Transitions(tj.data(), P.values.data());
    const auto Q = SoftBackwardInduction(P, R, pr.gamma, pr.tau, pr.num_actions, H);
    VectorT<Jet> V;
    SoftValue(Q[0], pr.num_actions, pr.tau, &V);
    Jet J(0.0);
    for (int s = 0; s < pr.num_states; ++s) J += pr.start[s] * V[s];
    for (int j = begin; j < std::min<int>(theta.size(), begin + kJetStride); ++j)
      jet_grad[j] = J.v[j - begin];
  }
  const Eigen::VectorXd fd =
      CentralDifferences(start_value, theta, model.lower_bounds(), model.upper_bounds());
  CHECK(RelativeError(jet_grad, fd) < 1e-8);
  CHECK(jet_grad.cwiseAbs().maxCoeff() > 1e-4);
  // The finite-horizon true return is finite and the horizon is validated.
  const auto Q = SoftBackwardInduction(model.Evaluate(theta), R, pr.gamma, pr.tau, pr.num_actions, H);
  CHECK(std::isfinite(
      FiniteHorizonReturn(Q, d->true_transitions(), R, pr.start, pr.gamma, pr.tau, pr.num_actions)));
  CHECK_THROWS_AS(SoftBackwardInduction(model.Evaluate(theta), R, pr.gamma, pr.tau, pr.num_actions, 0),
                  InputError);
}
