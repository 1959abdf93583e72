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

// The 15-point Gauss–Kronrod rule (exact to degree 22) with its embedded 7-point Gauss
// rule (exact to degree 13): `gauss_w[i]` is the Gauss weight of kronrod.x[i], 0 at the
// 8 nodes that only Kronrod adds. |K15 − G7| on a piece is the error estimate of
// `--pw-rule adaptive` (QUADPACK's qk15 constants, Piessens et al. 1983). All weights > 0.
struct KronrodPair {
  RuleOnInterval kronrod;
  std::vector<double> gauss_w;
};
const KronrodPair& GaussKronrod15();

// A degree-exact rule on the simplex {x ∈ R^K : x ≥ 0, Σ x = 1} for the Dirichlet
// density ∝ Π x_k^(α_k − 1) (α_k ≥ 1; all 1: uniform), by Stroud's conical product: in
// the collapsed coordinates x_1 = u_1, x_k = (1 − u_1)···(1 − u_{k−1}) u_k, the density
// and the Jacobian are a product of one-dimensional Jacobi weights, integrated by n-point
// Gauss–Jacobi rules. Exact for polynomials of total degree ≤ 2n − 1 against the density;
// n^(K−1) nodes, weights positive and summing to 1. `points` are K-vectors.
struct SimplexRule {
  std::vector<std::vector<double>> points;
  std::vector<double> weights;
};
SimplexRule StroudConicalProduct(int n, const std::vector<double>& alpha);

}  // namespace rdfl
