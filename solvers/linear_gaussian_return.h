#pragma once
// The exact expected return of a soft-LQR policy deployed in a TRUE linear-Gaussian
// system, by propagating the state's mean and second moment (finite horizon) or by the
// discounted occupancy moments, two Stein (Lyapunov) solves (stationary policy, γ < 1).
// Equations: docs/math.md, "Soft LQR: deployment". The return counts rewards only, no
// entropy term (as for the tabular objective).
#include <string>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/policy_kind.h"
#include "solvers/soft_lqr.h"

namespace rdfl {

// PolicyKind::kSoft: u ~ N(K x + k, τ M_uu⁻¹); kGreedy: u = K x + k (the soft policy's mean).

// The true system and what is measured in it (everything of a deployment but the policy
// and the reward, which come per preference).
struct LinearDeployment {
  LinearGaussian<double> truth;
  InitialState initial;
  double gamma = 1.0;
  PolicyKind policy = PolicyKind::kSoft;
  void Validate(int n, int m, const std::string& what) const;  // InputError
};

// J = Σ_t γ^t E[r(x_t, u_t)] over the policy's horizon, or over t ≥ 0 for a stationary
// policy. Throws NumericalError naming `where` if a stationary policy's true closed loop
// has ρ(A* + B*K) ≥ 1/√γ (the discounted return is unbounded).
template <class T>
T ExactReturn(const SoftLqrPolicy<T>& policy, const QuadraticReward& reward,
              const LinearDeployment& deployment, const std::string& where);

// ∂J/∂(K_t, k_t, Σ_t) of the same J (one entry, or one per t), from the TRUE value
// function of the policy, W_t, ω_t (a backward recursion, or a Stein solve when
// stationary). `covariance` is zero for a greedy deployment.
struct GainAdjoint {
  std::vector<Eigen::MatrixXd> K;
  std::vector<Eigen::VectorXd> k;
  std::vector<Eigen::MatrixXd> covariance;
};
double ExactReturnWithGainAdjoint(const SoftLqrPolicy<double>& policy, const QuadraticReward& reward,
                                  const LinearDeployment& deployment, const std::string& where,
                                  GainAdjoint* adjoint);

extern template double ExactReturn(const SoftLqrPolicy<double>&, const QuadraticReward&,
                                   const LinearDeployment&, const std::string&);
extern template Jet ExactReturn(const SoftLqrPolicy<Jet>&, const QuadraticReward&, const LinearDeployment&,
                                const std::string&);

}  // namespace rdfl
