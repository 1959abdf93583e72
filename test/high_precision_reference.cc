#include "test/high_precision_reference.h"

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <stdexcept>

namespace rdfl::test {
namespace {

using HP = boost::multiprecision::cpp_bin_float_50;

// Row-major dense matrix over HP.
struct Mat {
  int rows = 0, cols = 0;
  std::vector<HP> a;
  Mat(int r, int c) : rows(r), cols(c), a(static_cast<std::size_t>(r) * c, HP(0)) {}
  HP& operator()(int i, int j) { return a[static_cast<std::size_t>(i) * cols + j]; }
  const HP& operator()(int i, int j) const { return a[static_cast<std::size_t>(i) * cols + j]; }
};
using Vec = std::vector<HP>;

Mat FromDouble(const Eigen::MatrixXd& x) {
  Mat out(static_cast<int>(x.rows()), static_cast<int>(x.cols()));
  for (int i = 0; i < out.rows; ++i)
    for (int j = 0; j < out.cols; ++j) out(i, j) = HP(x(i, j));
  return out;
}

// Solves A x = b (or Aᵀ x = b) by Gaussian elimination with partial pivoting.
Vec Solve(Mat A, Vec b, bool transpose) {
  const int n = A.rows;
  if (transpose) {
    Mat T(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) T(i, j) = A(j, i);
    A = T;
  }
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (abs(A(i, k)) > abs(A(p, k))) p = i;
    if (A(p, k) == 0) throw std::runtime_error("reference: singular system");
    if (p != k) {
      for (int j = 0; j < n; ++j) std::swap(A(k, j), A(p, j));
      std::swap(b[k], b[p]);
    }
    for (int i = k + 1; i < n; ++i) {
      const HP f = A(i, k) / A(k, k);
      if (f == 0) continue;
      for (int j = k; j < n; ++j) A(i, j) -= f * A(k, j);
      b[i] -= f * b[k];
    }
  }
  Vec x(n);
  for (int i = n - 1; i >= 0; --i) {
    HP s = b[i];
    for (int j = i + 1; j < n; ++j) s -= A(i, j) * x[j];
    x[i] = s / A(i, i);
  }
  return x;
}

Vec MatVec(const Mat& A, const Vec& x) {
  Vec y(A.rows, HP(0));
  for (int i = 0; i < A.rows; ++i)
    for (int j = 0; j < A.cols; ++j) y[i] += A(i, j) * x[j];
  return y;
}

// I − γ Π X for X (n·m) × n and π (n·m).
Mat StateSystem(const Mat& X, const Vec& pi, int n, int m, const HP& gamma) {
  Mat A(n, n);
  for (int s = 0; s < n; ++s) {
    A(s, s) = 1;
    for (int a = 0; a < m; ++a)
      for (int t = 0; t < n; ++t) A(s, t) -= gamma * pi[s * m + a] * X(s * m + a, t);
  }
  return A;
}

// π = softmax(Q/τ) per state and V = τ LSE(Q/τ).
void SoftMax(const Vec& Q, int n, int m, const HP& tau, Vec* pi, Vec* V) {
  pi->assign(n * m, HP(0));
  V->assign(n, HP(0));
  for (int s = 0; s < n; ++s) {
    HP top = Q[s * m];
    for (int a = 1; a < m; ++a) top = std::max(top, Q[s * m + a]);
    HP sum = 0;
    for (int a = 0; a < m; ++a) sum += ((*pi)[s * m + a] = exp((Q[s * m + a] - top) / tau));
    for (int a = 0; a < m; ++a) (*pi)[s * m + a] /= sum;
    (*V)[s] = top + tau * log(sum);
  }
}

}  // namespace

ReferenceGradient HighPrecisionDfGradient(const DenseMdp& mdp, const Eigen::VectorXd& theta) {
  const int n = mdp.n, m = mdp.m, rows = n * m, J = static_cast<int>(mdp.kernels.size());
  const HP gamma(mdp.gamma), tau(mdp.tau);
  // The mixture weights and P_θ, ∂P/∂θ_i.
  Vec s(J);
  HP top = HP(theta[0]);
  for (int j = 1; j < J; ++j) top = std::max(top, HP(theta[j]));
  HP sum = 0;
  for (int j = 0; j < J; ++j) sum += (s[j] = exp(HP(theta[j]) - top));
  for (int j = 0; j < J; ++j) s[j] /= sum;
  std::vector<Mat> K;
  for (const auto& k : mdp.kernels) K.push_back(FromDouble(k));
  Mat P(rows, n);
  std::vector<Mat> dP(J, Mat(rows, n));
  for (int j = 0; j < J; ++j)
    for (std::size_t e = 0; e < P.a.size(); ++e) {
      P.a[e] += s[j] * K[j].a[e];
      for (int i = 0; i < J; ++i) dP[i].a[e] += s[j] * ((i == j ? HP(1) : HP(0)) - s[i]) * K[j].a[e];
    }
  const Mat Pt = FromDouble(mdp.P_true);
  Vec R(rows), d0(n);
  for (int e = 0; e < rows; ++e) R[e] = HP(mdp.R[e]);
  for (int t = 0; t < n; ++t) d0[t] = HP(mdp.d0[t]);

  // Newton on V − F(V): the new iterate solves (I − γΠP) δ = F(V) − V.
  ReferenceGradient out;
  Vec V(n, HP(0)), pi, F, Q(rows);
  const HP tolerance("1e-40");
  for (;;) {
    const Vec PV = MatVec(P, V);
    for (int e = 0; e < rows; ++e) Q[e] = R[e] + gamma * PV[e];
    SoftMax(Q, n, m, tau, &pi, &F);
    HP residual = 0, scale = 1;
    Vec r(n);
    for (int t = 0; t < n; ++t) {
      r[t] = F[t] - V[t];
      residual = std::max(residual, HP(abs(r[t])));
      scale = std::max(scale, HP(abs(V[t])));
    }
    if (residual <= tolerance * scale) break;
    if (++out.newton_iterations > 500) throw std::runtime_error("reference: Newton did not converge");
    const Vec delta = Solve(StateSystem(P, pi, n, m, gamma), r, false);
    for (int t = 0; t < n; ++t) V[t] += delta[t];
  }
  // Q*, π* at the fixed point (Q from the last V; the residual is below 1e-40).
  {
    const Vec PV = MatVec(P, V);
    for (int e = 0; e < rows; ++e) Q[e] = R[e] + gamma * PV[e];
    SoftMax(Q, n, m, tau, &pi, &F);
  }
  const Mat A = StateSystem(P, pi, n, m, gamma);
  // The policy in P*: V^π, Q^π, ρ.
  const Mat A_true = StateSystem(Pt, pi, n, m, gamma);
  Vec r_pi(n, HP(0));
  for (int t = 0; t < n; ++t)
    for (int a = 0; a < m; ++a) r_pi[t] += pi[t * m + a] * R[t * m + a];
  const Vec Vpi = Solve(A_true, r_pi, false);
  const Vec rho = Solve(A_true, d0, true);
  const Vec PVpi = MatVec(Pt, Vpi);
  Vec Qpi(rows);
  for (int e = 0; e < rows; ++e) Qpi[e] = R[e] + gamma * PVpi[e];
  HP value = 0;
  for (int t = 0; t < n; ++t) value += d0[t] * Vpi[t];
  out.J = static_cast<double>(value);

  // Forward mode per parameter: dQ = B + γ P A⁻¹ (Π B), then dJ = ρᵀ dΠ Q^π.
  out.gradient.resize(J);
  for (int i = 0; i < J; ++i) {
    Vec B = MatVec(dP[i], V);
    for (auto& b : B) b *= gamma;
    Vec piB(n, HP(0));
    for (int t = 0; t < n; ++t)
      for (int a = 0; a < m; ++a) piB[t] += pi[t * m + a] * B[t * m + a];
    const Vec x = MatVec(P, Solve(A, piB, false));
    Vec dQ(rows);
    for (int e = 0; e < rows; ++e) dQ[e] = B[e] + gamma * x[e];
    HP dJ = 0;
    for (int t = 0; t < n; ++t) {
      HP mean = 0;
      for (int a = 0; a < m; ++a) mean += pi[t * m + a] * dQ[t * m + a];
      for (int a = 0; a < m; ++a)
        dJ += rho[t] * pi[t * m + a] * (dQ[t * m + a] - mean) / tau * Qpi[t * m + a];
    }
    out.gradient[i] = static_cast<double>(dJ);
  }
  return out;
}

}  // namespace rdfl::test
