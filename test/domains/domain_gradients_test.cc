// Every registered domain is gradient-checked here without anyone writing a test for
// it (Crocoddyl's test_actions.cpp pattern): IFT vs finite differences, IFT vs unrolled
// Jets, M·dQ/dθ = B, and the Taylor-remainder test, for the DF and the RDF objective.
#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/gradcheck.h"
#include "test/fixtures/domain_preferences.h"
#include "test/fixtures/gradient_report.h"

using namespace rdfl;

TEST_CASE("every registered domain: DF and RDF gradients agree every way" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    auto d = DomainRegistry::Global().Create(info.name);
    const Eigen::VectorXd theta = d->model().default_theta();
    const Preference w = ParsePreference(d->defaults().w_train, d->problem().num_bases(), "w");
    ObjectiveOptions options;
    INFO("domain ", info.name, " (DF)");
    test::CheckCleanGradientReport(CheckGradient(*d, DfTerms(w), theta, options));
    INFO("domain ", info.name, " (RDF)");
    test::CheckCleanGradientReport(CheckGradient(*d, test::DefaultRdfTerms(*d, 3), theta, options));
  }
}

TEST_CASE("the Taylor test rejects a gradient that is slightly wrong") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    INFO("domain ", info.name);
    auto d = DomainRegistry::Global().Create(info.name);
    const Eigen::VectorXd theta = d->model().default_theta();
    const Preference w = ParsePreference(d->defaults().w_train, d->problem().num_bases(), "w");
    DecisionObjective objective(*d, DfTerms(w), ObjectiveOptions{});
    const Eigen::VectorXd g = objective.Evaluate(theta, true).gradient;
    auto f = [&](const Eigen::VectorXd& x) { return objective.Evaluate(x, false).value; };
    const Eigen::VectorXd dir = Eigen::VectorXd::Constant(theta.size(), 1.0 / std::sqrt(theta.size()));
    // From 0.2 down 20 halvings (to 2e-7): the steps where each domain is second order
    // (deep-sea-treasure: above 1e-4, below which its remainders are round-off).
    CHECK(TaylorRemainderTest(f, theta, g, dir, 0.2, 20).passed);
    // An error of 1% of the gradient's size along the test direction must be caught.
    const Eigen::VectorXd wrong = g + 0.01 * g.cwiseAbs().maxCoeff() * dir / dir.squaredNorm();
    const TaylorTest t = TaylorRemainderTest(f, theta, wrong, dir, 0.2, 20);
    INFO(t.verdict);
    CHECK_FALSE(t.passed);
  }
}

TEST_CASE("gradients are bit-identical whatever the thread count") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    INFO("domain ", info.name);
    auto d = DomainRegistry::Global().Create(info.name);
    const auto terms = test::DefaultRdfTerms(*d, 5);
    ObjectiveOptions one, two;
    two.threads = 2;
    DecisionObjective a(*d, terms, one), b(*d, terms, two);
    const Eigen::VectorXd theta = d->model().default_theta();
    const ObjectiveValue va = a.Evaluate(theta, true), vb = b.Evaluate(theta, true);
    CHECK(va.value == vb.value);
    CHECK(va.gradient == vb.gradient);
  }
}

TEST_CASE("directional gradient checks (for many parameters) agree with the full check") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  const Eigen::VectorXd theta = d->model().default_theta();
  const auto terms = DfTerms(ParsePreference(d->defaults().w_train, 2, "w"));
  GradientCheckOptions check;
  check.max_full_params = 10;  // 33 parameters: directional
  const GradientCheckReport r = CheckGradient(*d, terms, theta, ObjectiveOptions{}, check);
  CHECK(r.directional);
  CHECK(r.ift.size() == check.directions);
  test::CheckCleanGradientReport(r);
  const GradientCheckReport full = CheckGradient(*d, terms, theta, ObjectiveOptions{});
  CHECK_FALSE(full.directional);
  CHECK(full.ift.size() == theta.size());
}
