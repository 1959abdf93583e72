#pragma once
// θ-gradients of J(θ) = the deployed return of the soft-LQR policy planned with
// model(θ) (docs/math.md, "Soft LQR: gradients"). Three ways, checked against each other
// and against finite differences in test/solvers/soft_lqr_test.cc:
//  - forward Jets through the whole recursion (ForwardJetGradient): ⌈p/8⌉ passes of
//    plan + deploy on Jets; exact, cost ∝ p.
//  - the adjoint (reverse) of the Riccati recursion, hand-derived (ReverseSoftLqrStep),
//    driven by ∂J/∂(gains) from the true value function (ExactReturnWithGainAdjoint):
//    one backward sweep per preference, then one set of Jet passes through the model
//    class only (ContractModelAdjoint), shared by all terms; cost ≈ independent of p.
//  - for the DARE, the implicit function theorem on its fixed point: one n×n solve for
//    the linear term and one Stein solve for the quadratic term (PolicyAdjoint).
#include <functional>
#include <string>

#include "core/linear_gaussian_model.h"
#include "solvers/linear_gaussian_return.h"
#include "solvers/soft_lqr.h"

namespace rdfl {

// ∂J/∂(A, B, c, Σ). Σ̄ is zero for these objectives (Σ moves only v_t, not the policy),
// but is carried so a model class whose Σ_θ shares parameters contracts correctly.
struct LinearGaussianAdjoint {
  Eigen::MatrixXd A, B, Sigma;
  Eigen::VectorXd c;
  static LinearGaussianAdjoint Zero(int n, int m);
  void Add(const LinearGaussianAdjoint& other, double weight);
};

// Adjoints of one backup's outputs (SoftLqrBackup without v, which no return depends on).
struct BackupAdjoint {
  Eigen::MatrixXd K, covariance, P;
  Eigen::VectorXd k, p;
  static BackupAdjoint Zero(int n, int m);
};

// Reverse of SoftLqrStep at inputs (P_next, p_next): given the outputs' adjoints `bar`,
// sets the inputs' adjoints *P_next_bar, *p_next_bar and adds the model's to *model_bar.
void ReverseSoftLqrStep(const LinearGaussian<double>& model, const QuadraticReward& reward,
                        const Eigen::MatrixXd& P_next, const Eigen::VectorXd& p_next, double tau,
                        double gamma, const BackupAdjoint& bar, Eigen::MatrixXd* P_next_bar,
                        Eigen::VectorXd* p_next_bar, LinearGaussianAdjoint* model_bar);

// The same, from the backup's kept Q-function (M, m) and G = M_uu⁻¹ (SoftLqrBackup).
void ReverseSoftLqrStep(const LinearGaussian<double>& model, const Eigen::MatrixXd& P_next,
                        const Eigen::VectorXd& p_next, const Eigen::MatrixXd& M, const Eigen::VectorXd& mv,
                        const Eigen::MatrixXd& G, double tau, double gamma, const BackupAdjoint& bar,
                        Eigen::MatrixXd* P_next_bar, Eigen::VectorXd* p_next_bar,
                        LinearGaussianAdjoint* model_bar);

// From ∂J/∂(K_t, k_t, Σ_t) to ∂J/∂(A, B, c, Σ) of the model the policy was planned with:
// the reverse sweep t = 0 … H−1 (finite horizon) or the IFT (stationary). Returns the
// IFT's relative residual ‖λ − R(λ)‖∞ / max(1, ‖λ‖∞) (0 for a finite horizon).
double PolicyAdjoint(const LinearGaussian<double>& model, const SoftLqrPolicy<double>& policy,
                     const SoftLqrOptions& options, const GainAdjoint& gains,
                     LinearGaussianAdjoint* model_bar);

// Health of one AdjointReturn: the planner's iterations and DARE residual, the IFT's residual.
struct AdjointReturnInfo {
  int planner_iterations = 0;
  double planner_residual = 0.0;
  double ift_residual = 0.0;
};

// Plan in double, deploy in the linear truth, and add weight · ∂J/∂(A,B,c,Σ) to *model_bar.
// Returns J.
double AdjointReturn(const LinearGaussian<double>& model, const QuadraticReward& reward,
                     const SoftLqrOptions& options, const LinearDeployment& deployment, double weight,
                     const std::string& where, LinearGaussianAdjoint* model_bar,
                     AdjointReturnInfo* info = nullptr);

// ∇_θ of objective(model(θ)) by forward Jets in ⌈p / kJetStride⌉ passes. *value gets the
// objective's value, *passes (if given) the number of passes.
using JetObjective = std::function<Jet(const LinearGaussian<Jet>&)>;
Eigen::VectorXd ForwardJetGradient(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta,
                                   const JetObjective& objective, double* value, int* passes = nullptr);

// Σ_i ∂/∂θ of ⟨adjoint, model(θ)⟩: the contraction of accumulated adjoints with
// ∂(A,B,c,Σ)/∂θ, by Jet passes through the model class alone.
Eigen::VectorXd ContractModelAdjoint(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta,
                                     const LinearGaussianAdjoint& adjoint, int* passes = nullptr);

}  // namespace rdfl
