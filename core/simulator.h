#pragma once
// A true system an LQR domain deploys in when it is not linear-Gaussian: one step
// x' = f(x, u, ε) written once for both scalars of rdfl (plain data: the Monte Carlo
// return that rolls it out is solvers/monte_carlo_return.h).
#include <Eigen/Core>
#include <functional>

#include "core/linear_gaussian.h"
#include "core/scalar.h"

namespace rdfl {

// x' = f(x, u, ε), ε ~ N(0, I) of size noise_dim, for both scalars of rdfl.
struct Simulator {
  int state_dim = 0;
  int control_dim = 0;
  int noise_dim = 0;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&)> step;
  std::function<VectorX<Jet>(const VectorX<Jet>&, const VectorX<Jet>&, const Eigen::VectorXd&)> step_jet;
};

// Wraps one generic step (a lambda taking `const auto&` state and control, returning a
// VectorX of the same scalar) for both scalars, so the simulator is written once.
template <class Step>
Simulator MakeSimulator(int state_dim, int control_dim, int noise_dim, Step step) {
  Simulator s;
  s.state_dim = state_dim;
  s.control_dim = control_dim;
  s.noise_dim = noise_dim;
  s.step = [step](const Eigen::VectorXd& x, const Eigen::VectorXd& u, const Eigen::VectorXd& e) {
    return Eigen::VectorXd(step(x, u, e));
  };
  s.step_jet = [step](const VectorX<Jet>& x, const VectorX<Jet>& u, const Eigen::VectorXd& e) {
    return VectorX<Jet>(step(x, u, e));
  };
  return s;
}

}  // namespace rdfl
