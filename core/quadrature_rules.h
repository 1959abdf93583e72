#pragma once
// One-dimensional quadrature rules on [−1, 1], the building blocks of the P(w) rules
// (core/pw_spec.h, `--pw-rule`). Each returns nodes ascending and positive weights.
#include <vector>

namespace rdfl {

struct RuleOnInterval {
  std::vector<double> x;  // nodes in [−1, 1], ascending
  std::vector<double> w;  // weights: Σ w_i f(x_i) ≈ ∫ f(x) ρ(x) dx
};

// Gauss–Jacobi with n nodes for the weight ρ(x) = (1 − x)^α (1 + x)^β, α, β > −1: exact
// for polynomials of degree ≤ 2n − 1 (Golub–Welsch: the eigenvalues of the Jacobi matrix
// of the orthogonal polynomials, weights from the first eigenvector components).
// Gauss–Legendre is α = β = 0. Throws InputError for n < 1 or α, β ≤ −1.
RuleOnInterval GaussJacobi(int n, double alpha, double beta);
inline RuleOnInterval GaussLegendre(int n) { return GaussJacobi(n, 0.0, 0.0); }

// Clenshaw–Curtis with n nodes cos(kπ/(n − 1)) (both end points; n = 1: the midpoint
// with weight 2), ρ = 1: exact for polynomials of degree ≤ n − 1, nested (the nodes of
// n = 2^j + 1 are among those of 2^(j+1) + 1).
RuleOnInterval ClenshawCurtis(int n);

}  // namespace rdfl
