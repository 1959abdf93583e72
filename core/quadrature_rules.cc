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

}  // namespace rdfl
