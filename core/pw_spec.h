#pragma once
// P(w): the distribution of test-time preferences, from a textual spec, turned into
// quadrature points W and weights c_w with Σ c_w = 1 (paper Eq 7, 10).
//
// Grammar (docs/cli.md has examples):
//   spec   := body [";exclude=" ("train" | W ("," W)*)]
//   body   := term ("+" term)*                 union: intervals weighted by length·mass
//   K = 2 (w is the weight of basis r1):
//   term   := "uniform:" LO ":" HI             uniform on [LO, HI], 0 ≤ LO < HI ≤ 1
//           | "beta:" A ":" B [":" LO ":" HI]   Beta(A, B) density (1 ≤ A, B ≤ 500) on [LO, HI]
//           | "normal:" MU ":" SIGMA ":" LO ":" HI   normal density truncated to [LO, HI]
//           | "points:" W ["@" C] ("," W ["@" C])*    explicit points, weights C > 0
//   any K (preferences on the simplex, --bases K):
//           | "simplex:" N                     the uniform lattice {k/N : Σ k = N}
//           | "dirichlet:" A1 "/" … "/" AK ":" N   the lattice weighted by a Dirichlet density
//           | "simplex-gauss:" N               Stroud's conical product of N-point Gauss–Jacobi
//           | "dirichlet-gauss:" A1 "/" … "/" AK ":" N   rules: N^(K−1) points, exact for
//                                              polynomials of degree ≤ 2N − 1 (quadrature_rules.h)
// Interval families take --pw-points points per interval, placed and weighted by --pw-rule:
//   mean       paper Eq 10: evenly spaced, each point 1/|W| of the interval
//   trapezoid  evenly spaced, the end points weighted half (the integral's trapezoid rule)
//   gauss      Gauss–Legendre nodes times the density; for beta: Gauss–Jacobi, whose
//              weights integrate the Beta density exactly (polynomials of degree ≤ 2n − 1)
//   clenshaw-curtis  nodes cos(kπ/(n−1)) (end points included; nested for n = 2^j + 1)
//   adaptive   the 15 Gauss–Kronrod nodes on each piece of the interval, times the density;
//              the pieces are `PwOptions::pieces` (placed by --pw-tolerance's error
//              estimate, experiments/method/quadrature_error.h) or, without them, --pw-points
//              equal pieces. Interval terms only (no points:, no ;exclude=).
// "exclude" removes the training preference (or the listed points) from W.
#include <functional>
#include <string>
#include <vector>

#include "core/preference.h"

namespace rdfl {

enum class QuadratureRule { kMean, kTrapezoid, kGauss, kClenshawCurtis, kAdaptive };
// "mean" | "trapezoid" | "gauss" | "clenshaw-curtis" | "adaptive"
QuadratureRule ParseQuadratureRule(const std::string& text);
std::string ToString(QuadratureRule rule);

struct Quadrature {
  std::vector<Preference> points;
  std::vector<double> weights;  // positive, sum to 1
  std::string description;      // the spec and rule, for output files
};

// The most points per interval the gauss and clenshaw-curtis rules accept.
inline constexpr int kMaxHighOrderPoints = 1000;

struct PwOptions {
  std::string spec = "uniform:0.5:1";
  int points = 11;
  QuadratureRule rule = QuadratureRule::kTrapezoid;
  int bases = 2;  // K, the number of reward bases of the domain
  // adaptive only: for each interval term of the spec, in order, the ascending break
  // points of its pieces, both ends included. Empty: `points` equal pieces per interval.
  std::vector<std::vector<double>> pieces{};
};

// The interval terms of a spec for the adaptive rule: bounds and the un-normalised density
// MakeQuadrature weights its nodes with. Throws InputError naming --pw-rule adaptive when
// the spec has any other term or a modifier.
struct IntervalFamilyTerm {
  double lo = 0.0, hi = 1.0;
  std::function<double(double)> density;
};
std::vector<IntervalFamilyTerm> AdaptiveIntervalTerms(const PwOptions& options);

// The 15 Kronrod nodes of the piece [lo, hi] with their un-normalised masses under the
// Kronrod and (0 where none) the embedded Gauss weights, as MakeQuadrature places them.
struct KronrodPiece {
  std::vector<Preference> w;
  std::vector<double> kronrod, gauss;
};
KronrodPiece MakeKronrodPiece(double lo, double hi, const std::function<double(double)>& density);

// Throws InputError with the accepted grammar when the spec is malformed. `w_train` is
// needed only by ";exclude=train".
Quadrature MakeQuadrature(const PwOptions& options, const Preference* w_train = nullptr);

// The grammar, for error messages and --help.
const char* PwGrammar();

}  // namespace rdfl
