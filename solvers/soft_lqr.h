#pragma once
// Soft (maximum-entropy, temperature τ) LQR: the planner family for linear-Gaussian
// model classes (paper §4, "LQR controller for linear dynamics"), written once over the
// scalar (double, Jet). Equations as implemented: docs/math.md, "Soft LQR".
//
// The value is quadratic, V_t(x) = −½ xᵀ P_t x + p_tᵀ x + v_t, and the soft policy is the
// Gaussian u ~ N(K_t x + k_t, τ M_uu⁻¹) with M_uu = −Q_uu = H_uu + γ Bᵀ P_{t+1} B; the
// greedy policy is its mean. The gains do not depend on τ, nor on Σ (which enters v_t only).
#include <string>
#include <vector>

#include "core/linear_gaussian.h"

namespace rdfl {

struct SoftLqrOptions {
  double tau = 0.0;    // temperature ≥ 0; 0 is the standard (greedy) LQR
  double gamma = 1.0;  // discount in (0, 1]
  // > 0: finite horizon H by the Riccati recursion from V_H = 0. 0: the discounted
  // infinite horizon (γ < 1) by the DARE solved as a fixed point.
  int horizon = 50;
  // DARE: Riccati (value) iteration from P = 0 until the relative change is below
  // `riccati_switch_tolerance` (its gain is then stabilising), then Newton–Kleinman
  // (policy iteration, quadratic convergence) to `dare_tolerance`.
  int max_riccati_iterations = 100000;
  double riccati_switch_tolerance = 1e-8;
  int max_newton_iterations = 50;
  double dare_tolerance = 1e-12;
  void Validate() const;  // InputError naming the field
};

// One soft Bellman backup t (inputs P_{t+1}, p_{t+1}, v_{t+1}; outputs time t).
template <class T>
struct SoftLqrBackup {
  MatrixX<T> K;           // m × n
  VectorX<T> k;           // m
  MatrixX<T> covariance;  // m × m, τ M_uu⁻¹
  MatrixX<T> P;           // n × n
  VectorX<T> p;           // n
  T v = T(0);
  // The backup's Q-function Q(z) = −½ zᵀ M z + mᵀ z + q0 and G = M_uu⁻¹, kept so the
  // reverse sweep (autodiff/lqr_gradient.h) need not recompute them.
  MatrixX<T> M;
  VectorX<T> m;
  MatrixX<T> G;
};

template <class T>
struct SoftLqrPolicy {
  bool stationary = false;    // true: one gain for all t (discounted DARE)
  std::vector<MatrixX<T>> K;  // per t (H entries), or 1 if stationary
  std::vector<VectorX<T>> k;
  std::vector<MatrixX<T>> covariance;
  std::vector<MatrixX<T>> P;  // value at t = 0..H (H + 1 entries; P[H] = 0), or 1
  std::vector<VectorX<T>> p;
  std::vector<T> v;
  std::vector<MatrixX<T>> M;  // per backup (H entries, or 1): see SoftLqrBackup
  std::vector<VectorX<T>> m;
  std::vector<MatrixX<T>> G;
  // Health: Riccati + Newton iterations and the DARE residual ‖Φ(P) − P‖∞ / max(1, ‖P‖∞)
  // (0 for a finite horizon, which is exact by construction).
  int iterations = 0;
  double residual = 0.0;
  int horizon() const { return static_cast<int>(stationary ? 0 : K.size()); }
  const MatrixX<T>& gain(int t) const { return K[stationary ? 0 : t]; }
  const VectorX<T>& offset(int t) const { return k[stationary ? 0 : t]; }
  const MatrixX<T>& noise(int t) const { return covariance[stationary ? 0 : t]; }
};

// The backup at step t (for messages). Throws NumericalError naming `where` and t if the
// control cost is not positive definite: M_uu = −Q_uu not positive definite.
template <class T>
SoftLqrBackup<T> SoftLqrStep(const LinearGaussian<T>& model, const QuadraticReward& reward,
                             const MatrixX<T>& P, const VectorX<T>& p, const T& v, double tau, double gamma,
                             int t, const std::string& where);

// Plans: finite horizon (options.horizon > 0) or the DARE (horizon 0). Throws InputError
// (options, shapes) or NumericalError naming `where`: control cost not positive definite;
// DARE with no stabilising solution (no convergence, or ρ(A + BK) ≥ 1/√γ).
template <class T>
SoftLqrPolicy<T> PlanSoftLqr(const LinearGaussian<T>& model, const QuadraticReward& reward,
                             const SoftLqrOptions& options, const std::string& where);

// ‖Φ(P) − P‖∞ / max(1, ‖P‖∞) for the stationary Riccati map Φ (the DARE residual).
double DareResidual(const LinearGaussian<double>& model, const QuadraticReward& reward,
                    const Eigen::MatrixXd& P, double gamma);

extern template SoftLqrPolicy<double> PlanSoftLqr(const LinearGaussian<double>&, const QuadraticReward&,
                                                  const SoftLqrOptions&, const std::string&);
extern template SoftLqrPolicy<Jet> PlanSoftLqr(const LinearGaussian<Jet>&, const QuadraticReward&,
                                               const SoftLqrOptions&, const std::string&);

}  // namespace rdfl
