#include "core/adam.h"

#include <cmath>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

void AdamOptions::Validate() const {
  if (iterations < 0) throw InputError(Cat("--iterations: must be >= 0 (got ", iterations, ")"));
  if (!(learning_rate > 0.0 && std::isfinite(learning_rate)))
    throw InputError(Cat("--learning-rate: must be > 0 (got ", RoundTripText(learning_rate), ")"));
  if (!(beta1 >= 0.0 && beta1 < 1.0 && beta2 >= 0.0 && beta2 < 1.0))
    throw InputError("adam: beta1 and beta2 must lie in [0, 1)");
  if (max_rollbacks < 0) throw InputError(Cat("adam: max_rollbacks must be >= 0 (got ", max_rollbacks, ")"));
}

namespace {
bool Finite(const ValueAndGradient& vg) { return std::isfinite(vg.value) && vg.gradient.allFinite(); }
}  // namespace

AdamResult MaximizeAdam(const ObjectiveFn& f, Eigen::VectorXd theta, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper, const AdamOptions& options, const std::string& where,
                        const StopToken& stop) {
  options.Validate();
  theta = theta.cwiseMax(lower).cwiseMin(upper);
  AdamResult result;
  ValueAndGradient current = f(theta);
  ++result.evaluations;
  if (!Finite(current))
    throw NumericalError(Cat(where, ": the objective or its gradient is NaN/Inf at the starting point"));
  result.theta = theta;
  result.value = current.value;
  result.start_value = current.value;
  result.start_gradient_norm = current.gradient.size() ? current.gradient.cwiseAbs().maxCoeff() : 0.0;
  result.history.push_back(current.value);
  Eigen::VectorXd m = Eigen::VectorXd::Zero(theta.size()), v = m;
  double lr = options.learning_rate;
  for (int t = 1; t <= options.iterations; ++t) {
    if (stop.StopRequested()) {
      result.stopped = true;
      break;
    }
    m = options.beta1 * m + (1 - options.beta1) * current.gradient;
    v = options.beta2 * v + (1 - options.beta2) * current.gradient.cwiseAbs2();
    const Eigen::VectorXd m_hat = m / (1 - std::pow(options.beta1, t));
    const Eigen::VectorXd v_hat = v / (1 - std::pow(options.beta2, t));
    Eigen::VectorXd step = (lr * m_hat.array() / (v_hat.array().sqrt() + options.epsilon)).matrix();
    ValueAndGradient next;
    Eigen::VectorXd candidate;
    for (int successive = 0;; ++successive) {
      candidate = (theta + step).cwiseMax(lower).cwiseMin(upper);
      next = f(candidate);
      ++result.evaluations;
      if (Finite(next)) break;
      if (successive == options.max_rollbacks)
        throw NumericalError(
            Cat(where, ": ", successive + 1, " successive Adam steps gave NaN/Inf at iteration ", t,
                " (the step was halved each time, last step size ", step.cwiseAbs().maxCoeff(),
                "); the objective is not finite near theta = [", theta.transpose(), "]"));
      // Roll back (θ stays), halve the step and the learning rate from here on.
      ++result.rollbacks;
      step *= 0.5;
      lr *= 0.5;
    }
    theta = candidate;
    current = next;
    result.history.push_back(current.value);
    ++result.steps;
    if (current.value > result.value) {
      result.value = current.value;
      result.theta = theta;
    }
  }
  return result;
}

}  // namespace rdfl
