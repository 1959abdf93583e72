#include "autodiff/finite_difference.h"

#include <cmath>
#include <limits>
#include <vector>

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

void DerivativeOptions::Validate() const {
  if (!(fixed_step >= 0.0) || !std::isfinite(fixed_step))
    throw InputError(Cat("DerivativeOptions.fixed_step: must be 0 (automatic) or a finite step > 0 (got ",
                         fixed_step, ")"));
  if (!(initial_step > 0.0) || !std::isfinite(initial_step))
    throw InputError(Cat("DerivativeOptions.initial_step: must be finite and > 0 (got ", initial_step, ")"));
  if (!(shrink > 1.0) || !std::isfinite(shrink))
    throw InputError(Cat("DerivativeOptions.shrink: must be finite and > 1 (got ", shrink, ")"));
  if (max_rounds < 2 || max_rounds > 30)
    throw InputError(Cat("DerivativeOptions.max_rounds: must be in [2, 30] (got ", max_rounds, ")"));
  if (!(target_error >= 0.0)) throw InputError("DerivativeOptions.target_error: must be >= 0");
  if (!(noise >= 0.0) || !std::isfinite(noise))
    throw InputError("DerivativeOptions.noise: must be finite and >= 0");
}

namespace {

// A central difference's noise is at most 2·noise / 2h; each Ridders level combines two
// of them with weights (f, −1)/(f − 1), f = shrink^{2k}, which multiplies the noise of
// the finer one by at most ~1.7 for shrink 2 (1.5, 1.65, 1.69, ...). 2 covers every level.
constexpr double kNoiseAmplification = 2.0;

DerivativeEstimate FixedStep(const std::function<double(double)>& g, double max_step,
                             const DerivativeOptions& o) {
  DerivativeEstimate e;
  const double h = std::min(o.fixed_step, max_step);
  auto central = [&](double step) {
    e.evaluations += 2;
    return (g(step) - g(-step)) / (2.0 * step);
  };
  e.value = central(h);
  e.step = h;
  // D(h) = g'(0) + c h² + ...: D(2h) − D(h) ≈ 3c h², D(h) − D(h/2) ≈ (3/4) c h².
  e.truncation_error = 2.0 * h <= max_step ? std::abs(central(2.0 * h) - e.value) / 3.0
                                           : 4.0 * std::abs(e.value - central(0.5 * h)) / 3.0;
  e.error = e.truncation_error + o.noise / h;
  return e;
}

// Ridders' method (Numerical Recipes' dfridr, Ceres' EvaluateRiddersJacobianColumn): a
// tableau of difference quotients at steps h, h/s, h/s², ... extrapolated to h → 0; the
// error of each entry is estimated from its two neighbours, and the best entry is kept.
// `side` 0 is the central difference (error series in h², h⁴, ...); +1 / −1 the forward /
// backward one (h, h², ...), for a kink on the other side within the steps.
DerivativeEstimate Ridders(const std::function<double(double)>& g, double max_step,
                           const DerivativeOptions& o, int side, double g0) {
  DerivativeEstimate e;
  const int n = o.max_rounds;
  std::vector<std::vector<double>> a(n, std::vector<double>(n, 0.0));
  double h = std::min(o.initial_step, max_step);
  auto quotient = [&](double step) {
    if (side == 0) {
      e.evaluations += 2;
      return (g(step) - g(-step)) / (2.0 * step);
    }
    e.evaluations += 1;
    return (g(side * step) - g0) / (side * step);
  };
  // The noise of one quotient: 2·noise/2h central, 2·noise/h one-sided.
  const double noise_factor = side == 0 ? kNoiseAmplification : 2.0 * kNoiseAmplification;
  const double base = side == 0 ? o.shrink * o.shrink : o.shrink;
  a[0][0] = quotient(h);
  e.value = a[0][0];
  e.step = h;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < n; ++i) {
    h /= o.shrink;
    a[0][i] = quotient(h);
    double factor = base;
    for (int j = 1; j <= i; ++j) {
      a[j][i] = (a[j - 1][i] * factor - a[j - 1][i - 1]) / (factor - 1.0);
      factor *= base;
      const double candidate = std::max(std::abs(a[j][i] - a[j - 1][i]), std::abs(a[j][i] - a[j - 1][i - 1]));
      // The truncation estimate plus the noise this entry carries: without the second
      // term a tableau of pure noise at tiny steps could look converged.
      const double total = candidate + noise_factor * o.noise / h;
      if (total <= best) {
        best = total;
        e.value = a[j][i];
        e.step = h;
        e.truncation_error = candidate;
      }
    }
    // Higher order is worse by a significant factor: noise has taken over; stop. Only
    // once an entry is accurate to 1e-6: before that the first steps may be wider than a
    // steep feature of g (a policy switch), and only smaller steps can resolve it.
    if (std::abs(a[i][i] - a[i - 1][i - 1]) >= 2.0 * best && best <= 1e-6 * std::abs(e.value)) break;
    if (best <= o.target_error) break;
  }
  e.error = best;
  return e;
}

}  // namespace

DerivativeEstimate DifferentiateAlongLine(const std::function<double(double)>& g, double max_step,
                                          const DerivativeOptions& options) {
  options.Validate();
  if (!(max_step > 0.0))
    throw InputError("finite differences: theta sits on a bound along this direction; move it inside");
  if (options.fixed_step > 0.0) return FixedStep(g, max_step, options);
  DerivativeEstimate best = Ridders(g, max_step, options, 0, 0.0);
  if (best.error <= options.target_error) return best;
  // Not resolved: a kink (piecewise-linear interpolation in θ, a bound of the model's
  // validity) may lie within the steps on one side. One-sided extrapolations see only
  // their side; keep whichever estimate is most accurate.
  const double g0 = g(0.0);
  int evaluations = best.evaluations + 1;
  for (int side : {+1, -1}) {
    const DerivativeEstimate one = Ridders(g, max_step, options, side, g0);
    evaluations += one.evaluations;
    if (one.error < best.error) best = one;
  }
  best.evaluations = evaluations;
  return best;
}

DerivativeEstimate DifferentiateOneSided(const std::function<double(double)>& g, double max_step,
                                         const DerivativeOptions& options, int side) {
  options.Validate();
  if (side != 1 && side != -1) throw InputError("DifferentiateOneSided: side must be +1 or -1");
  if (!(max_step > 0.0))
    throw InputError("finite differences: theta sits on a bound along this direction; move it inside");
  const double g0 = g(0.0);
  DerivativeEstimate e = Ridders(g, max_step, options, side, g0);
  ++e.evaluations;
  return e;
}

TaylorTest TaylorRemainderTest(const ScalarFunction& f, const Eigen::VectorXd& theta,
                               const Eigen::VectorXd& grad, const Eigen::VectorXd& direction,
                               double first_step, int halvings) {
  TaylorTest t;
  const double f0 = f(theta);
  const double slope = grad.dot(direction);
  // Below this a remainder is round-off in f rather than curvature; above it the
  // remainders are accurate to ~1e-5 relative, so their ratios can be trusted.
  const double noise = 1e5 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(f0));
  double h = first_step;
  // Whether step k is inside the Taylor regime: the linear term h ∇f·d explains at least
  // half of the change f(θ + h d) − f(θ). Beyond it (a step much wider than a steep but
  // smooth feature of f, e.g. the toy's policy switching over 0.01 of c) the remainder is
  // the change itself, ~h·|slope|, and its ratios are 2 for a correct gradient.
  std::vector<char> in_regime;
  for (int k = 0; k <= halvings; ++k, h *= 0.5) {
    const double change = f(theta + h * direction) - f0;
    t.steps.push_back(h);
    t.remainders.push_back(std::abs(change - h * slope));
    in_regime.push_back(t.remainders.back() <= 0.5 * std::abs(change));
  }
  // The asymptotic regime is at the smallest steps: judge the last two ratios whose
  // remainders are both above the noise floor and inside the Taylor regime. A wrong
  // gradient (an error below half the slope along d: a larger one is the finite
  // differences' to catch) leaves a term linear in h there (ratio 2), however
  // second-order the larger steps looked.
  std::vector<double> measured;
  int above_noise = 0;
  for (std::size_t k = 0; k + 1 < t.remainders.size(); ++k) {
    const double r0 = t.remainders[k], r1 = t.remainders[k + 1];
    t.ratios.push_back(r1 > 0 ? r0 / r1 : std::numeric_limits<double>::infinity());
    if (r0 > noise && r1 > noise) {
      ++above_noise;
      if (in_regime[k] && in_regime[k + 1]) measured.push_back(r0 / r1);
    }
  }
  if (above_noise == 0) {
    t.passed = true;
    t.verdict =
        "remainders at round-off level for every step: f is linear along d and the gradient matches it";
  } else if (measured.size() < 2) {
    t.passed = false;
    t.conclusive = false;
    t.verdict =
        "inconclusive: fewer than two steps had a remainder above round-off and inside the Taylor regime "
        "(|remainder| at most half the change of f; choose another first step)";
  } else {
    // A wrong gradient leaves r(h) ≈ h·|error·d|: each ratio in the tail → 2, so two
    // halvings shrink r by 4. A correct one shrinks it by 16 (more where d'Hd happens to
    // vanish), even at a step where the h² and h³ terms cancel and one ratio is large
    // and the next small. Judge the shrink over the last two halvings above round-off:
    // more than 9 (a mean ratio above 3) is second order.
    const double a = measured[measured.size() - 2], b = measured.back();
    t.passed = a * b > 9.0;
    t.verdict = t.passed ? Cat("second order: the last two halvings above round-off shrank the remainder by ",
                               a, "x and ", b, "x (expect 4 each, 16 together)")
                         : Cat("the last two halvings above round-off shrank the remainder by ", a, "x and ",
                               b, "x (", a * b,
                               "x together, not > 9x): a first-order remainder, the gradient is "
                               "wrong or f is not smooth at this theta");
  }
  return t;
}

double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor) {
  const double scale = std::max({a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff(), floor});
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace rdfl
