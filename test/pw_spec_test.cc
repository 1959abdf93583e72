#include <doctest/doctest.h>

#include <numeric>

#include "core/pw_spec.h"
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
  bad("beta:2:2", "unknown family 'beta'");
  bad("points:0.5@0", "must be > 0");
  bad("points:0.5@-1", "must be > 0");
  bad("points:1.2", "outside [0, 1]");
  bad("points:", "at least one point");
  bad("", "empty spec");
  CHECK(test::MessageOf<InputError>([] { Q("uniform:a:1"); }).find("--pw uniform LO") != std::string::npos);
  CHECK(test::MessageOf<InputError>([] { Q("uniform:0:1", 0); }).find("--pw-points") != std::string::npos);
  CHECK(test::MessageOf<InputError>([] { ParseQuadratureRule("simpson"); }).find("mean, trapezoid") !=
        std::string::npos);
}
