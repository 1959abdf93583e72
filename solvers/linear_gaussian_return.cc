#include "solvers/linear_gaussian_return.h"

#include <Eigen/Dense>

#include "core/error.h"
#include "solvers/small_matrix.h"
#include "solvers/stein_equation.h"

namespace rdfl {
namespace {

template <class T>
MatrixX<T> ClosedLoopMap(const MatrixX<T>& K) {  // E = [I; K]: x ↦ z = [x; Kx] (+ e = [0; k])
  const Eigen::Index n = K.cols(), m = K.rows();
  MatrixX<T> E(n + m, n);
  E << MatrixX<T>::Identity(n, n), K;
  return E;
}

template <class T>
VectorX<T> OffsetOf(const VectorX<T>& k, Eigen::Index n) {
  VectorX<T> e = VectorX<T>::Zero(n + k.size());
  e.tail(k.size()) = k;
  return e;
}

// E[r] = −½ tr(H Z) + hᵀ z1 + r0 m0 from (sums of) the moments of z = E x + e + [0; η],
// E = [I; K], e = [0; k]: Z = E X Eᵀ + E μ eᵀ + e μᵀ Eᵀ + m0 (e eᵀ + diag(0, Σ_η)),
// z1 = E μ + m0 e, with X = Σ E[x xᵀ], μ = Σ E[x] and m0 = Σ 1 over the same
// (discounted) steps. Evaluated blockwise, tr(Eᵀ H E X) as an elementwise sum.
// Mat, Vec: the workspace types (bounded-size in the double sweeps: no allocation).
template <class T, class Mat = MatrixX<T>, class Vec = VectorX<T>, class XMat, class XVec>
T ExpectedReward(const QuadraticReward& r, const MatrixX<T>& K, const VectorX<T>& k, const MatrixX<T>& noise,
                 const XMat& X, const XVec& mu, const T& m0) {
  const Eigen::Index n = K.cols(), m = K.rows();
  const Mat Hu = r.H.rightCols(m).cast<T>();
  const Mat HE = r.H.leftCols(n).cast<T>() + Hu.lazyProduct(K);  // H E
  const Mat EHE = HE.topRows(n) + K.transpose().lazyProduct(HE.bottomRows(m));
  const Vec He = Hu * k;  // H e
  const Vec EHe = He.head(n) + K.transpose() * He.tail(m);
  const T quadratic = EHE.cwiseProduct(X).sum() + T(2.0) * EHe.dot(mu) +
                      m0 * (k.dot(He.tail(m)) + Hu.bottomRows(m).cwiseProduct(noise).sum());
  const T linear = r.h.head(n).cast<T>().dot(mu) + r.h.tail(m).cast<T>().dot(K * mu + m0 * k);
  return T(-0.5) * quadratic + linear + T(r.r0) * m0;
}

template <class T>
void CheckDeployedLoop(const LinearGaussian<double>& truth, const MatrixX<T>& K, double gamma,
                       const std::string& where) {
  Eigen::MatrixXd Kd(K.rows(), K.cols());
  for (Eigen::Index i = 0; i < K.size(); ++i) Kd.data()[i] = ValueOf(K.data()[i]);
  const double rho = SpectralRadius(truth.A + truth.B * Kd);
  if (!(rho * std::sqrt(gamma) < 1.0))
    throw NumericalError(Cat(where, ": deployment: the true closed loop A*+B*K has spectral radius ", rho,
                             " >= 1/sqrt(gamma) = ", 1.0 / std::sqrt(gamma),
                             ": the discounted return is unbounded"));
}

// Discounted occupancy moments of a stationary policy in the truth:
// m1 = Σ γ^t μ_t solves (I − γ A_cl) m1 = μ0 + γ b/(1−γ), and Y = Σ γ^t E[x_t x_tᵀ] solves
// Y = X0 + γ (A_cl Y A_clᵀ + A_cl m1 bᵀ + b m1ᵀ A_clᵀ + (b bᵀ + N)/(1−γ)).
template <class T>
void DiscountedMoments(const LinearGaussian<T>& truth, const MatrixX<T>& K, const VectorX<T>& k,
                       const MatrixX<T>& noise, const InitialState& x0, double gamma,
                       const std::string& where, MatrixX<T>* Y, VectorX<T>* m1) {
  const Eigen::Index n = K.cols();
  const MatrixX<T> Acl = truth.A + truth.B * K;
  const VectorX<T> b = truth.B * k + truth.c;
  const MatrixX<T> N = truth.B * noise * truth.B.transpose() + truth.Sigma;
  const T g(gamma), scale(1.0 / (1.0 - gamma));
  const VectorX<T> mu0 = x0.mean.cast<T>();
  *m1 = Eigen::PartialPivLU<MatrixX<T>>(MatrixX<T>::Identity(n, n) - g * Acl).solve(mu0 + g * scale * b);
  const VectorX<T> Am1 = Acl * *m1;
  const MatrixX<T> X0 = x0.covariance.cast<T>() + mu0 * mu0.transpose();
  const MatrixX<T> Q = X0 + g * (Am1 * b.transpose() + b * Am1.transpose() + scale * (b * b.transpose() + N));
  *Y = SolveStein<T>(MatrixX<T>(Acl.transpose()), Q, gamma, where + ": deployment moments");
}

template <class T>
LinearGaussian<T> Cast(const LinearGaussian<double>& s) {
  return {s.A.cast<T>(), s.B.cast<T>(), s.c.cast<T>(), s.Sigma.cast<T>()};
}

// ∂/∂(K, k, Σ_η) of Σ_t γ^t L_t, L the expected true Q-function −½ zᵀ H̃ z + h̃ᵀ z at one
// step, over the moments (X, μ, m0) of that step (or their discounted sums), times `weight`.
template <class Mat, class Vec, class XMat, class XVec>
void LocalGainAdjoint(const Mat& Ht, const Vec& ht, const Eigen::MatrixXd& K, const Eigen::VectorXd& k,
                      const XMat& X, const XVec& mu, double m0, bool soft, double weight,
                      Eigen::MatrixXd* Kbar, Eigen::VectorXd* kbar, Eigen::MatrixXd* covbar) {
  const Eigen::Index n = K.cols(), m = K.rows();
  const auto Huu = Ht.bottomRightCorner(m, m);
  const Mat HuE = Ht.bottomLeftCorner(m, n) + Huu.lazyProduct(K);  // H̃_u: E
  const Vec g = ht.tail(m) - Huu * k;
  *Kbar = weight * (g * mu.transpose() - HuE.lazyProduct(X));
  *kbar = weight * (m0 * g - HuE * mu);
  if (soft)
    *covbar = (-0.5 * m0 * weight) * Huu;
  else
    covbar->setZero(m, m);
}

// The finite-horizon part of ExactReturnWithGainAdjoint over the workspace types.
// Forward moments, then the true value backwards: W_t = Eᵀ H̃_t E, ω_t = Eᵀ(h̃_t − H̃_t e),
// H̃_t = H + γ F*ᵀ W_{t+1} F*, h̃_t = h + γ F*ᵀ(ω_{t+1} − W_{t+1} c*).
template <class Mat, class Vec>
double FiniteReturnWithGainAdjoint(const SoftLqrPolicy<double>& policy, const QuadraticReward& reward,
                                   const LinearDeployment& d, GainAdjoint* adjoint) {
  const Eigen::Index n = d.truth.state_dim(), m = d.truth.control_dim();
  const bool soft = d.policy == PolicyKind::kSoft;
  const double gamma = d.gamma;
  const int steps = policy.horizon();
  Mat F(n, n + m);
  F << d.truth.A, d.truth.B;
  const Eigen::MatrixXd no_noise = Eigen::MatrixXd::Zero(m, m);
  Eigen::MatrixXd mu(n, steps), X(n, n * steps);  // the moments of every step, one block each
  Vec mean = d.initial.mean;
  Mat S = d.initial.covariance, Acl(n, n), AS(n, n), BN(n, m);
  double J = 0.0, discount = 1.0;
  for (int t = 0; t < steps; ++t) {
    mu.col(t) = mean;
    auto Xt = X.middleCols(t * n, n);
    Xt = S;
    Xt.noalias() += mean * mean.transpose();
    Acl = d.truth.A;
    Acl += d.truth.B.lazyProduct(policy.K[t]);
    const Eigen::MatrixXd& noise = soft ? policy.covariance[t] : no_noise;
    J += discount * ExpectedReward<double, Mat, Vec>(reward, policy.K[t], policy.k[t], noise, Xt, mean, 1.0);
    discount *= gamma;
    mean = Acl * mean + d.truth.B * policy.k[t] + d.truth.c;
    AS = Acl.lazyProduct(S);
    AssignSymmetricProduct(AS, Acl.transpose(), &S);  // A_cl S A_clᵀ
    S += d.truth.Sigma;
    if (soft) {
      BN = d.truth.B.lazyProduct(noise);
      S += BN.lazyProduct(d.truth.B.transpose());
    }
  }
  Mat W = Mat::Zero(n, n), WF(n, n + m), Ht(n + m, n + m), HtE(n + m, n);
  Vec omega = Vec::Zero(n), ht(n + m), g(n + m);
  for (int t = steps - 1; t >= 0; --t) {
    WF = W.lazyProduct(F);
    AssignSymmetricProduct(F.transpose(), WF, &Ht);  // F*ᵀ W F* (W symmetric)
    Ht = reward.H + gamma * Ht;
    ht = reward.h + gamma * (F.transpose() * (omega - W * d.truth.c));
    LocalGainAdjoint(Ht, ht, policy.K[t], policy.k[t], X.middleCols(t * n, n), mu.col(t), 1.0, soft,
                     std::pow(gamma, t), &adjoint->K[t], &adjoint->k[t], &adjoint->covariance[t]);
    const Eigen::MatrixXd& K = policy.K[t];
    HtE = Ht.leftCols(n) + Ht.rightCols(m).lazyProduct(K);
    W = HtE.topRows(n) + K.transpose().lazyProduct(HtE.bottomRows(m));
    g = ht - Ht.rightCols(m) * policy.k[t];
    omega = g.head(n) + K.transpose() * g.tail(m);
  }
  return J;
}

}  // namespace

void LinearDeployment::Validate(int n, int m, const std::string& what) const {
  ValidateLinearGaussian(truth, what + ": truth");
  if (truth.state_dim() != n || truth.control_dim() != m)
    throw InputError(
        Cat(what, ": truth is ", truth.state_dim(), "x", truth.control_dim(), ", the model ", n, "x", m));
  initial.Validate(n, what);
  if (!(gamma > 0 && gamma <= 1)) throw InputError(Cat(what, ": gamma must be in (0, 1] (got ", gamma, ")"));
}

template <class T>
T ExactReturn(const SoftLqrPolicy<T>& policy, const QuadraticReward& reward, const LinearDeployment& d,
              const std::string& where) {
  const LinearGaussian<T> truth = Cast<T>(d.truth);
  const Eigen::Index n = d.truth.state_dim(), m = d.truth.control_dim();
  const bool soft = d.policy == PolicyKind::kSoft;
  const MatrixX<T> no_noise = MatrixX<T>::Zero(m, m);
  if (policy.stationary) {
    if (!(d.gamma < 1)) throw InputError(Cat(where, ": a stationary (DARE) policy needs gamma < 1"));
    CheckDeployedLoop<T>(d.truth, policy.K[0], d.gamma, where);
    const MatrixX<T>& noise = soft ? policy.covariance[0] : no_noise;
    MatrixX<T> Y;
    VectorX<T> m1;
    DiscountedMoments<T>(truth, policy.K[0], policy.k[0], noise, d.initial, d.gamma, where, &Y, &m1);
    return ExpectedReward<T>(reward, policy.K[0], policy.k[0], noise, Y, m1, T(1.0 / (1.0 - d.gamma)));
  }
  VectorX<T> mu = d.initial.mean.cast<T>();
  MatrixX<T> S = d.initial.covariance.cast<T>();
  T J(0);
  double discount = 1.0;
  for (int t = 0; t < policy.horizon(); ++t) {
    const MatrixX<T>& noise = soft ? policy.covariance[t] : no_noise;
    const MatrixX<T> X = S + mu * mu.transpose();
    J += T(discount) * ExpectedReward<T>(reward, policy.K[t], policy.k[t], noise, X, mu, T(1.0));
    const MatrixX<T> Acl = truth.A + truth.B * policy.K[t];
    mu = Acl * mu + truth.B * policy.k[t] + truth.c;
    S = Acl * S * Acl.transpose() + truth.B * noise * truth.B.transpose() + truth.Sigma;
    discount *= d.gamma;
  }
  (void)n;
  return J;
}

double ExactReturnWithGainAdjoint(const SoftLqrPolicy<double>& policy, const QuadraticReward& reward,
                                  const LinearDeployment& d, const std::string& where, GainAdjoint* adjoint) {
  const Eigen::Index n = d.truth.state_dim(), m = d.truth.control_dim();
  const bool soft = d.policy == PolicyKind::kSoft;
  const double gamma = d.gamma;
  Eigen::MatrixXd F(n, n + m);
  F << d.truth.A, d.truth.B;
  const Eigen::MatrixXd no_noise = Eigen::MatrixXd::Zero(m, m);
  const int steps = policy.stationary ? 1 : policy.horizon();
  adjoint->K.assign(steps, Eigen::MatrixXd());
  adjoint->k.assign(steps, Eigen::VectorXd());
  adjoint->covariance.assign(steps, Eigen::MatrixXd());
  if (policy.stationary) {
    const Eigen::MatrixXd& K = policy.K[0];
    const Eigen::VectorXd& k = policy.k[0];
    const Eigen::MatrixXd& noise = soft ? policy.covariance[0] : no_noise;
    Eigen::MatrixXd Y;
    Eigen::VectorXd m1;
    DiscountedMoments<double>(d.truth, K, k, noise, d.initial, gamma, where, &Y, &m1);
    // True value of the stationary policy: W = EᵀHE + γ A_clᵀ W A_cl, and
    // (I − γ A_clᵀ) ω = Eᵀ h − Eᵀ H̃ e − γ A_clᵀ W c*, with H̃ = H + γ F*ᵀ W F*.
    const Eigen::MatrixXd E = ClosedLoopMap<double>(K);
    const Eigen::VectorXd e = OffsetOf<double>(k, n);
    const Eigen::MatrixXd Acl = d.truth.A + d.truth.B * K;
    const Eigen::MatrixXd W =
        SolveStein<double>(Acl, E.transpose() * reward.H * E, gamma, where + ": true value");
    const Eigen::MatrixXd Ht = reward.H + gamma * F.transpose() * W * F;
    const Eigen::VectorXd rhs =
        E.transpose() * (reward.h - Ht * e) - gamma * Acl.transpose() * (W * d.truth.c);
    const Eigen::VectorXd omega =
        Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd::Identity(n, n) - gamma * Acl.transpose())
            .solve(rhs);
    const Eigen::VectorXd ht = reward.h + gamma * F.transpose() * (omega - W * d.truth.c);
    LocalGainAdjoint(Ht, ht, K, k, Y, m1, 1.0 / (1.0 - gamma), soft, 1.0, &adjoint->K[0], &adjoint->k[0],
                     &adjoint->covariance[0]);
    return ExpectedReward<double>(reward, K, k, noise, Y, m1, 1.0 / (1.0 - gamma));
  }
  if (n + m <= kSmallDim)
    return FiniteReturnWithGainAdjoint<SmallMatrix, SmallVector>(policy, reward, d, adjoint);
  return FiniteReturnWithGainAdjoint<Eigen::MatrixXd, Eigen::VectorXd>(policy, reward, d, adjoint);
}

template double ExactReturn(const SoftLqrPolicy<double>&, const QuadraticReward&, const LinearDeployment&,
                            const std::string&);
template Jet ExactReturn(const SoftLqrPolicy<Jet>&, const QuadraticReward&, const LinearDeployment&,
                         const std::string&);

}  // namespace rdfl
