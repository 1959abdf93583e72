// The Taylor-remainder test (autodiff/finite_difference.h) near a steep but smooth feature
// of f: a correct gradient is never called first order, and a slightly wrong one at a
// smooth point always is.
#include <doctest/doctest.h>

#include <cmath>

#include "autodiff/finite_difference.h"

using namespace rdfl;

TEST_CASE("Taylor test: a correct gradient next to a steep feature is not called wrong") {
  // f = 2000 + 1e-3 tanh((x − x0)/width), θ a few widths from x0 (the toy's J near its
  // policy switch at c = 3.5 with spacing 1, in the gradcheck sweep: J ≈ 2048, a step of
  // 0.01 wide). The remainders of the steps narrower than the feature are below the round-off
  // floor of f (1e5 ε |f|); those of the wider ones are the change of f itself, not a Taylor
  // remainder, and shrink like h (ratio 2). Before the Taylor-regime rule the test judged
  // them and failed the correct gradient.
  int judged = 0, inconclusive = 0;
  for (double width : {1e-1, 1e-2, 1e-3, 1e-4})
    for (double distance : {1.0, 3.0, 10.0, 20.0})
      for (double side : {-1.0, 1.0}) {
        const double x0 = 0.3, x = x0 + side * distance * width;
        const ScalarFunction f = [&](const Eigen::VectorXd& v) {
          return 2000.0 + 1e-3 * std::tanh((v[0] - x0) / width);
        };
        const double sech = 1.0 / std::cosh((x - x0) / width);
        const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, x);
        const Eigen::VectorXd grad = Eigen::VectorXd::Constant(1, 1e-3 * sech * sech / width);
        const Eigen::VectorXd d = Eigen::VectorXd::Ones(1);
        const TaylorTest t = TaylorRemainderTest(f, theta, grad, d, 0.2, 20);
        INFO("width ", width, ", distance ", distance, " widths, side ", side, ": ", t.verdict);
        CHECK((t.passed || !t.conclusive));
        ++(t.conclusive ? judged : inconclusive);
      }
  MESSAGE(judged, " judged, ", inconclusive, " inconclusive of 32");
}

TEST_CASE("Taylor test: a gradient 1% wrong at a smooth point fails, conclusively") {
  for (double x : {-2.0, -0.5, 0.1, 0.7, 1.9})
    for (double sign : {-1.0, 1.0}) {
      const ScalarFunction f = [](const Eigen::VectorXd& v) { return std::sin(v[0]) + 0.3 * v[0] * v[0]; };
      const double slope = std::cos(x) + 0.6 * x;
      const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, x);
      const Eigen::VectorXd d = Eigen::VectorXd::Ones(1);
      const TaylorTest right = TaylorRemainderTest(f, theta, Eigen::VectorXd::Constant(1, slope), d, 0.2, 20);
      const TaylorTest wrong = TaylorRemainderTest(
          f, theta, Eigen::VectorXd::Constant(1, slope * (1.0 + sign * 0.01)), d, 0.2, 20);
      INFO("x ", x, ": ", right.verdict, " / ", wrong.verdict);
      CHECK(right.passed);
      CHECK_FALSE(wrong.passed);
      CHECK(wrong.conclusive);
    }
}
