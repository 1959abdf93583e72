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

Eigen::VectorXd DirectionalDifferences(const ScalarFunction& f, const Eigen::VectorXd& theta,
                                       const Eigen::MatrixXd& directions, const Eigen::VectorXd& lower,
                                       const Eigen::VectorXd& upper) {
  const double cbrt_eps = std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::VectorXd out(directions.cols());
  for (Eigen::Index c = 0; c < directions.cols(); ++c) {
    const Eigen::VectorXd d = directions.col(c);
    double h = cbrt_eps * std::max(1.0, theta.cwiseAbs().maxCoeff()) / d.cwiseAbs().maxCoeff();
    for (Eigen::Index j = 0; j < d.size(); ++j) {
      if (d[j] == 0.0) continue;
      h = std::min(h, std::min(upper[j] - theta[j], theta[j] - lower[j]) / std::abs(d[j]));
    }
    if (!(h > 0.0)) throw InputError("finite differences: theta sits on a bound; move it inside");
    out[c] = (f(theta + h * d) - f(theta - h * d)) / (2.0 * h);
  }
  return out;
}

TaylorTest TaylorRemainderTest(const ScalarFunction& f, const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                               const Eigen::VectorXd& direction, double first_step, int halvings) {
  TaylorTest t;
  const double f0 = f(theta);
  const double slope = grad.dot(direction);
  // Below this a remainder is round-off in f rather than curvature; above it the
  // remainders are accurate to ~1e-5 relative, so their ratios can be trusted.
  const double noise = 1e5 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(f0));
  double h = first_step;
  for (int k = 0; k <= halvings; ++k, h *= 0.5) {
    t.steps.push_back(h);
    t.remainders.push_back(std::abs(f(theta + h * direction) - f0 - h * slope));
  }
  // The asymptotic regime is at the smallest steps: judge the last two ratios whose
  // remainders are both above the noise floor. A wrong gradient leaves a term linear in
  // h there (ratio 2), however second-order the larger steps looked.
  std::vector<double> measured;
  for (std::size_t k = 0; k + 1 < t.remainders.size(); ++k) {
    const double r0 = t.remainders[k], r1 = t.remainders[k + 1];
    t.ratios.push_back(r1 > 0 ? r0 / r1 : std::numeric_limits<double>::infinity());
    if (r0 > noise && r1 > noise) measured.push_back(r0 / r1);
  }
  if (measured.empty()) {
    t.passed = true;
    t.verdict = "remainders at round-off level for every step: f is linear along d and the gradient matches it";
  } else if (measured.size() < 2) {
    t.passed = false;
    t.verdict = "inconclusive: only one step had a remainder above round-off (choose a larger first step)";
  } else {
    const double a = measured[measured.size() - 2], b = measured.back();
    t.passed = a > 3.0 && a < 5.0 && b > 3.0 && b < 5.0;
    t.verdict = t.passed ? Cat("second order: the last two halvings above round-off shrank the remainder by ", a,
                               "x and ", b, "x (expect 4)")
                         : Cat("the last two halvings above round-off shrank the remainder by ", a, "x and ", b,
                               "x, not ~4x: the gradient is wrong or f is not smooth at this theta");
  }
  return t;
}

double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor) {
  const double scale = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), floor});
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace rdfl
