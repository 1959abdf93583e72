#include "autodiff/lqr_gradient.h"

#include <Eigen/Dense>

#include "core/error.h"
#include "solvers/small_matrix.h"
#include "solvers/stein_equation.h"

namespace rdfl {
namespace {

Eigen::MatrixXd Sym(const Eigen::MatrixXd& X) { return 0.5 * (X + X.transpose()); }

double SupNorm(const Eigen::MatrixXd& M) { return M.size() == 0 ? 0.0 : M.cwiseAbs().maxCoeff(); }

}  // namespace

LinearGaussianAdjoint LinearGaussianAdjoint::Zero(int n, int m) {
  return {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, m), Eigen::MatrixXd::Zero(n, n),
          Eigen::VectorXd::Zero(n)};
}

void LinearGaussianAdjoint::Add(const LinearGaussianAdjoint& other, double weight) {
  A += weight * other.A;
  B += weight * other.B;
  Sigma += weight * other.Sigma;
  c += weight * other.c;
}

BackupAdjoint BackupAdjoint::Zero(int n, int m) {
  return {Eigen::MatrixXd::Zero(m, n), Eigen::MatrixXd::Zero(m, m), Eigen::MatrixXd::Zero(n, n),
          Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(n)};
}

void ReverseSoftLqrStep(const LinearGaussian<double>& model, const QuadraticReward& reward,
                        const Eigen::MatrixXd& P, const Eigen::VectorXd& p, double tau, double gamma,
                        const BackupAdjoint& bar, Eigen::MatrixXd* P_bar, Eigen::VectorXd* p_bar,
                        LinearGaussianAdjoint* model_bar) {
  const SoftLqrBackup<double> b = SoftLqrStep<double>(model, reward, P, p, 0.0, tau, gamma, -1, "reverse");
  ReverseSoftLqrStep(model, P, p, b.M, b.m, b.G, tau, gamma, bar, P_bar, p_bar, model_bar);
}

namespace {

// The reverse backup, written once over the workspace types: bounded-size matrices (on
// the stack, no allocation) when n + m ≤ kSmallDim, dynamic ones otherwise. At n + m ≈ 10
// the heap allocations of ~20 temporaries per step cost as much as the arithmetic.
template <class Mat, class Vec>
void ReverseStep(const LinearGaussian<double>& model, const Eigen::MatrixXd& P, const Eigen::VectorXd& p,
                 const Eigen::MatrixXd& M, const Eigen::VectorXd& mv, const Eigen::MatrixXd& G, double tau,
                 double gamma, const BackupAdjoint& bar, Eigen::MatrixXd* P_bar, Eigen::VectorXd* p_bar,
                 LinearGaussianAdjoint* model_bar) {
  const int n = model.state_dim(), m = model.control_dim();
  // The forward backup's quantities (SoftLqrStep): F = [A B], d = p − P c, K, k.
  Mat F(n, n + m);
  F << model.A, model.B;
  const Vec d = p - P * model.c;
  const auto Mux = M.bottomLeftCorner(m, n);
  const auto Mxu = M.topRightCorner(n, m);
  const auto mu = mv.tail(m);
  const Mat K = -G.lazyProduct(Mux);
  // Reverse, output by output (docs/math.md lists the same lines).
  Mat Mbar = Mat::Zero(n + m, n + m);
  Vec mbar = Vec::Zero(n + m);
  const Mat Pout_bar = 0.5 * (bar.P + bar.P.transpose());  // P_t = sym(Mxx + Mxu K)
  Mbar.topLeftCorner(n, n) += Pout_bar;
  Mbar.topRightCorner(n, m) += Pout_bar.lazyProduct(K.transpose());
  Mat Kbar = bar.K + Mxu.transpose().lazyProduct(Pout_bar);
  mbar.head(n) += bar.p;  // p_t = m_x + Kᵀ m_u
  Kbar += mu * bar.p.transpose();
  mbar.tail(m) += K * bar.p;
  Mat Gbar = tau * bar.covariance + bar.k * mu.transpose() - Kbar.lazyProduct(Mux.transpose());
  Gbar = 0.5 * (Gbar + Gbar.transpose()).eval();
  mbar.tail(m) += G * bar.k;                           // k = G m_u
  Mbar.bottomLeftCorner(m, n) -= G.lazyProduct(Kbar);  // K = −G M_ux
  const Mat GGbar = G.lazyProduct(Gbar);
  Mbar.bottomRightCorner(m, m) -= GGbar.lazyProduct(G);  // G = sym(M_uu⁻¹)
  const Vec dbar = gamma * (F * mbar);                   // m = h + γ Fᵀ d
  // M = H + γ FᵀPF: P̄ = γ F M̄ Fᵀ, F̄ = γ P F (M̄ + M̄ᵀ). Only sym(P̄) reaches an earlier
  // backup (P_t = sym(…)) or θ, so P̄'s quadratic part is taken as γ F sym(M̄) Fᵀ, which
  // shares the product F (M̄ + M̄ᵀ) with F̄.
  const Mat Msum = Mbar + Mbar.transpose();
  const Mat FMsum = F.lazyProduct(Msum);
  *p_bar = dbar;                                        // d = p − P c
  AssignSymmetricProduct(FMsum, F.transpose(), P_bar);  // F (M̄ + M̄ᵀ) Fᵀ
  *P_bar *= 0.5 * gamma;
  P_bar->noalias() -= dbar * model.c.transpose();
  const Mat PFMsum = P.lazyProduct(FMsum);  // P symmetric
  model_bar->A.noalias() += gamma * d * mbar.head(n).transpose();
  model_bar->B.noalias() += gamma * d * mbar.tail(m).transpose();
  model_bar->A += gamma * PFMsum.leftCols(n);
  model_bar->B += gamma * PFMsum.rightCols(m);
  model_bar->c.noalias() -= P * dbar;
}

}  // namespace

void ReverseSoftLqrStep(const LinearGaussian<double>& model, const Eigen::MatrixXd& P,
                        const Eigen::VectorXd& p, const Eigen::MatrixXd& M, const Eigen::VectorXd& mv,
                        const Eigen::MatrixXd& G, double tau, double gamma, const BackupAdjoint& bar,
                        Eigen::MatrixXd* P_bar, Eigen::VectorXd* p_bar, LinearGaussianAdjoint* model_bar) {
  if (model.state_dim() + model.control_dim() <= kSmallDim)
    ReverseStep<SmallMatrix, SmallVector>(model, P, p, M, mv, G, tau, gamma, bar, P_bar, p_bar, model_bar);
  else
    ReverseStep<Eigen::MatrixXd, Eigen::VectorXd>(model, P, p, M, mv, G, tau, gamma, bar, P_bar, p_bar,
                                                  model_bar);
}

double PolicyAdjoint(const LinearGaussian<double>& model, const SoftLqrPolicy<double>& policy,
                     const SoftLqrOptions& options, const GainAdjoint& gains,
                     LinearGaussianAdjoint* model_bar) {
  const int n = model.state_dim(), m = model.control_dim();
  const double tau = options.tau, gamma = options.gamma;
  if (!policy.stationary) {
    // Reverse sweep: P_{t+1}, p_{t+1} are inputs of backup t and outputs of backup t+1.
    BackupAdjoint bar = BackupAdjoint::Zero(n, m);
    Eigen::MatrixXd P_bar(n, n);
    Eigen::VectorXd p_bar(n);
    for (int t = 0; t < policy.horizon(); ++t) {
      bar.K = gains.K[t];
      bar.k = gains.k[t];
      bar.covariance = gains.covariance[t];
      ReverseSoftLqrStep(model, policy.P[t + 1], policy.p[t + 1], policy.M[t], policy.m[t], policy.G[t], tau,
                         gamma, bar, &P_bar, &p_bar, model_bar);
      bar.P.swap(P_bar);
      bar.p.swap(p_bar);
    }
    return 0.0;
  }
  // IFT on the fixed point (P, p) = Φ(P, p; θ): λ = R_in(λ, ḡ), ∇ = R_θ(λ, ḡ), R the
  // reverse backup (linear in its adjoints). R_in's p-part is γ A_cl λ_p and its P-part
  // γ A_cl sym(λ_P) A_clᵀ + (a term from λ_p), A_cl = A + BK of the model.
  const Eigen::MatrixXd& P = policy.P[0];
  const Eigen::VectorXd& p = policy.p[0];
  const Eigen::MatrixXd Acl = model.A + model.B * policy.K[0];
  LinearGaussianAdjoint scratch = LinearGaussianAdjoint::Zero(n, m);
  BackupAdjoint bar = BackupAdjoint::Zero(n, m);
  bar.K = gains.K[0];
  bar.k = gains.k[0];
  bar.covariance = gains.covariance[0];
  Eigen::MatrixXd bP, crossP, P_in;
  Eigen::VectorXd bp, crossp, p_in;
  ReverseSoftLqrStep(model, P, p, policy.M[0], policy.m[0], policy.G[0], tau, gamma, bar, &bP, &bp, &scratch);
  const Eigen::VectorXd lambda_p =
      Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(n, n) - gamma * Acl).solve(bp);
  BackupAdjoint only_p = BackupAdjoint::Zero(n, m);
  only_p.p = lambda_p;
  ReverseSoftLqrStep(model, P, p, policy.M[0], policy.m[0], policy.G[0], tau, gamma, only_p, &crossP, &crossp,
                     &scratch);
  // λ_P = Q + γ A_cl sym(λ_P) A_clᵀ: the symmetric part solves a Stein equation, the
  // antisymmetric part is Q's.
  const Eigen::MatrixXd Q = bP + crossP;
  const Eigen::MatrixXd S =
      SolveStein<double>(Eigen::MatrixXd(Acl.transpose()), Sym(Q), gamma, "DARE adjoint");
  const Eigen::MatrixXd lambda_P = S + 0.5 * (Q - Q.transpose());
  bar.P = lambda_P;
  bar.p = lambda_p;
  ReverseSoftLqrStep(model, P, p, policy.M[0], policy.m[0], policy.G[0], tau, gamma, bar, &P_in, &p_in,
                     model_bar);
  const double scale = std::max({1.0, SupNorm(lambda_P), SupNorm(lambda_p)});
  return std::max(SupNorm(P_in - lambda_P), SupNorm(p_in - lambda_p)) / scale;
}

double AdjointReturn(const LinearGaussian<double>& model, const QuadraticReward& reward,
                     const SoftLqrOptions& options, const LinearDeployment& deployment, double weight,
                     const std::string& where, LinearGaussianAdjoint* model_bar, AdjointReturnInfo* info) {
  const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(model, reward, options, where);
  GainAdjoint gains;
  const double J = ExactReturnWithGainAdjoint(policy, reward, deployment, where, &gains);
  LinearGaussianAdjoint term = LinearGaussianAdjoint::Zero(model.state_dim(), model.control_dim());
  const double residual = PolicyAdjoint(model, policy, options, gains, &term);
  if (info) *info = {policy.iterations, policy.residual, residual};
  model_bar->Add(term, weight);
  return J;
}

Eigen::VectorXd ForwardJetGradient(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta,
                                   const JetObjective& objective, double* value, int* passes) {
  const int p = model.num_params();
  if (theta.size() != p)
    throw InputError(Cat("forward Jets: theta has ", theta.size(), " entries, the model ", p));
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(p);
  std::vector<Jet> theta_jet(p);
  int count = 0;
  for (int start = 0; start < std::max(p, 1); start += kJetStride, ++count) {
    for (int i = 0; i < p; ++i) {
      theta_jet[i] = Jet(theta(i));
      if (i >= start && i < start + kJetStride) theta_jet[i].v[i - start] = 1.0;
    }
    LinearGaussian<Jet> system;
    model.Evaluate(theta_jet.data(), &system);
    const Jet J = objective(system);
    if (value) *value = J.a;
    for (int i = start; i < std::min(p, start + kJetStride); ++i) grad(i) = J.v[i - start];
  }
  if (passes) *passes = count;
  return grad;
}

Eigen::VectorXd ContractModelAdjoint(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta,
                                     const LinearGaussianAdjoint& adjoint, int* passes) {
  const JetObjective inner = [&adjoint](const LinearGaussian<Jet>& s) {
    Jet sum(0);
    for (Eigen::Index i = 0; i < s.A.size(); ++i) sum += adjoint.A.data()[i] * s.A.data()[i];
    for (Eigen::Index i = 0; i < s.B.size(); ++i) sum += adjoint.B.data()[i] * s.B.data()[i];
    for (Eigen::Index i = 0; i < s.c.size(); ++i) sum += adjoint.c.data()[i] * s.c.data()[i];
    for (Eigen::Index i = 0; i < s.Sigma.size(); ++i) sum += adjoint.Sigma.data()[i] * s.Sigma.data()[i];
    return sum;
  };
  double ignored = 0.0;
  return ForwardJetGradient(model, theta, inner, &ignored, passes);
}

}  // namespace rdfl
