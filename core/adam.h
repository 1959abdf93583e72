#pragma once
// Projected Adam for maximisation inside box bounds: after each step θ is clipped to
// [lower, upper]. A step whose objective or gradient is NaN/Inf is rolled back, the
// step size halved and the event counted (reported, never silently continued).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/stop_token.h"

namespace rdfl {

struct AdamOptions {
  int iterations = 100;
  double learning_rate = 0.05;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  int max_rollbacks = 20;  // successive NaN/Inf steps tolerated within one iteration
  void Validate() const;   // throws InputError naming the field
};

struct ValueAndGradient {
  double value = 0.0;
  Eigen::VectorXd gradient;
};

struct AdamResult {
  Eigen::VectorXd theta;             // the best iterate seen (not the last one)
  double value = 0.0;                // its objective
  double start_value = 0.0;          // the objective at the (clipped) starting point
  double start_gradient_norm = 0.0;  // ‖∇‖∞ there: 0 means the optimiser cannot move at all
  std::vector<double> history;       // objective at each accepted iterate
  int evaluations = 0;
  int rollbacks = 0;
  int steps = 0;         // accepted steps (history.size() - 1)
  bool stopped = false;  // a stop request ended the run before options.iterations steps
};

using ObjectiveFn = std::function<ValueAndGradient(const Eigen::VectorXd&)>;

// `stop` is polled once before each step (never inside one): a request returns the best
// iterate of the steps taken so far.
AdamResult MaximizeAdam(const ObjectiveFn& f, Eigen::VectorXd theta, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper, const AdamOptions& options, const std::string& where,
                        const StopToken& stop = StopToken());

}  // namespace rdfl
