#include "solvers/monte_carlo_return.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {
namespace {

// L with L Lᵀ = S for a symmetric PSD S (eigen-decomposition: S may be singular).
Eigen::MatrixXd PsdSquareRoot(const Eigen::MatrixXd& S) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  return eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

}  // namespace

Simulator LinearGaussianSimulator(const LinearGaussian<double>& truth) {
  ValidateLinearGaussian(truth, "linear simulator");
  const Eigen::MatrixXd L = PsdSquareRoot(truth.Sigma);
  return MakeSimulator(truth.state_dim(), truth.control_dim(), truth.state_dim(),
                       [truth, L](const auto& x, const auto& u, const Eigen::VectorXd& e) {
                         using T = typename std::decay_t<decltype(x)>::Scalar;
                         return VectorX<T>(truth.A.cast<T>() * x + truth.B.cast<T>() * u + truth.c.cast<T>() +
                                           (L * e).cast<T>());
                       });
}

CommonRandomNumbers CommonRandomNumbers::Draw(std::uint64_t seed, int rollouts, int horizon,
                                              const Simulator& simulator) {
  if (rollouts < 2) throw InputError(Cat("Monte Carlo: rollouts must be >= 2 (got ", rollouts, ")"));
  if (horizon < 1) throw InputError(Cat("Monte Carlo: horizon must be >= 1 (got ", horizon, ")"));
  CommonRandomNumbers crn;
  crn.rollouts = rollouts;
  crn.horizon = horizon;
  std::normal_distribution<double> normal;
  for (int i = 0; i < rollouts; ++i) {
    Rng rng(
        DeriveSeed(seed, static_cast<std::uint64_t>(i)));  // rollout i's numbers do not depend on the count
    auto draw = [&](Eigen::Index rows, Eigen::Index cols) {
      Eigen::MatrixXd out(rows, cols);
      for (Eigen::Index j = 0; j < out.size(); ++j) out.data()[j] = normal(rng);
      return out;
    };
    crn.initial.push_back(draw(simulator.state_dim, 1));
    crn.dynamics.push_back(draw(simulator.noise_dim, horizon));
    crn.policy.push_back(draw(simulator.control_dim, horizon));
  }
  return crn;
}

template <class T>
MonteCarloEstimate<T> MonteCarloReturn(const SoftLqrPolicy<T>& policy, const QuadraticReward& reward,
                                       const Simulator& sim, const InitialState& initial, double gamma,
                                       PolicyKind kind, const CommonRandomNumbers& crn,
                                       const std::string& where) {
  const int n = sim.state_dim, m = sim.control_dim;
  if (!policy.stationary && policy.horizon() != crn.horizon)
    throw InputError(
        Cat(where, ": Monte Carlo horizon ", crn.horizon, " differs from the policy's ", policy.horizon()));
  if (policy.K.empty() || policy.K[0].rows() != m || policy.K[0].cols() != n)
    throw InputError(
        Cat(where, ": the policy's gains do not fit the simulator (", n, " states, ", m, " controls)"));
  initial.Validate(n, where);
  const Eigen::MatrixXd L0 = PsdSquareRoot(initial.covariance);
  // Policy noise η = chol(τ M_uu⁻¹) ξ, per distinct gain (one if stationary).
  std::vector<MatrixX<T>> noise_root(policy.covariance.size(), MatrixX<T>::Zero(m, m));
  if (kind == PolicyKind::kSoft)
    for (std::size_t t = 0; t < policy.covariance.size(); ++t)
      if (ValueOf(policy.covariance[t].trace()) > 0)
        noise_root[t] = Eigen::LLT<MatrixX<T>>(policy.covariance[t]).matrixL();
  T sum(0);
  double sum_value = 0.0, sum_square = 0.0;
  for (int i = 0; i < crn.rollouts; ++i) {
    VectorX<T> x = (initial.mean + L0 * crn.initial[i]).cast<T>();
    T ret(0);
    double discount = 1.0;
    for (int t = 0; t < crn.horizon; ++t) {
      const int g = policy.stationary ? 0 : t;
      const VectorX<T> u = policy.K[g] * x + policy.k[g] + noise_root[g] * crn.policy[i].col(t).cast<T>();
      ret += T(discount) * EvaluateReward<T>(reward, x, u);
      if constexpr (std::is_same<T, double>::value)
        x = sim.step(x, u, crn.dynamics[i].col(t));
      else
        x = sim.step_jet(x, u, crn.dynamics[i].col(t));
      discount *= gamma;
    }
    if (!std::isfinite(ValueOf(ret)))
      throw NumericalError(
          Cat(where, ": Monte Carlo rollout ", i, " has a non-finite return (the simulator diverged)"));
    sum += ret;
    sum_value += ValueOf(ret);
    sum_square += ValueOf(ret) * ValueOf(ret);
  }
  MonteCarloEstimate<T> out;
  const double count = crn.rollouts;
  out.mean = sum / T(count);
  const double variance = std::max(0.0, (sum_square - sum_value * sum_value / count) / (count - 1));
  out.standard_error = std::sqrt(variance / count);
  return out;
}

template MonteCarloEstimate<double> MonteCarloReturn(const SoftLqrPolicy<double>&, const QuadraticReward&,
                                                     const Simulator&, const InitialState&, double,
                                                     PolicyKind, const CommonRandomNumbers&,
                                                     const std::string&);
template MonteCarloEstimate<Jet> MonteCarloReturn(const SoftLqrPolicy<Jet>&, const QuadraticReward&,
                                                  const Simulator&, const InitialState&, double, PolicyKind,
                                                  const CommonRandomNumbers&, const std::string&);

}  // namespace rdfl
