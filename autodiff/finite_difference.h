#pragma once
// Numerical differentiation for checking gradients (Drake's
// compute_numerical_gradient.h, Ceres' GradientChecker).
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

// Taylor-remainder test: r(h) = |f(θ + h d) − f(θ) − h ∇f·d| must shrink as h² when h
// halves (ratio 4) for a correct gradient; a wrong one leaves an O(h) term (ratio 2).
// Unlike a finite-difference comparison it needs no step to be chosen well.
struct TaylorTest {
  std::vector<double> steps;
  std::vector<double> remainders;
  std::vector<double> ratios;  // remainders[k] / remainders[k+1]
  bool passed = false;
  std::string verdict;
};

TaylorTest TaylorRemainderTest(const ScalarFunction& f, const Eigen::VectorXd& theta, const Eigen::VectorXd& grad,
                               const Eigen::VectorXd& direction, double first_step, int halvings = 14);

// max_j |a_j − b_j| / max(‖a‖∞, ‖b‖∞, floor): the normwise relative error of two gradients.
double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double floor = 1e-12);

}  // namespace rdfl
