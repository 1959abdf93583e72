// DecisionObjective (experiments/method/objective.h) as a unit: its one group pipeline on both
// paths — the plain path (one group per term, direct solvers) and the reuse path (equal
// preferences merged, chains of iterative solvers) — its value Σ c_t J_t, its warm starts
// and its rcond rule. The path-equivalence and gradient checks are in
// performance_equivalence_test.cc and domain_gradients_test.cc.
#include "experiments/method/objective.h"

#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"

using namespace rdfl;

namespace {

std::unique_ptr<Domain> SmallNavigation() {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size", "6");
  return DomainRegistry::Global().Create("navigation", config);
}

// Three terms, two of them the same preference (as w_train on the P(w) grid).
std::vector<PreferenceTerm> TermsWithRepeat() {
  return {{PreferenceFromScalar(0.5), 1.0, "test"},
          {PreferenceFromScalar(0.8), 2.0, "test"},
          {PreferenceFromScalar(0.5), 3.0, "train"}};
}

ObjectiveOptions Plain() {
  ObjectiveOptions o;
  o.reuse.enabled = false;
  return o;
}

}  // namespace

TEST_CASE(
    "objective: plain path one group per term, reuse path merges equal preferences, value = Σ c_t J_t") {
  const auto d = SmallNavigation();
  const Eigen::VectorXd theta = d->model().default_theta();
  const std::vector<PreferenceTerm> terms = TermsWithRepeat();
  DecisionObjective plain(*d, terms, Plain()), reuse(*d, terms, ObjectiveOptions{});
  const ObjectiveValue p = plain.Evaluate(theta, true), r = reuse.Evaluate(theta, true);
  CHECK(p.profile.groups == 3);
  CHECK(r.profile.groups == 2);
  for (const ObjectiveValue* v : {&p, &r}) {
    REQUIRE(v->terms.size() == terms.size());
    double sum = 0.0;
    for (std::size_t t = 0; t < terms.size(); ++t) sum += terms[t].weight * v->terms[t].J;
    CHECK(v->value == doctest::Approx(sum).epsilon(1e-15));
  }
  CHECK(r.terms[0].J == r.terms[2].J);  // one group, one output
  CHECK(p.terms[0].J == p.terms[2].J);  // solved twice, by the same deterministic pipeline
  CHECK(r.value == doctest::Approx(p.value).epsilon(1e-10));
  CHECK((r.gradient - p.gradient).cwiseAbs().maxCoeff() < 1e-8 * p.gradient.cwiseAbs().maxCoeff());
  // Direct solves on the plain path, GMRES on the reuse path (ILU(0): no factorisation needed here).
  CHECK(p.profile.solves.krylov_solves == 0);
  CHECK(p.profile.solves.direct_solves > 0);
  CHECK(r.profile.solves.krylov_solves > 0);
}

TEST_CASE(
    "objective: warm starts from the previous θ on both paths, warm_start off repeats the cold numbers") {
  const auto d = SmallNavigation();
  const Eigen::VectorXd theta = d->model().default_theta();
  for (bool reuse : {false, true}) {
    INFO("reuse ", reuse);
    ObjectiveOptions o = reuse ? ObjectiveOptions{} : Plain();
    DecisionObjective warm(*d, TermsWithRepeat(), o);
    const ObjectiveValue first = warm.Evaluate(theta, true), second = warm.Evaluate(theta, true);
    CHECK(first.profile.newton_iterations > 0);
    CHECK(second.profile.newton_iterations == 0);  // started at its own fixed point
    CHECK(second.value == doctest::Approx(first.value).epsilon(1e-12));
    o.warm_start = false;
    DecisionObjective cold(*d, TermsWithRepeat(), o);
    const ObjectiveValue a = cold.Evaluate(theta, true), b = cold.Evaluate(theta, true);
    CHECK(a.value == b.value);
    CHECK(a.gradient == b.gradient);
    CHECK(a.profile.newton_iterations == b.profile.newton_iterations);
    CHECK(a.profile.newton_iterations == first.profile.newton_iterations);
  }
}

TEST_CASE("objective: the rcond rule counts factorised systems only (ILU(0) throughout reports none)") {
  const auto d = SmallNavigation();
  const Eigen::VectorXd theta = d->model().default_theta();
  DecisionObjective plain(*d, TermsWithRepeat(), Plain()), reuse(*d, TermsWithRepeat(), ObjectiveOptions{});
  const ObjectiveValue p = plain.Evaluate(theta, true), r = reuse.Evaluate(theta, true);
  CHECK(p.health.min_rcond > 0.0);
  CHECK(p.health.min_rcond < 1.0);  // the direct path's LUs are estimated
  REQUIRE(r.profile.solves.factorizations == 0);
  CHECK(r.health.min_rcond == 1.0);  // no LU, no estimate: not a sign of ill-conditioning
  ObjectiveOptions nearby;
  nearby.reuse.preconditioning = Preconditioning::kNearbyLu;
  const ObjectiveValue n = DecisionObjective(*d, TermsWithRepeat(), nearby).Evaluate(theta, true);
  CHECK(n.profile.solves.factorizations > 0);
  CHECK(n.health.min_rcond < 1.0);
}

TEST_CASE("objective: value iteration takes the plain path and agrees with Newton") {
  const auto d = SmallNavigation();
  const Eigen::VectorXd theta = d->model().default_theta();
  ObjectiveOptions vi;
  vi.planner.method = PlannerMethod::kValueIteration;  // reuse stays on, but Newton only uses it
  const ObjectiveValue v = DecisionObjective(*d, TermsWithRepeat(), vi).Evaluate(theta, true);
  const ObjectiveValue n = DecisionObjective(*d, TermsWithRepeat(), Plain()).Evaluate(theta, true);
  CHECK(v.profile.groups == 3);
  CHECK(v.profile.solves.krylov_solves == 0);
  CHECK(v.value == doctest::Approx(n.value).epsilon(1e-9));
  CHECK((v.gradient - n.gradient).cwiseAbs().maxCoeff() < 1e-7 * n.gradient.cwiseAbs().maxCoeff());
}
