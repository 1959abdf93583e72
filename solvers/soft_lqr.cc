#include "solvers/soft_lqr.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/error.h"
#include "solvers/small_matrix.h"
#include "solvers/stein_equation.h"

namespace rdfl {
namespace {

template <class T>
Eigen::MatrixXd Values(const MatrixX<T>& M) {
  Eigen::MatrixXd out(M.rows(), M.cols());
  for (Eigen::Index i = 0; i < M.size(); ++i) out.data()[i] = ValueOf(M.data()[i]);
  return out;
}

template <class Mat>
double SupNorm(const Mat& M) {
  return M.size() == 0 ? 0.0 : M.cwiseAbs().maxCoeff();
}

double RelativeChange(const Eigen::MatrixXd& next, const Eigen::MatrixXd& previous) {
  return SupNorm(next - previous) / std::max(1.0, SupNorm(next));
}

// M_uu = −Q_uu must be positive definite for the backup's Gaussian to exist.
template <class Mat>
void CheckControlCost(const Mat& Muu, int t, const std::string& where) {
  // Fast path: a Cholesky factor whose pivots are all clearly positive (the message's
  // eigenvalue is computed only on failure).
  const Eigen::LLT<Mat> llt(Muu);
  if (llt.info() == Eigen::Success && Muu.allFinite() &&
      llt.matrixLLT().diagonal().cwiseAbs2().minCoeff() > 1e-12 * std::max(1.0, SupNorm(Muu)))
    return;
  const double lowest = Muu.allFinite() ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(
                                              Eigen::MatrixXd(Muu), Eigen::EigenvaluesOnly)
                                              .eigenvalues()(0)
                                        : std::nan("");
  if (!(lowest > 1e-12 * std::max(1.0, SupNorm(Muu))))
    throw NumericalError(Cat(where, ": soft LQR: control cost not positive definite ",
                             t >= 0 ? Cat("at t = ", t) : std::string("in the stationary (DARE) backup"),
                             ": -Q_uu = H_uu + gamma B'P B has smallest eigenvalue ", lowest,
                             " (the reward must be strictly concave in u)"));
}

template <class T>
MatrixX<T> Stack(const MatrixX<T>& top, const MatrixX<T>& bottom) {
  MatrixX<T> out(top.rows() + bottom.rows(), top.cols());
  out << top, bottom;
  return out;
}

// ρ(A + BK) < 1/√γ: the closed loop of the planned gain is stable at this discount.
template <class T>
void CheckStabilising(const LinearGaussian<T>& model, const MatrixX<T>& K, double gamma,
                      const std::string& where) {
  const double rho = SpectralRadius(Values<T>(model.A + model.B * K));
  if (!(rho * std::sqrt(gamma) < 1.0))
    throw NumericalError(Cat(where, ": DARE has no stabilising solution: spectral radius of A+BK is ", rho,
                             " >= 1/sqrt(gamma) = ", 1.0 / std::sqrt(gamma)));
}

template <class T>
SoftLqrPolicy<T> PlanFinite(const LinearGaussian<T>& model, const QuadraticReward& reward,
                            const SoftLqrOptions& o, const std::string& where) {
  const int n = model.state_dim(), H = o.horizon;
  SoftLqrPolicy<T> policy;
  policy.K.resize(H);
  policy.k.resize(H);
  policy.covariance.resize(H);
  policy.M.resize(H);
  policy.m.resize(H);
  policy.G.resize(H);
  policy.P.resize(H + 1);
  policy.p.resize(H + 1);
  policy.v.resize(H + 1);
  policy.P[H] = MatrixX<T>::Zero(n, n);
  policy.p[H] = VectorX<T>::Zero(n);
  policy.v[H] = T(0);
  for (int t = H - 1; t >= 0; --t) {
    SoftLqrBackup<T> b = SoftLqrStep<T>(model, reward, policy.P[t + 1], policy.p[t + 1], policy.v[t + 1],
                                        o.tau, o.gamma, t, where);
    policy.K[t] = std::move(b.K);
    policy.k[t] = std::move(b.k);
    policy.covariance[t] = std::move(b.covariance);
    policy.M[t] = std::move(b.M);
    policy.m[t] = std::move(b.m);
    policy.G[t] = std::move(b.G);
    policy.P[t] = std::move(b.P);
    policy.p[t] = std::move(b.p);
    policy.v[t] = b.v;
  }
  policy.iterations = H;
  return policy;
}

// Discounted infinite horizon. Riccati iteration converges from P = 0 for any
// stabilisable model but only linearly, at rate γρ(A+BK)² (slow near marginal
// stability); Newton–Kleinman (policy evaluation by a Stein solve, then the improved
// gain) converges quadratically once the gain is stabilising, and its map has zero
// derivative at the root, so forward Jets through it converge with the values.
template <class T>
SoftLqrPolicy<T> PlanDare(const LinearGaussian<T>& model, const QuadraticReward& reward,
                          const SoftLqrOptions& o, const std::string& where) {
  const int n = model.state_dim(), m = model.control_dim();
  MatrixX<T> P = MatrixX<T>::Zero(n, n);
  const VectorX<T> zero_n = VectorX<T>::Zero(n);
  SoftLqrBackup<T> b;
  int iterations = 0;
  double change = 0.0;
  for (;;) {
    b = SoftLqrStep<T>(model, reward, P, zero_n, T(0), o.tau, o.gamma, -1, where);
    change = RelativeChange(Values<T>(b.P), Values<T>(P));
    P = b.P;
    ++iterations;
    if (!std::isfinite(change) || iterations >= o.max_riccati_iterations) {
      throw NumericalError(
          Cat(where, ": DARE has no stabilising solution: the Riccati iteration did not converge in ",
              iterations, " iterations (relative change ", change, ")"));
    }
    if (change <= o.riccati_switch_tolerance) break;
  }
  MatrixX<T> K = b.K;
  const MatrixX<T> H = reward.H.cast<T>();
  bool converged = false;
  int extra = std::is_same<T, double>::value ? 0 : 1;  // one more Newton step settles the derivatives
  for (int it = 0; it < o.max_newton_iterations; ++it) {
    CheckStabilising<T>(model, K, o.gamma, where);
    const MatrixX<T> Acl = model.A + model.B * K;
    const MatrixX<T> E = Stack<T>(MatrixX<T>::Identity(n, n), K);
    const MatrixX<T> Q = E.transpose() * H * E;
    MatrixX<T> next = SolveStein<T>(Acl, Q, o.gamma, where + ": DARE Newton step");
    next = (next + next.transpose()) * T(0.5);
    change = RelativeChange(Values<T>(next), Values<T>(P));
    P = next;
    ++iterations;
    K = SoftLqrStep<T>(model, reward, P, zero_n, T(0), o.tau, o.gamma, -1, where).K;
    if (change <= o.dare_tolerance && extra-- <= 0) {
      converged = true;
      break;
    }
  }
  if (!converged)
    throw NumericalError(Cat(where, ": DARE has no stabilising solution: Newton-Kleinman did not reach ",
                             o.dare_tolerance, " in ", o.max_newton_iterations, " steps (relative change ",
                             change, ")"));
  CheckStabilising<T>(model, K, o.gamma, where);
  // p solves p = Eᵀ(h + γ Fᵀ(p − P c)), i.e. (I − γ A_clᵀ) p = Eᵀ h − γ A_clᵀ P c.
  const MatrixX<T> Acl = model.A + model.B * K;
  const MatrixX<T> E = Stack<T>(MatrixX<T>::Identity(n, n), K);
  const VectorX<T> rhs = E.transpose() * reward.h.cast<T>() - T(o.gamma) * Acl.transpose() * (P * model.c);
  const MatrixX<T> system = MatrixX<T>::Identity(n, n) - T(o.gamma) * Acl.transpose();
  const VectorX<T> p = Eigen::PartialPivLU<MatrixX<T>>(system).solve(rhs);
  SoftLqrBackup<T> last = SoftLqrStep<T>(model, reward, P, p, T(0), o.tau, o.gamma, -1, where);
  SoftLqrPolicy<T> policy;
  policy.stationary = true;
  policy.residual = RelativeChange(Values<T>(last.P), Values<T>(P));
  policy.iterations = iterations;
  policy.K = {last.K};
  policy.k = {last.k};
  policy.covariance = {last.covariance};
  policy.M = {last.M};
  policy.m = {last.m};
  policy.G = {last.G};
  policy.P = {P};
  policy.p = {p};
  policy.v = {last.v / T(1.0 - o.gamma)};  // v = a + γ v with a the constant of one backup from v = 0
  (void)m;
  return policy;
}

}  // namespace

void SoftLqrOptions::Validate() const {
  if (!(tau >= 0) || !std::isfinite(tau))
    throw InputError(Cat("soft LQR: tau must be >= 0 and finite (got ", tau, ")"));
  if (!(gamma > 0 && gamma <= 1))
    throw InputError(Cat("soft LQR: gamma must be in (0, 1] (got ", gamma, ")"));
  if (horizon < 0)
    throw InputError(Cat("soft LQR: horizon must be >= 0, 0 for the discounted DARE (got ", horizon, ")"));
  if (horizon == 0 && !(gamma < 1))
    throw InputError(Cat("soft LQR: horizon 0 (discounted DARE) needs gamma < 1 (got ", gamma, ")"));
  if (max_riccati_iterations < 1 || max_newton_iterations < 1)
    throw InputError("soft LQR: max_riccati_iterations and max_newton_iterations must be >= 1");
  if (!(riccati_switch_tolerance > 0) || !(dare_tolerance > 0))
    throw InputError("soft LQR: riccati_switch_tolerance and dare_tolerance must be > 0");
}

namespace {

// The backup over the workspace types Mat, Vec (of scalar T) for its temporaries; the
// outputs are SoftLqrBackup's own matrices.
template <class T, class Mat, class Vec>
SoftLqrBackup<T> Backup(const LinearGaussian<T>& model, const QuadraticReward& reward, const MatrixX<T>& P,
                        const VectorX<T>& p, const T& v, double tau, double gamma, int t,
                        const std::string& where) {
  const int n = model.state_dim(), m = model.control_dim();
  Mat F(n, n + m);
  F << model.A, model.B;
  // Q(z) = −½ zᵀ M z + mᵀ z + q0 with M = H + γ FᵀPF, m = h + γ Fᵀ(p − P c).
  // Products of these small matrices are coefficient-based (lazyProduct): Eigen's GEMM
  // path packs its operands, which costs more than the product at n + m ≈ 10.
  SoftLqrBackup<T> out;
  const Mat PF = P.lazyProduct(F);
  AssignSymmetricProduct(F.transpose(), PF, &out.M);  // FᵀPF (P symmetric)
  out.M = reward.H.cast<T>() + T(gamma) * out.M;
  const MatrixX<T>& M = out.M;
  const Vec Pc = P * model.c;
  out.m = reward.h.cast<T>() + T(gamma) * (F.transpose() * (p - Pc));
  const VectorX<T>& mv = out.m;
  const Mat Muu = M.bottomRightCorner(m, m);
  if constexpr (std::is_same<T, double>::value)
    CheckControlCost(Muu, t, where);
  else
    CheckControlCost(Values<T>(Muu), t, where);
  const Eigen::LLT<Mat> llt(Muu);
  out.G = llt.solve(Mat::Identity(m, m));
  out.G = (out.G + out.G.transpose()).eval() * T(0.5);
  const MatrixX<T>& G = out.G;
  out.K = -G.lazyProduct(M.bottomLeftCorner(m, n));
  out.k = G * mv.tail(m);
  out.covariance = T(tau) * G;
  const Mat Praw = M.topLeftCorner(n, n) + M.topRightCorner(n, m).lazyProduct(out.K);
  out.P = (Praw + Praw.transpose()) * T(0.5);
  out.p = mv.head(n) + out.K.transpose() * mv.tail(m);
  // tr(P Σ) = Σ_ij P_ij Σ_ji: n² products, not the n³ of forming P Σ.
  const T trace_P_Sigma = P.cwiseProduct(model.Sigma.transpose()).sum();
  const T q0 =
      T(reward.r0) + T(gamma) * (T(-0.5) * model.c.dot(Pc) - T(0.5) * trace_P_Sigma + p.dot(model.c) + v);
  out.v = q0 + T(0.5) * mv.tail(m).dot(out.k);
  if (tau > 0) {
    // τ log ∫ exp(Q/τ) du = max_u Q + (τ/2)(m log(2πτ) − log det M_uu).
    T logdet(0);
    for (int i = 0; i < m; ++i) logdet += T(2.0) * log(llt.matrixL()(i, i));
    out.v += T(0.5 * tau) * (T(m * std::log(2.0 * M_PI * tau)) - logdet);
  }
  return out;
}

}  // namespace

template <class T>
SoftLqrBackup<T> SoftLqrStep(const LinearGaussian<T>& model, const QuadraticReward& reward,
                             const MatrixX<T>& P, const VectorX<T>& p, const T& v, double tau, double gamma,
                             int t, const std::string& where) {
  if constexpr (std::is_same<T, double>::value)
    if (model.state_dim() + model.control_dim() <= kSmallDim)
      return Backup<double, SmallMatrix, SmallVector>(model, reward, P, p, v, tau, gamma, t, where);
  return Backup<T, MatrixX<T>, VectorX<T>>(model, reward, P, p, v, tau, gamma, t, where);
}

template <class T>
SoftLqrPolicy<T> PlanSoftLqr(const LinearGaussian<T>& model, const QuadraticReward& reward,
                             const SoftLqrOptions& options, const std::string& where) {
  options.Validate();
  reward.Validate(model.state_dim(), model.control_dim(), where + ": reward");
  if (model.B.rows() != model.A.rows() || model.c.size() != model.A.rows())
    throw InputError(Cat(where, ": model shapes do not match (A ", model.A.rows(), "x", model.A.cols(),
                         ", B ", model.B.rows(), "x", model.B.cols(), ", c ", model.c.size(), ")"));
  return options.horizon > 0 ? PlanFinite<T>(model, reward, options, where)
                             : PlanDare<T>(model, reward, options, where);
}

double DareResidual(const LinearGaussian<double>& model, const QuadraticReward& reward,
                    const Eigen::MatrixXd& P, double gamma) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.state_dim());
  const SoftLqrBackup<double> b =
      SoftLqrStep<double>(model, reward, P, zero, 0.0, 0.0, gamma, -1, "DARE residual");
  return RelativeChange(b.P, P);
}

#define RDFL_SOFT_LQR_INSTANTIATE(T)                                                                         \
  template SoftLqrBackup<T> SoftLqrStep(const LinearGaussian<T>&, const QuadraticReward&, const MatrixX<T>&, \
                                        const VectorX<T>&, const T&, double, double, int,                    \
                                        const std::string&);                                                 \
  template SoftLqrPolicy<T> PlanSoftLqr(const LinearGaussian<T>&, const QuadraticReward&,                    \
                                        const SoftLqrOptions&, const std::string&);
RDFL_SOFT_LQR_INSTANTIATE(double)
RDFL_SOFT_LQR_INSTANTIATE(Jet)
#undef RDFL_SOFT_LQR_INSTANTIATE

}  // namespace rdfl
