// The rules behind `--pw-rule adaptive` and the simplex-gauss / dirichlet-gauss specs
// (core/quadrature_rules.h, core/pw_spec.h): the degrees each is exact to, positive
// weights summing to the mass, and the P(w) specs built on them with their refusals.
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"
#include "core/pw_spec.h"
#include "core/quadrature_rules.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

double Apply(const std::vector<double>& x, const std::vector<double>& w, int d) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) s += w[i] * std::pow(x[i], d);
  return s;
}

// E[Π x_k^m_k] under Dirichlet(α): Π Γ(α_k + m_k)/Γ(α_k) · Γ(Σα)/Γ(Σα + Σm).
double DirichletMoment(const std::vector<double>& alpha, const std::vector<int>& m) {
  double a = 0.0, log_moment = 0.0;
  int total = 0;
  for (std::size_t k = 0; k < alpha.size(); ++k) {
    log_moment += std::lgamma(alpha[k] + m[k]) - std::lgamma(alpha[k]);
    a += alpha[k];
    total += m[k];
  }
  return std::exp(log_moment + std::lgamma(a) - std::lgamma(a + total));
}

double RuleMoment(const SimplexRule& rule, const std::vector<int>& m) {
  double s = 0.0;
  for (std::size_t i = 0; i < rule.points.size(); ++i) {
    double f = 1.0;
    for (std::size_t k = 0; k < m.size(); ++k) f *= std::pow(rule.points[i][k], m[k]);
    s += rule.weights[i] * f;
  }
  return s;
}

// Every exponent vector m ∈ N^K with Σ m = degree.
void Exponents(int K, int degree, std::vector<int>& m, int pos, std::vector<std::vector<int>>* out) {
  if (pos == K - 1) {
    m[pos] = degree;
    out->push_back(m);
    return;
  }
  for (int v = 0; v <= degree; ++v) {
    m[pos] = v;
    Exponents(K, degree - v, m, pos + 1, out);
  }
}

}  // namespace

TEST_CASE("Gauss-Kronrod 15: K15 exact to degree 22, its embedded G7 to degree 13, weights positive") {
  const KronrodPair& gk = GaussKronrod15();
  REQUIRE(gk.kronrod.x.size() == 15);
  REQUIRE(gk.gauss_w.size() == 15);
  int gauss_nodes = 0;
  for (std::size_t i = 0; i < 15; ++i) {
    CHECK(gk.kronrod.w[i] > 0.0);
    if (i) CHECK(gk.kronrod.x[i] > gk.kronrod.x[i - 1]);
    if (gk.gauss_w[i] > 0.0) ++gauss_nodes;
  }
  CHECK(gauss_nodes == 7);
  // The embedded rule is Gauss-Legendre(7), node for node.
  const RuleOnInterval g7 = GaussLegendre(7);
  for (std::size_t i = 0, j = 0; i < 15; ++i)
    if (gk.gauss_w[i] > 0.0) {
      CHECK(gk.kronrod.x[i] == doctest::Approx(g7.x[j]).epsilon(1e-14).scale(1.0));
      CHECK(gk.gauss_w[i] == doctest::Approx(g7.w[j]).epsilon(1e-13));
      ++j;
    }
  for (int d = 0; d <= 24; ++d) {
    INFO("degree " << d);
    const double exact = d % 2 ? 0.0 : 2.0 / (d + 1);
    const double k = Apply(gk.kronrod.x, gk.kronrod.w, d), g = Apply(gk.kronrod.x, gk.gauss_w, d);
    if (d <= 22) CHECK(k == doctest::Approx(exact).epsilon(1e-14).scale(1.0));
    if (d <= 13) CHECK(g == doctest::Approx(exact).epsilon(1e-14).scale(1.0));
    if (d == 14) CHECK(std::abs(g - exact) > 1e-6);  // and no further: the estimate sees x^14
    if (d == 24) CHECK(std::abs(k - exact) > 1e-12);
  }
}

TEST_CASE("Stroud conical product: exact for Dirichlet moments up to degree 2n-1 on K = 3, 4") {
  for (const std::vector<double>& alpha :
       std::vector<std::vector<double>>{{1, 1, 1}, {2, 1, 3}, {1.5, 2.5, 1}, {1, 1, 1, 1}, {3, 1, 2, 1.5}}) {
    const int K = static_cast<int>(alpha.size());
    for (int n = 1; n <= 4; ++n) {
      const SimplexRule rule = StroudConicalProduct(n, alpha);
      REQUIRE(rule.points.size() == static_cast<std::size_t>(std::pow(n, K - 1)));
      double total = 0.0;
      for (std::size_t i = 0; i < rule.points.size(); ++i) {
        CHECK(rule.weights[i] > 0.0);
        total += rule.weights[i];
        double sum = 0.0;
        for (double x : rule.points[i]) {
          CHECK(x >= 0.0);
          sum += x;
        }
        CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
      }
      CHECK(total == doctest::Approx(1.0).epsilon(1e-14));
      double worst_past_degree = 0.0;
      for (int degree = 0; degree <= 2 * n; ++degree) {
        std::vector<std::vector<int>> ms;
        std::vector<int> m(K);
        Exponents(K, degree, m, 0, &ms);
        for (const auto& e : ms) {
          const double exact = DirichletMoment(alpha, e), got = RuleMoment(rule, e);
          INFO("K " << K << " n " << n << " degree " << degree << " alpha0 " << alpha[0]);
          if (degree <= 2 * n - 1)
            CHECK(got == doctest::Approx(exact).epsilon(1e-12));
          else
            worst_past_degree = std::max(worst_past_degree, std::abs(got - exact) / exact);
        }
      }
      CHECK(worst_past_degree > 1e-8);  // exactness ends at 2n - 1: the test can fail
    }
  }
  CHECK_THROWS_AS(StroudConicalProduct(0, {1, 1, 1}), InputError);
  CHECK_THROWS_AS(StroudConicalProduct(2, {1}), InputError);
  CHECK_THROWS_AS(StroudConicalProduct(2, {1, 0.5, 1}), InputError);
}

TEST_CASE("P(w): simplex-gauss and dirichlet-gauss specs, and their refusals") {
  PwOptions o{"simplex-gauss:3", 11, QuadratureRule::kTrapezoid, 3};
  Quadrature q = MakeQuadrature(o);
  CHECK(q.points.size() == 9);
  double total = 0.0;
  for (double c : q.weights) total += c;
  CHECK(total == doctest::Approx(1.0).epsilon(1e-14));
  // E[w_1 w_2] under the uniform simplex of K = 3 is 1/12 (Dirichlet(1,1,1)); degree 2 ≤ 5.
  double m = 0.0;
  for (std::size_t i = 0; i < q.points.size(); ++i) m += q.weights[i] * q.points[i][0] * q.points[i][1];
  CHECK(m == doctest::Approx(1.0 / 12).epsilon(1e-12));
  o = {"dirichlet-gauss:2/1/1/3:2", 11, QuadratureRule::kGauss, 4};
  q = MakeQuadrature(o);
  CHECK(q.points.size() == 8);
  double mean0 = 0.0;
  for (std::size_t i = 0; i < q.points.size(); ++i) mean0 += q.weights[i] * q.points[i][0];
  CHECK(mean0 == doctest::Approx(2.0 / 7).epsilon(1e-12));
  for (const auto& [spec, K, needle] : std::vector<std::tuple<std::string, int, std::string>>{
           {"simplex-gauss:0", 3, "node count N must be an integer in [1, 100]"},
           {"simplex-gauss:2.5", 3, "node count N"},
           {"simplex-gauss:101", 3, "node count N"},
           {"simplex-gauss", 3, "simplex-gauss takes one node count"},
           {"dirichlet-gauss:1/1:3", 3, "needs K = 3 concentrations"},
           {"dirichlet-gauss:1/0.5/1:3", 3, "finite and >= 1"},
           {"dirichlet-gauss:3", 3, "dirichlet-gauss takes concentrations"},
           {"simplex-gauss:100", 5, "N^(K-1)"}}) {
    PwOptions bad{spec, 11, QuadratureRule::kTrapezoid, K};
    INFO(spec);
    CHECK_THROWS_WITH_AS(MakeQuadrature(bad), doctest::Contains(needle.c_str()), InputError);
  }
}

TEST_CASE("P(w): --pw-rule adaptive places 15 Kronrod nodes per piece and refuses what it cannot estimate") {
  for (const std::string spec :
       {"uniform:0.2:1", "beta:1.5:3:0.5:1", "normal:0.6:0.2:0:1", "uniform:0:0.25+uniform:0.75:1"}) {
    INFO(spec);
    const int terms = spec.find('+') == std::string::npos ? 1 : 2;
    for (int pieces : {1, 3}) {
      PwOptions o{spec, pieces, QuadratureRule::kAdaptive, 2};
      const Quadrature q = MakeQuadrature(o);
      CHECK(q.points.size() == static_cast<std::size_t>(15 * pieces * terms));
      double total = 0.0;
      for (double c : q.weights) total += c;
      CHECK(total == doctest::Approx(1.0).epsilon(1e-14));
    }
    // Explicit pieces, as --pw-tolerance chooses them, against the same pieces made equal.
    PwOptions equal{spec, 2, QuadratureRule::kAdaptive, 2};
    PwOptions given = equal;
    for (const IntervalFamilyTerm& t : AdaptiveIntervalTerms(equal))
      given.pieces.push_back({t.lo, 0.5 * (t.lo + t.hi), t.hi});
    const Quadrature a = MakeQuadrature(equal), b = MakeQuadrature(given);
    REQUIRE(a.points.size() == b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
      CHECK(a.points[i][0] == doctest::Approx(b.points[i][0]).epsilon(1e-15));
      CHECK(a.weights[i] == doctest::Approx(b.weights[i]).epsilon(1e-13));
    }
  }
  // The mean of a smooth function on one piece: K15 is exact to degree 22.
  PwOptions one{"uniform:0.2:1", 1, QuadratureRule::kAdaptive, 2};
  const Quadrature q = MakeQuadrature(one);
  double mean = 0.0;
  for (std::size_t i = 0; i < q.points.size(); ++i) mean += q.weights[i] * std::pow(q.points[i][0], 20);
  CHECK(mean == doctest::Approx((1.0 - std::pow(0.2, 21)) / 21 / 0.8).epsilon(1e-13));
  for (const auto& [spec, needle] : std::vector<std::pair<std::string, std::string>>{
           {"points:0.3,0.7", "--pw-rule adaptive: places nodes on uniform:, beta: and normal: intervals"},
           {"uniform:0.2:1+points:0.5", "--pw-rule adaptive: places nodes"},
           {"uniform:0.5:1;exclude=0.75", "--pw-rule adaptive: cannot take a ;exclude= modifier"}}) {
    PwOptions bad{spec, 1, QuadratureRule::kAdaptive, 2};
    INFO(spec);
    CHECK_THROWS_WITH_AS(MakeQuadrature(bad), doctest::Contains(needle.c_str()), InputError);
    CHECK_THROWS_WITH_AS(AdaptiveIntervalTerms(bad), doctest::Contains(needle.c_str()), InputError);
  }
  PwOptions bad_pieces{"uniform:0.2:1", 1, QuadratureRule::kAdaptive, 2};
  for (const std::vector<std::vector<double>>& pieces : std::vector<std::vector<std::vector<double>>>{
           {{0.2, 0.5}}, {{0.2, 0.6, 0.6, 1.0}}, {{0.2}}, {{0.2, 1.0}, {0.2, 1.0}}}) {
    bad_pieces.pieces = pieces;
    CHECK_THROWS_WITH_AS(MakeQuadrature(bad_pieces), doctest::Contains("adaptive rule has pieces"),
                         InputError);
  }
  PwOptions many{"uniform:0.2:1", kMaxHighOrderPoints + 1, QuadratureRule::kAdaptive, 2};
  CHECK_THROWS_WITH_AS(MakeQuadrature(many), doctest::Contains("--pw-points"), InputError);
  CHECK(ParseQuadratureRule("adaptive") == QuadratureRule::kAdaptive);
  CHECK(ToString(QuadratureRule::kAdaptive) == "adaptive");
}
