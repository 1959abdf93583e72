#pragma once
// Numerical differentiation for checking gradients (Drake's
// compute_numerical_gradient.h, Ceres' GradientChecker and its Ridders' extrapolation in
// internal/ceres/numeric_diff.h), each estimate with an estimate of its own error.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace rdfl {

using ScalarFunction = std::function<double(const Eigen::VectorXd&)>;

// Central differences with step h_j = ε^{1/3} · max(1, |θ_j|), shrunk when θ ± h would
// leave [lower, upper].
Eigen::VectorXd CentralDifferences(const ScalarFunction& f, const Eigen::VectorXd& theta,
                                   const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

// Central differences along each column d of `directions`: (f(θ + h d) − f(θ − h d)) / 2h
// with h = ε^{1/3} · max(1, ‖θ‖∞) / ‖d‖∞, shrunk to keep θ ± h d inside the bounds.
Eigen::VectorXd DirectionalDifferences(const ScalarFunction& f, const Eigen::VectorXd& theta,
                                       const Eigen::MatrixXd& directions, const Eigen::VectorXd& lower,
                                       const Eigen::VectorXd& upper);

// The derivative g'(0) of a function of one variable, t ↦ f(θ + t·d), with an estimate
// of its absolute error, so that a checker can tell an analytic gradient that is wrong
// from a finite difference that is not accurate enough to judge it.
struct DerivativeEstimate {
  double value = 0.0;
  // Estimated absolute error of `value`: the extrapolation's (or Richardson's) own error
  // estimate plus the amplified noise of g, noise_amplification · noise / step.
  double error = 0.0;
  double truncation_error = 0.0;  // the first part alone
  double step = 0.0;              // the step of the accepted estimate
  int evaluations = 0;
};

struct DerivativeOptions {
  // 0: Ridders' extrapolation of central differences from `initial_step`, the step
  // divided by `shrink` each round (Ceres: 10 rounds, factor 2; here 14), stopping when
  // the error estimate grows by 2x (once below 1e-6 relative) or falls below `target_error`; if it ends above
  // `target_error`, forward and backward extrapolations are tried too (a kink on one
  // side) and the estimate with the smallest error is returned. > 0: one central
  // difference with this step; its truncation error is estimated by Richardson from the
  // difference at twice (or, without room, half) the step.
  double fixed_step = 0.0;
  double initial_step = 1e-2;
  double shrink = 2.0;
  int max_rounds = 14;        // smallest step initial_step / 2^13
  double target_error = 0.0;  // absolute; 0 runs until the estimate stops improving
  double noise = 0.0;         // absolute noise of one evaluation of g (measured by the caller)
  // Throws InputError naming the field.
  void Validate() const;
};

// `max_step` is the largest |t| at which g may be evaluated (the distance to the bounds
// along d); the steps used never exceed it. Throws InputError if max_step is not > 0.
DerivativeEstimate DifferentiateAlongLine(const std::function<double(double)>& g, double max_step,
                                          const DerivativeOptions& options);

// One side's derivative, g'(0+) (side +1) or g'(0−) (side −1), by Ridders' extrapolation of
// one-sided quotients (g(±h) − g(0)) / ±h. Where g has a kink at 0 the central estimate is
// the mean of the two sides, which is neither; these tell the sides apart.
DerivativeEstimate DifferentiateOneSided(const std::function<double(double)>& g, double max_step,
                                         const DerivativeOptions& options, int side);

// Taylor-remainder test: r(h) = |f(θ + h d) − f(θ) − h ∇f·d| must shrink as h² when h
// halves (ratio 4) for a correct gradient; a wrong one leaves an O(h) term (ratio 2).
// Unlike a finite-difference comparison it needs no step to be chosen well.
struct TaylorTest {
  std::vector<double> steps;
  std::vector<double> remainders;
  std::vector<double> ratios;  // remainders[k] / remainders[k+1]
  bool passed = false;
  // False when fewer than two steps had a remainder above round-off: the test then says
  // nothing about the gradient (passed is false, and a checker may ignore it).
  bool conclusive = true;
  std::string verdict;
};

TaylorTest TaylorRemainderTest(const ScalarFunction& f, const Eigen::VectorXd& theta,
                               const Eigen::VectorXd& grad, const Eigen::VectorXd& direction,
                               double first_step, int halvings = 14);

// max_j |a_j − b_j| / max(‖a‖∞, ‖b‖∞, floor): the normwise relative error of two gradients.
double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor = 1e-12);

}  // namespace rdfl
