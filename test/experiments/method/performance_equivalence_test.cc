// The performance work must not change the gradient: the reuse path (shared and
// preconditioned factorisations, warm starts along the preference chain, merged equal
// preferences) against the straightforward path (every Newton step and evaluation
// factorised, every preference on its own), to a relative 1e-8; and bit-identical
// results for any thread count.
#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/objective.h"
#include "test/fixtures/domain_preferences.h"

using namespace rdfl;

namespace {

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
}

std::unique_ptr<Domain> Navigation(int size) {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size", std::to_string(size));
  return DomainRegistry::Global().Create("navigation", config);
}

// |W| points on the domain's P(w) plus λ = 1 at w_train (w_train 0.8 lies on the 21-point grid).
std::vector<PreferenceTerm> Rdf(const Domain& d, int points) { return test::DefaultRdfTerms(d, points, 1.0); }

ObjectiveOptions Reuse(Preconditioning kind) {
  ObjectiveOptions o;
  o.reuse.preconditioning = kind;
  return o;
}

ObjectiveOptions Straightforward() {
  ObjectiveOptions o;
  o.reuse.enabled = false;
  return o;
}

}  // namespace

TEST_CASE("reuse path = straightforward path to 1e-8 on navigation, cold and along an optimiser's steps") {
  auto d = Navigation(16);
  const auto terms = Rdf(*d, 21);
  for (const Preconditioning kind : {Preconditioning::kNearbyLu, Preconditioning::kIlu0}) {
    INFO("preconditioner ", ToString(kind));
    DecisionObjective fast(*d, terms, Reuse(kind)), plain(*d, terms, Straightforward());
    Eigen::VectorXd theta = d->model().default_theta();
    for (int step = 0; step < 3; ++step) {
      INFO("step ", step);
      const ObjectiveValue a = fast.Evaluate(theta, true), b = plain.Evaluate(theta, true);
      CHECK(std::abs(a.value - b.value) <= 1e-10 * std::abs(b.value));
      CHECK(RelativeDifference(a.gradient, b.gradient) <= 1e-8);
      for (std::size_t t = 0; t < terms.size(); ++t)
        CHECK(a.terms[t].J == doctest::Approx(b.terms[t].J).epsilon(1e-10));
      // The reuse path solves 21 distinct preferences (w_train is a grid point) and
      // factorises far less often than once per Newton step; with ILU(0) not at all.
      CHECK(a.profile.groups == 21);
      CHECK(a.profile.solves.factorizations < b.profile.solves.factorizations / 2);
      if (kind == Preconditioning::kIlu0) {
        CHECK(a.profile.solves.factorizations == 0);
        CHECK(a.profile.solves.krylov_fallbacks == 0);
        CHECK(a.profile.solves.ilu_factorizations > 0);
      } else {
        CHECK(a.profile.solves.ilu_factorizations == 0);
      }
      theta += 0.05 * a.gradient / a.gradient.cwiseAbs().maxCoeff();
    }
  }
}

TEST_CASE("reuse path = straightforward path to 1e-8 on every registered domain") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    INFO("domain ", info.name);
    auto d = DomainRegistry::Global().Create(info.name);
    const auto terms = Rdf(*d, 5);
    DecisionObjective plain(*d, terms, Straightforward());
    const Eigen::VectorXd theta = d->model().default_theta();
    const ObjectiveValue b = plain.Evaluate(theta, true);
    for (const Preconditioning kind : {Preconditioning::kNearbyLu, Preconditioning::kIlu0}) {
      INFO("preconditioner ", ToString(kind));
      DecisionObjective fast(*d, terms, Reuse(kind));
      const ObjectiveValue a = fast.Evaluate(theta, true);
      CHECK(std::abs(a.value - b.value) <= 1e-10 * std::max(1.0, std::abs(b.value)));
      CHECK(RelativeDifference(a.gradient, b.gradient) <= 1e-8);
    }
  }
}

TEST_CASE("reuse path: bit-identical for 1, 2 and 3 threads whatever the chain count") {
  auto d = Navigation(12);
  const auto terms = Rdf(*d, 11);
  for (int chains : {1, 2, 3})
    for (const Preconditioning kind : {Preconditioning::kNearbyLu, Preconditioning::kIlu0}) {
      INFO("chains ", chains, ", preconditioner ", ToString(kind));
      ObjectiveOptions one = Reuse(kind);
      one.reuse.chains = chains;
      ObjectiveOptions two = one, three = one;
      two.threads = 2;
      three.threads = 3;
      DecisionObjective a(*d, terms, one), b(*d, terms, two), c(*d, terms, three);
      Eigen::VectorXd theta = d->model().default_theta();
      for (int step = 0; step < 2; ++step) {
        const ObjectiveValue va = a.Evaluate(theta, true), vb = b.Evaluate(theta, true),
                             vc = c.Evaluate(theta, true);
        CHECK(va.value == vb.value);
        CHECK(va.value == vc.value);
        CHECK(va.gradient == vb.gradient);
        CHECK(va.gradient == vc.gradient);
        theta[0] += 0.01;
      }
    }
}

TEST_CASE("reuse path with nearby LUs: one symbolic analysis per chain and system, reused across θ") {
  auto d = Navigation(10);
  ObjectiveOptions o = Reuse(Preconditioning::kNearbyLu);  // ILU(0) (the default) analyses nothing
  o.reuse.chains = 2;
  DecisionObjective objective(*d, Rdf(*d, 11), o);
  Eigen::VectorXd theta = d->model().default_theta();
  const ObjectiveValue first = objective.Evaluate(theta, true);
  CHECK(first.profile.solves.symbolic_factorizations == 4);  // 2 chains × (Newton Jacobian, evaluation in P*)
  theta[1] += 0.02;
  const ObjectiveValue second = objective.Evaluate(theta, true);
  CHECK(second.profile.solves.symbolic_factorizations == 0);
  // Warm from the previous θ, Newton needs few steps per preference.
  CHECK(second.profile.newton_iterations <= 3 * second.profile.groups);
}
