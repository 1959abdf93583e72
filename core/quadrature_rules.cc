#include "core/quadrature_rules.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rdfl {

RuleOnInterval GaussJacobi(int n, double alpha, double beta) {
  if (n < 1) throw InputError(Cat("Gauss-Jacobi: the number of nodes must be >= 1 (got ", n, ")"));
  if (!(alpha > -1.0) || !(beta > -1.0))
    throw InputError(
        Cat("Gauss-Jacobi: the exponents must be > -1 (got alpha ", alpha, ", beta ", beta, ")"));
  // The three-term recurrence of the monic Jacobi polynomials: diagonal a_k, off-diagonal
  // sqrt(b_k) (Golub & Welsch 1969; the closed forms of e.g. Gautschi, "Orthogonal
  // Polynomials", Table 1.1).
  const double ab = alpha + beta;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    const double s = 2.0 * k + ab;
    J(k, k) = k == 0 ? (beta - alpha) / (ab + 2.0) : (beta * beta - alpha * alpha) / (s * (s + 2.0));
    if (k + 1 < n) {
      const double m = k + 1.0, t = 2.0 * m + ab;
      const double b = 4.0 * m * (m + alpha) * (m + beta) * (m + ab) / (t * t * (t + 1.0) * (t - 1.0));
      J(k, k + 1) = J(k + 1, k) = std::sqrt(b);
    }
  }
  // μ0 = ∫ ρ = 2^(α+β+1) Γ(α+1) Γ(β+1) / Γ(α+β+2), through lgamma to stay finite.
  const double mu0 = std::exp((ab + 1.0) * std::log(2.0) + std::lgamma(alpha + 1.0) +
                              std::lgamma(beta + 1.0) - std::lgamma(ab + 2.0));
  RuleOnInterval rule;
  if (n == 1) {
    rule.x = {J(0, 0)};
    rule.w = {mu0};
    return rule;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J);
  if (eig.info() != Eigen::Success)
    throw NumericalError(Cat("Gauss-Jacobi: the eigensolver failed for n = ", n));
  for (int i = 0; i < n; ++i) {  // eigenvalues come ascending
    rule.x.push_back(std::clamp(eig.eigenvalues()[i], -1.0, 1.0));
    const double v = eig.eigenvectors()(0, i);
    rule.w.push_back(mu0 * v * v);
  }
  return rule;
}

RuleOnInterval ClenshawCurtis(int n) {
  if (n < 1) throw InputError(Cat("Clenshaw-Curtis: the number of nodes must be >= 1 (got ", n, ")"));
  RuleOnInterval rule;
  if (n == 1) {
    rule.x = {0.0};
    rule.w = {2.0};
    return rule;
  }
  // Trefethen, "Spectral Methods in MATLAB", clencurt.m: nodes x_k = cos(kπ/N), N = n − 1,
  // listed here from −1 to 1.
  const int N = n - 1;
  const double pi = std::acos(-1.0);
  std::vector<double> x(n), w(n, 0.0);
  for (int k = 0; k <= N; ++k) x[k] = std::cos(pi * k / N);
  std::vector<double> v(N - 1, 1.0);  // interior accumulators
  if (N % 2 == 0) {
    w[0] = w[N] = 1.0 / (N * N - 1.0);
    for (int j = 1; j < N / 2; ++j)
      for (int k = 1; k < N; ++k) v[k - 1] -= 2.0 * std::cos(2.0 * j * pi * k / N) / (4.0 * j * j - 1.0);
    for (int k = 1; k < N; ++k) v[k - 1] -= std::cos(N * pi * k / N) / (N * N - 1.0);
  } else {
    w[0] = w[N] = 1.0 / (static_cast<double>(N) * N);
    for (int j = 1; j <= (N - 1) / 2; ++j)
      for (int k = 1; k < N; ++k) v[k - 1] -= 2.0 * std::cos(2.0 * j * pi * k / N) / (4.0 * j * j - 1.0);
  }
  for (int k = 1; k < N; ++k) w[k] = 2.0 * v[k - 1] / N;
  // Ascending order, with the end points exactly ±1 (cos rounds).
  for (int k = N; k >= 0; --k) {
    rule.x.push_back(k == N ? -1.0 : k == 0 ? 1.0 : x[k]);
    rule.w.push_back(w[k]);
  }
  return rule;
}

const KronrodPair& GaussKronrod15() {
  static const KronrodPair pair = [] {
    // QUADPACK qk15: the non-negative Kronrod nodes, descending, then their weights; the
    // Gauss weights belong to the nodes of odd index (0.949…, 0.741…, 0.405…, 0).
    const double xgk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                           0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                           0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                           0.207784955007898467600689403773245, 0.0};
    const double wgk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                           0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                           0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                           0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
    const double wg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                          0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
    KronrodPair p;
    auto gauss = [&](int k) { return k % 2 == 1 ? wg[k / 2] : 0.0; };
    for (int k = 0; k < 8; ++k) {  // −x ascending
      p.kronrod.x.push_back(-xgk[k]);
      p.kronrod.w.push_back(wgk[k]);
      p.gauss_w.push_back(gauss(k));
    }
    for (int k = 6; k >= 0; --k) {
      p.kronrod.x.push_back(xgk[k]);
      p.kronrod.w.push_back(wgk[k]);
      p.gauss_w.push_back(gauss(k));
    }
    return p;
  }();
  return pair;
}

SimplexRule StroudConicalProduct(int n, const std::vector<double>& alpha) {
  const int K = static_cast<int>(alpha.size());
  if (K < 2) throw InputError(Cat("simplex rule: needs K >= 2 components (got ", K, ")"));
  if (n < 1) throw InputError(Cat("simplex rule: the number of nodes per axis must be >= 1 (got ", n, ")"));
  for (double a : alpha)
    if (!(a >= 1.0 && std::isfinite(a)))
      throw InputError(
          Cat("simplex rule: the Dirichlet concentrations must be finite and >= 1 (got ", a, ")"));
  // Collapsed coordinate u_j ∈ [0, 1] (j < K − 1) carries the weight u^(α_j − 1)
  // (1 − u)^(Σ_{k>j} α_k − 1): the density's own factors plus the Jacobian's (1 − u_j)^(K−2−j).
  // On x = 2u − 1 that is Gauss–Jacobi with (1 − x)^(Σ_{k>j} α_k − 1) (1 + x)^(α_j − 1).
  std::vector<RuleOnInterval> axes;
  double tail = 0.0;
  for (int k = 1; k < K; ++k) tail += alpha[k];
  for (int j = 0; j + 1 < K; ++j) {
    axes.push_back(GaussJacobi(n, tail - 1.0, alpha[j] - 1.0));
    tail -= alpha[j + 1];
  }
  SimplexRule rule;
  std::vector<int> index(K - 1, 0);
  double total = 0.0;
  for (;;) {
    std::vector<double> x(K);
    double left = 1.0, weight = 1.0;
    for (int j = 0; j + 1 < K; ++j) {
      const double u = std::clamp(0.5 * (axes[j].x[index[j]] + 1.0), 0.0, 1.0);
      x[j] = left * u;
      left *= 1.0 - u;
      weight *= axes[j].w[index[j]];
    }
    x[K - 1] = left;
    rule.points.push_back(std::move(x));
    rule.weights.push_back(weight);
    total += weight;
    int j = 0;
    while (j < K - 1 && ++index[j] == n) index[j++] = 0;
    if (j == K - 1) break;
  }
  // Each axis rule integrates its weight's mass exactly, so the sum is the density's total
  // mass and dividing by it makes the weights a probability measure.
  for (double& w : rule.weights) w /= total;
  return rule;
}

}  // namespace rdfl
