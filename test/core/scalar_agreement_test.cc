#include <doctest/doctest.h>

#include "core/registry.h"
#include "core/soft_bellman.h"
#include "domains/builtin.h"
#include "test/fixtures/domain_preferences.h"

using namespace rdfl;

TEST_CASE("double and Jet evaluations agree on values for every domain's model and operator") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    INFO("domain ", info.name);
    auto d = DomainRegistry::Global().Create(info.name);
    const ModelClass& model = d->model();
    const Eigen::VectorXd theta = model.default_theta();
    const TransitionsD P = model.Evaluate(theta);
    Transitions<Jet> PJ;
    PJ.pattern = model.pattern();
    PJ.values.assign(PJ.pattern->nnz(), Jet(0.0));
    std::vector<Jet> tj(theta.size());
    for (int j = 0; j < theta.size(); ++j) tj[j] = Jet(theta[j], j % kJetStride);
    model.Transitions(tj.data(), PJ.values.data());
    double worst = 0.0;
    for (int e = 0; e < PJ.pattern->nnz(); ++e)
      worst = std::max(worst, std::abs(PJ.values[e].a - P.values[e]));
    CHECK(worst <= 1e-14);  // Jet division multiplies by a reciprocal: a few ulps

    const Eigen::VectorXd R = CombineRewards(d->problem().rewards, test::PreferenceFor(*d, 0.5));
    Eigen::VectorXd V = Eigen::VectorXd::LinSpaced(d->problem().num_states, -1.0, 2.0), Q, Vout, pi;
    VectorT<Jet> VJ(V.size()), QJ, VoutJ;
    for (int s = 0; s < V.size(); ++s) VJ[s] = Jet(V[s]);
    SoftBackup(P, R, d->problem().gamma, V, &Q);
    SoftBackup(PJ, R, d->problem().gamma, VJ, &QJ);
    SoftPolicy(Q, d->problem().num_actions, d->problem().tau, &Vout, &pi);
    SoftValue(QJ, d->problem().num_actions, d->problem().tau, &VoutJ);
    for (int i = 0; i < Q.size(); ++i) CHECK(QJ[i].a == doctest::Approx(Q[i]).epsilon(1e-14));
    for (int s = 0; s < Vout.size(); ++s) CHECK(VoutJ[s].a == doctest::Approx(Vout[s]).epsilon(1e-14));
  }
}

TEST_CASE("log-sum-exp shifted by a double max: no overflow, exact derivative") {
  VectorT<Jet> Q(2), V;
  Q[0] = Jet(1000.0, 0);
  Q[1] = Jet(999.0, 1);
  SoftValue(Q, 2, 1.0, &V);
  const double p0 = 1.0 / (1.0 + std::exp(-1.0));
  CHECK(std::isfinite(V[0].a));
  CHECK(V[0].a == doctest::Approx(1000.0 + std::log1p(std::exp(-1.0))));
  CHECK(V[0].v[0] == doctest::Approx(p0));  // ∂V/∂Q = π
  CHECK(V[0].v[1] == doctest::Approx(1.0 - p0));
}
