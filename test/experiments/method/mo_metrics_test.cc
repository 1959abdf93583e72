// Multi-objective metrics against hand-computed cases, and the per-basis returns they are
// computed from against the scalar deployed return of every registered domain.
#include "experiments/method/mo_metrics.h"

#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/basis_returns.h"
#include "experiments/method/deployment.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {
Eigen::VectorXd V(std::initializer_list<double> x) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) v[i++] = e;
  return v;
}
}  // namespace

TEST_CASE("hypervolume: 2-D staircase, dominated points, points below the reference") {
  // [0,1]x[0,3] ∪ [0,2]x[0,2] ∪ [0,3]x[0,1]: 1·3 + 1·2 + 1·1 = 6.
  CHECK(Hypervolume({V({1, 3}), V({2, 2}), V({3, 1})}, V({0, 0})) == doctest::Approx(6.0));
  // A dominated point and a point not above the reference add nothing; order does not matter.
  CHECK(Hypervolume({V({3, 1}), V({1, 1}), V({2, 2}), V({-1, 9}), V({1, 3})}, V({0, 0})) ==
        doctest::Approx(6.0));
  // Shifting the reference to (1, 0.5): [1,2]x[.5,2] ∪ [1,3]x[.5,1] = 1·1.5 + 1·0.5 = 2.
  CHECK(Hypervolume({V({1, 3}), V({2, 2}), V({3, 1})}, V({1, 0.5})) == doctest::Approx(2.0));
  CHECK(Hypervolume({}, V({0, 0})) == 0.0);
  CHECK(test::MessageOf<InputError>([] {
          Hypervolume({V({1, 2, 3})}, V({0, 0}));
        }).find("reference") != std::string::npos);
}

TEST_CASE("hypervolume: 3-D unions by inclusion-exclusion") {
  // Three boxes of volume 2 whose pairwise and triple intersections are the unit cube:
  // 3·2 − 3·1 + 1 = 4.
  CHECK(Hypervolume({V({2, 1, 1}), V({1, 2, 1}), V({1, 1, 2})}, V({0, 0, 0})) == doctest::Approx(4.0));
  // Volume 3 each: 9 − 3 + 1 = 7; with a reference of (−1, −1, −1) every side grows by 1:
  // boxes 4·2·2 = 16, pairwise 2·2·2 = 8, triple 8: 48 − 24 + 8 = 32.
  CHECK(Hypervolume({V({3, 1, 1}), V({1, 3, 1}), V({1, 1, 3})}, V({0, 0, 0})) == doctest::Approx(7.0));
  CHECK(Hypervolume({V({3, 1, 1}), V({1, 3, 1}), V({1, 1, 3})}, V({-1, -1, -1})) == doctest::Approx(32.0));
  // One box: the product of its sides.
  CHECK(Hypervolume({V({2, 3, 4})}, V({1, 1, 1})) == doctest::Approx(1.0 * 2.0 * 3.0));
}

TEST_CASE("expected utility: the best policy of the set at each test preference") {
  // Policies returning (1,0) and (0,1); at w = (1,0) the first gives 1, at (.5,.5) either 0.5,
  // at (0,1) the second 1: 0.25·1 + 0.5·0.5 + 0.25·1 = 0.75.
  CHECK(ExpectedUtility({V({1, 0}), V({0, 1})}, {V({1, 0}), V({0.5, 0.5}), V({0, 1})}, {0.25, 0.5, 0.25}) ==
        doctest::Approx(0.75));
  // A dominated policy changes nothing.
  CHECK(ExpectedUtility({V({1, 0}), V({0, 1}), V({0.2, 0.2})}, {V({1, 0}), V({0.5, 0.5}), V({0, 1})},
                        {0.25, 0.5, 0.25}) == doctest::Approx(0.75));
}

TEST_CASE("per-basis returns: w·V is the deployed return, for every registered domain and both policies") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    CAPTURE(info.name);
    const auto domain = DomainRegistry::Global().Create(info.name);
    const int K = domain->problem().num_bases();
    const Eigen::VectorXd theta = domain->model().default_theta();
    for (PolicyKind policy : {PolicyKind::kGreedy, PolicyKind::kSoft}) {
      EvaluationOptions o;
      o.policy = policy;
      Preference w = Eigen::VectorXd::LinSpaced(K, 1.0, 2.0);
      w /= w.sum();
      for (const std::optional<Eigen::VectorXd>& t :
           {std::optional<Eigen::VectorXd>(theta), std::optional<Eigen::VectorXd>()}) {
        const Eigen::VectorXd V = DeployedBasisReturns(*domain, t, w, o);
        REQUIRE(V.size() == K);
        const double J = DeployedReturn(*domain, t, w, o);
        CHECK(w.dot(V) == doctest::Approx(J).epsilon(1e-9).scale(1.0));
      }
    }
  }
}
