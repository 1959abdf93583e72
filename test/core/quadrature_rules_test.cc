// core/quadrature_rules.h and the P(w) rules built on it (core/pw_spec.h): exactness on
// the polynomial degrees each rule promises, Beta densities integrated exactly by
// Gauss–Jacobi, and convergence of the new rules on smooth integrands.
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"
#include "core/pw_spec.h"
#include "core/quadrature_rules.h"
#include "test/test_util.h"

#include <nlohmann/json.hpp>

namespace {

using namespace rdfl;

// ∫_{-1}^{1} x^d (1 − x)^α (1 + x)^β dx by a 200-point Gauss–Legendre rule on the
// polynomial part where α, β are integers (the integrand is then a polynomial).
double Moment(int d, int alpha, int beta) {
  const RuleOnInterval gl = GaussLegendre(200);
  double s = 0.0;
  for (std::size_t i = 0; i < gl.x.size(); ++i)
    s += gl.w[i] * std::pow(gl.x[i], d) * std::pow(1.0 - gl.x[i], alpha) * std::pow(1.0 + gl.x[i], beta);
  return s;
}

double Apply(const RuleOnInterval& r, int d) {
  double s = 0.0;
  for (std::size_t i = 0; i < r.x.size(); ++i) s += r.w[i] * std::pow(r.x[i], d);
  return s;
}

}  // namespace

TEST_CASE("Gauss-Legendre is exact to degree 2n-1 and Clenshaw-Curtis to degree n-1") {
  for (int n = 1; n <= 30; ++n) {
    const RuleOnInterval g = GaussLegendre(n), c = ClenshawCurtis(n);
    REQUIRE(g.x.size() == static_cast<std::size_t>(n));
    REQUIRE(c.x.size() == static_cast<std::size_t>(n));
    for (std::size_t i = 1; i < g.x.size(); ++i) CHECK(g.x[i] > g.x[i - 1]);
    for (double w : g.w) CHECK(w > 0.0);
    for (double w : c.w) CHECK(w > 0.0);
    if (n > 1) {
      CHECK(c.x.front() == -1.0);
      CHECK(c.x.back() == 1.0);
    }
    for (int d = 0; d <= 2 * n - 1; ++d) {
      INFO("n = " << n << ", degree " << d);
      const double exact = d % 2 ? 0.0 : 2.0 / (d + 1);
      CHECK(Apply(g, d) == doctest::Approx(exact).epsilon(1e-12).scale(1.0));
      if (d <= n - 1) CHECK(Apply(c, d) == doctest::Approx(exact).epsilon(1e-12).scale(1.0));
    }
    // Past its degree the rule has the classical error for x^(2n):
    // ∫ − Q = 2^(2n+1) (n!)^4 / ((2n + 1) ((2n)!)^2), which the rule must match.
    if (n <= 10) {
      const double error = std::exp((2 * n + 1) * std::log(2.0) + 4 * std::lgamma(n + 1.0) -
                                    std::log(2.0 * n + 1) - 2 * std::lgamma(2.0 * n + 1));
      CHECK(2.0 / (2 * n + 1) - Apply(g, 2 * n) == doctest::Approx(error).epsilon(1e-6));
    }
  }
}

TEST_CASE("Gauss-Jacobi integrates polynomial times (1-x)^a (1+x)^b exactly" *
          doctest::test_suite("statistical")) {
  for (int alpha = 0; alpha <= 3; ++alpha)
    for (int beta = 0; beta <= 3; ++beta)
      for (int n = 1; n <= 8; ++n) {
        const RuleOnInterval r = GaussJacobi(n, alpha, beta);
        for (int d = 0; d <= 2 * n - 1; ++d) {
          INFO("alpha " << alpha << " beta " << beta << " n " << n << " degree " << d);
          CHECK(Apply(r, d) == doctest::Approx(Moment(d, alpha, beta)).epsilon(1e-11).scale(1.0));
        }
      }
  CHECK_THROWS_AS(GaussJacobi(0, 0, 0), InputError);
  CHECK_THROWS_AS(GaussJacobi(3, -1, 0), InputError);
  CHECK_THROWS_AS(ClenshawCurtis(0), InputError);
}

TEST_CASE("P(w) with --pw-rule gauss and clenshaw-curtis: the mean of smooth functions converges") {
  // E[f(w)] under each density, by a fine trapezoid, against the new rules at few points.
  const auto mean = [](const Quadrature& q, auto f) {
    double s = 0.0;
    for (std::size_t i = 0; i < q.points.size(); ++i) s += q.weights[i] * f(q.points[i][0]);
    return s;
  };
  const auto f = [](double w) { return std::exp(3.0 * w) * std::sin(5.0 * w); };
  for (const std::string spec : {"uniform:0.2:1", "beta:2:3:0.5:1", "beta:1:1", "normal:0.6:0.2:0:1",
                                 "uniform:0:0.25+uniform:0.75:1"}) {
    PwOptions fine{spec, 20001, QuadratureRule::kTrapezoid, 2};
    const double reference = mean(MakeQuadrature(fine), f);
    for (const QuadratureRule rule : {QuadratureRule::kGauss, QuadratureRule::kClenshawCurtis}) {
      INFO(spec << " " << ToString(rule));
      PwOptions coarse{spec, 12, rule, 2};
      const Quadrature q = MakeQuadrature(coarse);
      double total = 0.0;
      for (double c : q.weights) total += c;
      CHECK(total == doctest::Approx(1.0).epsilon(1e-14));
      // Gauss is exact to degree 23 here, Clenshaw-Curtis to degree 11.
      const double tolerance = rule == QuadratureRule::kGauss ? 1e-7 : 1e-5;
      CHECK(std::abs(mean(q, f) - reference) < tolerance * std::abs(reference) + 1e-9);
      PwOptions trapezoid{spec, 12, QuadratureRule::kTrapezoid, 2};
      // The point of the new rules: far more accurate than the trapezoid at 12 points.
      CHECK(std::abs(mean(q, f) - reference) <
            0.01 * std::abs(mean(MakeQuadrature(trapezoid), f) - reference));
    }
  }
  // Beta with integer exponents is a polynomial density: Gauss-Jacobi's mean of w^3 is exact at 2 points.
  PwOptions beta{"beta:3:2:0.5:1", 2, QuadratureRule::kGauss, 2};
  PwOptions fine{"beta:3:2:0.5:1", 20001, QuadratureRule::kTrapezoid, 2};
  const auto cube = [](double w) { return w * w * w; };
  CHECK(mean(MakeQuadrature(beta), cube) == doctest::Approx(mean(MakeQuadrature(fine), cube)).epsilon(1e-8));
  // The high-order rules refuse more points than they can build (100000 Gauss nodes were
  // a dense 80 GB eigenproblem and exit 4), naming --pw-points; the largest accepted works.
  for (const QuadratureRule rule : {QuadratureRule::kGauss, QuadratureRule::kClenshawCurtis}) {
    PwOptions huge{"uniform:0.5:1", 100000, rule, 2};
    CHECK_THROWS_WITH_AS(MakeQuadrature(huge), doctest::Contains("--pw-points"), InputError);
    PwOptions largest{"uniform:0.5:1", kMaxHighOrderPoints, rule, 2};
    CHECK(MakeQuadrature(largest).points.size() >= static_cast<std::size_t>(kMaxHighOrderPoints) - 2);
  }
  CHECK(ParseQuadratureRule("gauss") == QuadratureRule::kGauss);
  CHECK(ParseQuadratureRule("clenshaw-curtis") == QuadratureRule::kClenshawCurtis);
  CHECK_THROWS_WITH_AS(ParseQuadratureRule("simpson"), doctest::Contains("clenshaw-curtis"), InputError);
}

TEST_CASE("rdfl quadrature prints the error table, and its errors fall with the node count") {
  const rdfl::test::CommandResult r = rdfl::test::RunRdfl(
      "quadrature --domain navigation --pw uniform:0.2:1 --rules gauss,trapezoid --points 2,4,8 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.at("rows").size() == 6);
  const auto& rows = j.at("rows");
  for (const auto& row : rows) CHECK(std::isfinite(row.at("rel_error_gradient").get<double>()));
  // Gauss at 8 points beats Gauss at 2 and the trapezoid at 8 on a smooth J_w.
  CHECK(rows[2].at("rel_error_value").get<double>() < rows[0].at("rel_error_value").get<double>());
  CHECK(rows[2].at("rel_error_value").get<double>() < rows[5].at("rel_error_value").get<double>());
  CHECK(rows[2].at("rel_error_gradient").get<double>() < rows[5].at("rel_error_gradient").get<double>());
  CHECK(!j.value("git_commit", "").empty());
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("quadrature --domain toy --rules simpson"),
                                     "--rules");
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("quadrature --domain toy --points 0"), "--points");
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("quadrature --domain toy --reference-points 3"),
                                     "--reference-points");
}
