// Multi-objective metrics against hand-computed cases, and the per-basis returns they are
// computed from against the scalar deployed return of every registered domain.
#include "experiments/method/mo_metrics.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

#include "core/registry.h"
#include "core/rng.h"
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

namespace {

// |∪ boxes| = Σ over nonempty subsets S of (−1)^(|S|+1) |∩_S boxes|, ∩ = [r, min_S p]:
// exact, independent of Hypervolume's algorithm, and exponential in the points.
double InclusionExclusion(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& reference) {
  const int n = static_cast<int>(points.size());
  const Eigen::Index K = reference.size();
  double exact = 0.0;
  for (int mask = 1; mask < (1 << n); ++mask) {
    Eigen::VectorXd corner = Eigen::VectorXd::Constant(K, 1e300);
    int size = 0;
    for (int i = 0; i < n; ++i)
      if ((mask >> i) & 1) {
        corner = corner.cwiseMin(points[i]);
        ++size;
      }
    double volume = 1.0;
    for (Eigen::Index k = 0; k < K; ++k) volume *= std::max(0.0, corner[k] - reference[k]);
    exact += (size % 2 ? 1.0 : -1.0) * volume;
  }
  return exact;
}

// Recursive slicing along the last coordinate (the algorithm Hypervolume used before WFG):
// exact, polynomial of degree K − 1 in the points, a second independent reference.
double Slicing(std::vector<Eigen::VectorXd> points) {  // relative to the reference, all > 0
  if (points.empty()) return 0.0;
  const Eigen::Index d = points.front().size();
  if (d == 1) {
    double best = 0.0;
    for (const auto& p : points) best = std::max(best, p[0]);
    return best;
  }
  std::sort(points.begin(), points.end(), [d](const auto& a, const auto& b) { return a[d - 1] > b[d - 1]; });
  double volume = 0.0;
  std::vector<Eigen::VectorXd> reaching;
  for (std::size_t i = 0; i < points.size(); ++i) {
    reaching.push_back(points[i].head(d - 1));
    const double next = i + 1 < points.size() ? points[i + 1][d - 1] : 0.0;
    volume += (points[i][d - 1] - next) * Slicing(reaching);
  }
  return volume;
}

}  // namespace

TEST_CASE("hypervolume is exact: random sets in K = 2 to 6 against inclusion-exclusion and slicing" *
          doctest::test_suite("statistical")) {
  Rng rng(DeriveSeed(13, 32));
  std::uniform_real_distribution<double> u(-1.0, 2.0);
  std::uniform_int_distribution<int> grid(-1, 3);  // ties, duplicates and dominated points
  double worst = 0.0;
  int sets = 0;
  for (int K = 2; K <= 6; ++K)
    for (int trial = 0; trial < 60; ++trial) {
      const int n = 1 + trial % 12;
      std::vector<Eigen::VectorXd> points;
      for (int i = 0; i < n; ++i) {
        Eigen::VectorXd p(K);
        for (int k = 0; k < K; ++k) p[k] = trial % 2 ? u(rng) : grid(rng);  // some below the reference
        points.push_back(p);
      }
      const Eigen::VectorXd reference = Eigen::VectorXd::Zero(K);
      const double exact = InclusionExclusion(points, reference);
      worst = std::max(worst, std::abs(Hypervolume(points, reference) - exact) / std::max(1.0, exact));
      ++sets;
    }
  // Sets too large for inclusion-exclusion: 40 points on the positive unit sphere (all
  // mutually non-dominated, the hard case for WFG), against slicing.
  std::normal_distribution<double> n01;
  for (int K = 3; K <= 5; ++K)
    for (int trial = 0; trial < 3; ++trial) {
      std::vector<Eigen::VectorXd> points;
      for (int i = 0; i < 40; ++i) {
        Eigen::VectorXd p(K);
        for (int k = 0; k < K; ++k) p[k] = std::abs(n01(rng));
        points.push_back(p.normalized());
      }
      const double exact = Slicing(points);
      worst = std::max(worst, std::abs(Hypervolume(points, Eigen::VectorXd::Zero(K)) - exact) / exact);
      ++sets;
    }
  MESSAGE(sets, " sets; largest relative |hypervolume - reference| = ", worst);
  CHECK(worst <= 1e-12);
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
