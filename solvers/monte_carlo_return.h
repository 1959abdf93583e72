#pragma once
// Monte Carlo return of a soft-LQR policy in a TRUE simulator that need not be linear,
// with fixed common random numbers: the sampled objective is a smooth function of θ, and
// rolling it out on Jets (the policy's gains are Jets, the simulator step is written for
// Jets too) gives its exact pathwise gradient.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/simulator.h"
#include "solvers/linear_gaussian_return.h"
#include "solvers/soft_lqr.h"

namespace rdfl {

// x' = A x + B u + c + L ε with L Lᵀ = Σ (a linear truth as a simulator, for checks).
Simulator LinearGaussianSimulator(const LinearGaussian<double>& truth);

// Standard normals for every rollout: initial state, dynamics noise and policy noise.
struct CommonRandomNumbers {
  int rollouts = 0;
  int horizon = 0;
  std::vector<Eigen::VectorXd> initial;   // per rollout: state_dim
  std::vector<Eigen::MatrixXd> dynamics;  // per rollout: noise_dim × horizon
  std::vector<Eigen::MatrixXd> policy;    // per rollout: control_dim × horizon
  // Throws InputError if rollouts < 2 or horizon < 1.
  static CommonRandomNumbers Draw(std::uint64_t seed, int rollouts, int horizon, const Simulator& simulator);
};

template <class T>
struct MonteCarloEstimate {
  T mean = T(0);                // the sampled objective: mean return over the rollouts
  double standard_error = 0.0;  // of the mean's value
};

// Σ_{t<horizon} γ^t r(x_t, u_t) averaged over the rollouts, horizon = crn.horizon (which
// must equal a finite policy's horizon; a stationary policy is rolled out that long).
// Throws InputError naming `where` on mismatched sizes, NumericalError on a non-finite
// return (a diverging simulator).
template <class T>
MonteCarloEstimate<T> MonteCarloReturn(const SoftLqrPolicy<T>& policy, const QuadraticReward& reward,
                                       const Simulator& simulator, const InitialState& initial, double gamma,
                                       PolicyKind kind, const CommonRandomNumbers& crn,
                                       const std::string& where);

extern template MonteCarloEstimate<double> MonteCarloReturn(const SoftLqrPolicy<double>&,
                                                            const QuadraticReward&, const Simulator&,
                                                            const InitialState&, double, PolicyKind,
                                                            const CommonRandomNumbers&, const std::string&);
extern template MonteCarloEstimate<Jet> MonteCarloReturn(const SoftLqrPolicy<Jet>&, const QuadraticReward&,
                                                         const Simulator&, const InitialState&, double,
                                                         PolicyKind, const CommonRandomNumbers&,
                                                         const std::string&);

}  // namespace rdfl
