// The worst-case regret search (experiments/method/worst_regret.h) on planted regret
// functions whose maximum lies between the points of its own grid or samples: the search
// must find it, the grid alone must not.
#include "experiments/method/worst_regret.h"

#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"

using namespace rdfl;

namespace {

Eigen::VectorXd V2(double a, double b) { return (Eigen::VectorXd(2) << a, b).finished(); }
Eigen::VectorXd V3(double a, double b, double c) { return (Eigen::VectorXd(3) << a, b, c).finished(); }

// V*(w) = max(2 w, 1 − w) for K = 2 (entries (2, 0) and (0, 1), kink at 1/3).
double Envelope2(const Preference& w) { return std::max(w.dot(V2(2, 0)), w.dot(V2(0, 1))); }

}  // namespace

TEST_CASE("worst regret, K = 2 greedy: a policy window between two grid points and a switch are located") {
  // A on [0, 0.41): regret 3w − 1 past the kink, largest at its switch; C on [0.41, 0.415)
  // deploys (0, 0), regret V* itself; B from 0.415 on: regret 0 beyond 1/3. The grid
  // (spacing 1/32) has 0.40625 (A) and 0.4375 (B) around both switches.
  const double s1 = 0.41, s2 = 0.415;
  int calls = 0;
  const DeployFunction deploy = [&](const Preference& w) {
    ++calls;
    if (w[0] < s1) return DeployedValue{V2(0, 1), true};
    if (w[0] < s2) return DeployedValue{V2(0, 0), true};
    return DeployedValue{V2(2, 0), true};
  };
  RegretSupport support;
  support.intervals = {{0.0, 1.0}};
  const WorstRegret worst = FindWorstRegret(deploy, Envelope2, support);
  CHECK(worst.method == "segments");
  CHECK_FALSE(worst.budget_reached);
  // sup over C's window [0.41, 0.415) of max(2w, 1 − w) = 2·0.415, at its right end.
  CHECK(worst.regret == doctest::Approx(2 * s2).epsilon(1e-6));
  CHECK(worst.w[0] == doctest::Approx(s2).epsilon(1e-6));
  CHECK(worst.sampled == doctest::Approx(3 * 0.40625 - 1));  // the grid alone sees A at 0.40625
  CHECK(worst.sampled < worst.regret - 0.5);
  CHECK(worst.probes == calls);
  // The profile: three segments meeting at the two switches.
  REQUIRE(worst.segments.size() == 3);
  CHECK(worst.segments[0].hi == doctest::Approx(s1).epsilon(1e-6));
  CHECK(worst.segments[1].hi == doctest::Approx(s2).epsilon(1e-6));
  CHECK(worst.segments[2].hi == 1.0);
}

TEST_CASE("worst regret, K = 2 greedy: A's regret growing to its switch is found at the switch") {
  const double s = 0.4137;
  const DeployFunction deploy = [&](const Preference& w) {
    return w[0] < s ? DeployedValue{V2(0, 1), true} : DeployedValue{V2(2, 0), true};
  };
  RegretSupport support;
  support.intervals = {{0.2, 0.9}};
  const WorstRegret worst = FindWorstRegret(deploy, Envelope2, support);
  CHECK(worst.regret == doctest::Approx(3 * s - 1).epsilon(1e-6));
  CHECK(worst.sampled < worst.regret - 1e-3);
}

TEST_CASE("worst regret, K = 2 soft: a narrow smooth peak between grid points is climbed") {
  const double w0 = 0.42, width = 0.004;
  const auto bump = [&](double w) { return 0.5 * std::exp(-std::pow((w - w0) / width, 2)); };
  // V* = 1 everywhere; the deployed policy loses bump(w) at w (no identity: soft).
  const SurfaceFunction flat = [](const Preference&) { return 1.0; };
  const DeployFunction deploy = [&](const Preference& w) {
    return DeployedValue{V2(1 - bump(w[0]), 1 - bump(w[0])), false};
  };
  RegretSupport support;
  support.intervals = {{0.0, 1.0}};
  const WorstRegret worst = FindWorstRegret(deploy, flat, support);
  CHECK(worst.method == "grid+golden-section");
  CHECK(worst.sampled < 1e-4);
  CHECK(worst.regret == doctest::Approx(0.5).epsilon(1e-6));
  CHECK(worst.w[0] == doctest::Approx(w0).epsilon(1e-4));
}

TEST_CASE("worst regret, K = 3 greedy: the switch where A's regret peaks is found between samples") {
  // V* = max(2 w0, w1 + w2); A (0, 1, 1) below w0 = 0.45 has regret max(3 w0 − 1, 0), B
  // (2, 0, 0) above it none past w0 = 1/3: the supremum 0.35 is on the line w0 = 0.45.
  const SurfaceFunction surface = [](const Preference& w) {
    return std::max(w.dot(V3(2, 0, 0)), w.dot(V3(0, 1, 1)));
  };
  const DeployFunction deploy = [](const Preference& w) {
    return w[0] < 0.45 ? DeployedValue{V3(0, 1, 1), true} : DeployedValue{V3(2, 0, 0), true};
  };
  RegretSupport support;
  support.bases = 3;
  support.alpha = {1, 1, 1};
  support.points = {V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1)};
  WorstRegretOptions options;
  options.max_probes = 2000;  // the bisections and compass runs to their ends (default: 400)
  const WorstRegret worst = FindWorstRegret(deploy, surface, support, options);
  CHECK(worst.method == "samples+bisection+compass");
  CHECK_FALSE(worst.budget_reached);
  CHECK(worst.regret == doctest::Approx(0.35).epsilon(1e-5));
  CHECK(worst.sampled < worst.regret - 1e-4);
}

TEST_CASE("worst regret, K = 3 soft: compass search climbs a smooth peak the samples straddle") {
  const Preference w0 = V3(0.2, 0.3, 0.5);
  const SurfaceFunction flat = [](const Preference&) { return 1.0; };
  const DeployFunction deploy = [&](const Preference& w) {
    const double loss = 0.5 * std::exp(-(w - w0).squaredNorm() / (2 * 0.05 * 0.05));
    return DeployedValue{V3(1 - loss, 1 - loss, 1 - loss), false};
  };
  RegretSupport support;
  support.bases = 3;
  support.alpha = {1, 1, 1};
  const WorstRegret worst = FindWorstRegret(deploy, flat, support);
  CHECK(worst.sampled < 0.49);
  CHECK(worst.regret == doctest::Approx(0.5).epsilon(1e-5));
  CHECK((worst.w - w0).cwiseAbs().maxCoeff() < 1e-3);
}

TEST_CASE("worst regret: a discrete support is its points, and bad options name the field") {
  const DeployFunction deploy = [](const Preference&) { return DeployedValue{V2(0, 1), true}; };
  RegretSupport support;
  support.points = {PreferenceFromScalar(0.2), PreferenceFromScalar(0.7)};
  const WorstRegret worst = FindWorstRegret(deploy, Envelope2, support);
  CHECK(worst.method == "points");
  CHECK(worst.probes == 2);
  CHECK(worst.regret == doctest::Approx(3 * 0.7 - 1));
  WorstRegretOptions bad;
  bad.grid = 1;
  CHECK_THROWS_WITH_AS(FindWorstRegret(deploy, Envelope2, support, bad), doctest::Contains("grid"),
                       InputError);
}
