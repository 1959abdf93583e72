#include "core/pw_spec.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "test/test_util.h"

using namespace rdfl;

namespace {
Quadrature Q(const std::string& spec, int points = 5, QuadratureRule rule = QuadratureRule::kTrapezoid) {
  return MakeQuadrature({spec, points, rule});
}
double Sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
}  // namespace

TEST_CASE("P(w): uniform interval with the trapezoid rule halves the end weights") {
  const Quadrature q = Q("uniform:0.5:1", 5);
  REQUIRE(q.points.size() == 5);
  CHECK(q.points.front()[0] == doctest::Approx(0.5));
  CHECK(q.points.back()[0] == doctest::Approx(1.0));
  CHECK(q.points[2][0] == doctest::Approx(0.75));
  CHECK(q.points[2][1] == doctest::Approx(0.25));  // K = 2: (w, 1 − w)
  CHECK(Sum(q.weights) == doctest::Approx(1.0));
  CHECK(q.weights[0] == doctest::Approx(0.125));
  CHECK(q.weights[1] == doctest::Approx(0.25));
}

TEST_CASE("P(w): the paper's mean rule weights every point 1/|W| (Eq 10)") {
  const Quadrature q = Q("uniform:0:0.5", 4, QuadratureRule::kMean);
  for (double c : q.weights) CHECK(c == doctest::Approx(0.25));
}

TEST_CASE("P(w): trapezoid weights integrate a linear function exactly") {
  const Quadrature q = Q("uniform:0.2:0.9", 7);
  double integral = 0.0;
  for (std::size_t i = 0; i < q.points.size(); ++i) integral += q.weights[i] * (3.0 * q.points[i][0] + 1.0);
  CHECK(integral == doctest::Approx(3.0 * 0.55 + 1.0));
}

TEST_CASE("P(w): explicit points with weights and unions of terms") {
  const Quadrature q = Q("points:0.1@1,0.9@3");
  REQUIRE(q.points.size() == 2);
  CHECK(q.weights[0] == doctest::Approx(0.25));
  CHECK(q.weights[1] == doctest::Approx(0.75));
  const Quadrature u = Q("uniform:0:0.25+uniform:0.75:1", 3);
  CHECK(u.points.size() == 6);
  CHECK(Sum(u.weights) == doctest::Approx(1.0));
  const Quadrature one = Q("uniform:0.2:0.4", 1);
  REQUIRE(one.points.size() == 1);
  CHECK(one.points[0][0] == doctest::Approx(0.3));
}

TEST_CASE("P(w): invalid specs are one-line errors with the accepted grammar") {
  const auto bad = [](const std::string& spec, const std::string& expected) {
    const std::string msg = test::MessageOf<InputError>([&] { Q(spec); });
    INFO(spec, " -> ", msg);
    CHECK(msg.find(expected) != std::string::npos);
    CHECK(msg.find("accepted:") != std::string::npos);
    CHECK(msg.find('\n') == std::string::npos);
  };
  bad("uniform:0.6:0.4", "empty interval");
  bad("uniform:0.5:0.5", "empty interval");
  bad("uniform:-0.1:0.5", "[0, 1]");
  bad("uniform:0.5:1.5", "[0, 1]");
  bad("uniform:0.5", "two bounds");
  bad("gauss:2:2", "unknown family 'gauss'");
  bad("points:0.5@0", "must be > 0");
  bad("points:0.5@-1", "must be > 0");
  bad("points:1.2", "outside [0, 1]");
  bad("points:", "at least one point");
  bad("", "empty spec");
  CHECK(test::MessageOf<InputError>([] { Q("uniform:a:1"); }).find("uniform LO must be a number") !=
        std::string::npos);
  CHECK(test::MessageOf<InputError>([] { Q("uniform:0:1", 0); }).find("--pw-points") != std::string::npos);
  CHECK(test::MessageOf<InputError>([] { ParseQuadratureRule("simpson"); }).find("mean, trapezoid") !=
        std::string::npos);
}

TEST_CASE("P(w): densities weight the interval's points by the density") {
  const Quadrature beta = MakeQuadrature({"beta:2:2:0:1", 5, QuadratureRule::kTrapezoid});
  // Beta(2,2) ∝ u(1−u) vanishes at the end points, which are dropped; the middle dominates.
  REQUIRE(beta.points.size() == 3);
  CHECK(beta.weights[1] > beta.weights[0]);
  CHECK(beta.weights[0] == doctest::Approx(beta.weights[2]));
  CHECK(Sum(beta.weights) == doctest::Approx(1.0));
  const Quadrature normal = MakeQuadrature({"normal:0.9:0.05:0.5:1", 6, QuadratureRule::kMean});
  const auto best = std::max_element(normal.weights.begin(), normal.weights.end()) - normal.weights.begin();
  CHECK(normal.points[best][0] == doctest::Approx(0.9));
}

TEST_CASE("P(w): exclude the training preference or listed points") {
  const Preference w_train = PreferenceFromScalar(0.75);
  const Quadrature q =
      MakeQuadrature({"uniform:0.5:1;exclude=train", 5, QuadratureRule::kTrapezoid}, &w_train);
  CHECK(q.points.size() == 4);
  for (const auto& w : q.points) CHECK(std::abs(w[0] - 0.75) > 1e-6);
  CHECK(Sum(q.weights) == doctest::Approx(1.0));
  CHECK(MakeQuadrature({"uniform:0.5:1;exclude=0.5,1", 5, QuadratureRule::kTrapezoid}).points.size() == 3);
  CHECK(test::MessageOf<InputError>([] {
          MakeQuadrature({"uniform:0.5:1;exclude=train", 5});
        }).find("needs a training preference") != std::string::npos);
  CHECK(test::MessageOf<InputError>([] {
          MakeQuadrature({"points:0.3;exclude=0.3", 5});
        }).find("no preference points") != std::string::npos);
  // A preference that is not a node would exclude nothing: refused, for train and listed points alike,
  // under every rule (Gauss nodes never hold the end points).
  CHECK(test::MessageOf<InputError>([&] {
          MakeQuadrature({"uniform:0.5:1;exclude=train", 6, QuadratureRule::kTrapezoid}, &w_train);
        }).find("is not a point of W") != std::string::npos);
  CHECK(test::MessageOf<InputError>([] {
          MakeQuadrature({"uniform:0.5:1;exclude=0.52", 11, QuadratureRule::kTrapezoid});
        }).find("nothing would be excluded") != std::string::npos);
  CHECK_THROWS_AS(MakeQuadrature({"uniform:0.5:1;exclude=0.5", 3, QuadratureRule::kGauss}), InputError);
  CHECK(MakeQuadrature({"uniform:0.5:1;exclude=train", 3, QuadratureRule::kClenshawCurtis}, &w_train)
            .points.size() == 2);
  CHECK(test::MessageOf<InputError>([] {
          MakeQuadrature({"uniform:0.5:1;drop=train", 5});
        }).find("unknown modifier") != std::string::npos);
}

TEST_CASE("P(w): preferences on the simplex for K > 2 bases") {
  PwOptions o{"simplex:4", 5, QuadratureRule::kTrapezoid, 3};
  const Quadrature lattice = MakeQuadrature(o);
  CHECK(lattice.points.size() == 15);  // C(4 + 2, 2)
  for (const auto& w : lattice.points) {
    CHECK(w.size() == 3);
    CHECK(w.sum() == doctest::Approx(1.0));
  }
  o.spec = "dirichlet:2/2/2:4";
  const Quadrature dir = MakeQuadrature(o);
  CHECK(dir.points.size() == 3);  // only interior lattice points have positive density
  o.spec = "uniform:0:1";
  CHECK(test::MessageOf<InputError>([&] { MakeQuadrature(o); }).find("K = 2") != std::string::npos);
  o.spec = "dirichlet:2/2:4";
  CHECK(test::MessageOf<InputError>([&] { MakeQuadrature(o); }).find("K = 3 concentrations") !=
        std::string::npos);
  o.spec = "simplex:0";
  CHECK(test::MessageOf<InputError>([&] { MakeQuadrature(o); }).find("integer in [1, 1000]") !=
        std::string::npos);
  CHECK(MakeQuadrature({"simplex:4", 5}).points.size() == 5);  // K = 2: w = 0, 0.25, …, 1
}

TEST_CASE("P(w): invalid density and lattice specs") {
  for (const auto& [spec, needle] :
       std::vector<std::pair<std::string, std::string>>{{"beta:0.5:2", "A, B >= 1"},
                                                        {"beta:2", "beta takes"},
                                                        {"normal:0.5:0:0:1", "SIGMA > 0"},
                                                        {"normal:0.5:0.1", "normal takes"},
                                                        {"normal:0.5:0.1:0.8:0.2", "empty interval"},
                                                        {"simplex:2.5", "integer"}}) {
    const std::string msg = test::MessageOf<InputError>([&] { MakeQuadrature({spec, 5}); });
    INFO(spec, " -> ", msg);
    CHECK(msg.find(needle) != std::string::npos);
  }
}

TEST_CASE("P(w): a density that underflows, is NaN or overflows is refused or exact, never NaN weights") {
  // σ² = 1e-600 underflowed to 0 and 0/0 made the weight at w = μ NaN (J_avg = -nan, exit 0):
  // now the density is exp(-((w − μ)/σ)²/2), exactly 1 at μ and 0 elsewhere.
  for (const char* spec : {"normal:0.5:1e-300:0:1", "normal:0.5:1e-160:0:1", "normal:0.5:1e-3:0:1"}) {
    const Quadrature q = Q(spec, 11);
    INFO(spec);
    REQUIRE(q.points.size() == 1);
    CHECK(q.points[0][0] == doctest::Approx(0.5));
    CHECK(q.weights[0] == 1.0);
  }
  auto message = [](const std::string& spec) { return test::MessageOf<InputError>([&] { Q(spec, 11); }); };
  // Zero density at every point, masses whose sum overflows, a weight lost against the total.
  CHECK(
      message("normal:0.55:1e-300:0:1").find("--pw 'normal:0.55:1e-300:0:1': no preference points remain") ==
      0);
  CHECK(message("points:0.1@1e308,0.9@1e308").find("the density cannot be normalised") != std::string::npos);
  CHECK(message("points:0.1@1e300,0.9@1e-300").find("the density cannot be normalised") != std::string::npos);
  // Every accepted spec gives finite positive weights summing to 1 (the fuzzer's invariant).
  for (const char* spec :
       {"normal:0.3:1e-2:0:1", "beta:200:1", "points:0.2@1e200,0.4@1e200", "dirichlet:1/1:3"}) {
    const Quadrature q = MakeQuadrature({spec, 11, QuadratureRule::kTrapezoid, spec[0] == 'd' ? 2 : 2});
    INFO(spec);
    for (double c : q.weights) CHECK((std::isfinite(c) && c > 0.0));
    CHECK(Sum(q.weights) == doctest::Approx(1.0));
  }
}
