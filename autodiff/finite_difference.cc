#include "autodiff/finite_difference.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace rdfl {

Eigen::VectorXd CentralDifferences(const ScalarFunction& f, const Eigen::VectorXd& theta,
                                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::VectorXd grad(theta.size());
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    double h = cbrt_eps * std::max(1.0, std::abs(theta[j]));
    h = std::min({h, upper[j] - theta[j], theta[j] - lower[j]});
    if (!(h > 0.0)) throw InputError(Cat("finite differences: theta", j, " sits on a bound; move it inside"));
    Eigen::VectorXd plus = theta, minus = theta;
    plus[j] += h;
    minus[j] -= h;
    grad[j] = (f(plus) - f(minus)) / (plus[j] - minus[j]);
  }
  return grad;
}

TaylorTest TaylorRemainderTest(const ScalarFunction& f, const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                               const Eigen::VectorXd& direction, double first_step, int halvings) {
  TaylorTest t;
  const double f0 = f(theta);
  const double slope = grad.dot(direction);
  // Below this a remainder is round-off in f, not curvature.
  const double noise = 1e3 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(f0));
  double h = first_step;
  for (int k = 0; k <= halvings; ++k, h *= 0.5) {
    t.steps.push_back(h);
    t.remainders.push_back(std::abs(f(theta + h * direction) - f0 - h * slope));
  }
  int good_run = 0, best_run = 0, measured = 0;
  for (std::size_t k = 0; k + 1 < t.remainders.size(); ++k) {
    const double r0 = t.remainders[k], r1 = t.remainders[k + 1];
    t.ratios.push_back(r1 > 0 ? r0 / r1 : std::numeric_limits<double>::infinity());
    if (r1 <= noise) {
      good_run = 0;
      continue;
    }
    ++measured;
    const double ratio = r0 / r1;
    good_run = (ratio > 3.0 && ratio < 5.0) ? good_run + 1 : 0;
    best_run = std::max(best_run, good_run);
  }
  if (measured == 0) {
    // Every remainder is round-off: the linear model ∇f·d is exact to machine precision.
    t.passed = true;
    t.verdict = "remainders at round-off level for every step: f is linear along d and ∇f·d matches it";
  } else if (best_run >= 2) {
    t.passed = true;
    t.verdict = Cat("second order: ", best_run, " consecutive halvings shrank the remainder by 3..5x");
  } else {
    t.passed = false;
    t.verdict = "the remainder never shrank as h^2 (ratio ~4) over two consecutive halvings: the gradient is "
                "wrong, or f is not smooth at this theta";
  }
  return t;
}

double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor) {
  const double scale = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), floor});
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace rdfl
