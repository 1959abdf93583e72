#pragma once
// The quadrature error of the P(w) term of the RDF objective, ∫ J_w dP(w) (paper Eq 7,
// discretised as Eq 10), and the node count that meets a tolerance (`--pw-tolerance`).
//
// The error of a rule with n points per interval is estimated by comparing it with the
// same rule at the next two counts of the ladder n → 2n − 1 (2, 3, 5, 9, 17, 33, …; the
// nodes are nested for clenshaw-curtis and trapezoid):
//   E(n) = max(‖Q_n − Q_{2n−1}‖, ‖Q_n − Q_{4n−3}‖),
// relative to the finest of the three, for the value and (sup norm) for the gradient.
// One comparison alone is fooled when both rules miss the same feature of J_w (a sharp
// policy switch in w that neither resolves, so both are wrong by about the same amount);
// so the estimate is given only once the ladder is seen to converge — the finer pair
// agreeing at least three times as well as the coarser pair, and all three within 10 % —
// and is +∞ ("unresolved") before
// (docs/performance.md, "Quadrature error estimates").
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/pw_spec.h"
#include "experiments/method/objective.h"

namespace rdfl {

// The P(w) term (λ = 0) and its gradient under one rule and node count.
struct QuadratureTerm {
  int points = 0;  // per interval
  int nodes = 0;   // preference points in all (after merging shared end points)
  double value = 0.0;
  Eigen::VectorXd gradient;
  double seconds = 0.0;
};

QuadratureTerm EvaluateQuadratureTerm(const Domain& domain, PwOptions pw, int points,
                                      const Preference& w_train, const Eigen::VectorXd& theta,
                                      const ObjectiveOptions& options);

// |a − b| / |b| and ‖a − b‖∞ / ‖b‖∞ (denominators floored at 1e-300).
double RelativeDifference(double a, double reference);
double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& reference);

struct QuadratureErrorEstimate {
  double value = 0.0;     // estimated relative error of the P(w) term (+∞: unresolved)
  double gradient = 0.0;  // estimated relative error (sup norm) of its gradient (+∞: unresolved)
  double Max() const { return std::max(value, gradient); }
};

// The next count of the ladder: 2n − 1 (at least n + 1).
int NextLadderPoints(int points);

// E(n) from the rule at n and its two ladder successors (see the header comment). The
// gradient's differences are relative to max(‖∇Q_finest‖∞, gradient_scale): near an
// optimum the gradient itself tends to 0 and an error relative to it alone would ask for
// ever more nodes, so training passes the gradient's size at its start (training.h).
QuadratureErrorEstimate EstimateFromLadder(const QuadratureTerm& at_n, const QuadratureTerm& next,
                                           const QuadratureTerm& after_next, double gradient_scale = 0.0);

// True when the spec has an interval family (uniform, beta, normal) whose nodes
// --pw-points and --pw-rule place; points:, simplex: and dirichlet: have fixed nodes.
bool HasIntervalFamily(const std::string& spec);

struct QuadratureChoice {
  PwOptions pw;  // the input with `points` set to the chosen count (adaptive: `pieces` set)
  int nodes = 0;
  QuadratureErrorEstimate estimate;
  std::vector<int> ladder;     // the counts evaluated, in order (adaptive: none)
  int pieces = 0;              // adaptive: the pieces of all intervals (15 nodes each)
  int solves = 0;              // preference solves spent choosing (Σ nodes over the ladder)
  double gradient_norm = 0.0;  // ‖∇‖∞ of the P(w) term under the finest rule evaluated
  double seconds = 0.0;
};

// The smallest count of the ladder 2, 3, 5, 9, … whose estimated relative error of value
// and gradient is ≤ `tolerance` (`pw.points` is ignored). Throws InputError if the spec has
// no interval family, or NumericalError naming the rule and the estimate reached when the
// ladder's finest rule would pass kMaxHighOrderPoints first.
// pw.rule == adaptive: ChooseAdaptiveQuadrature instead.
QuadratureChoice ChooseQuadrature(const Domain& domain, const PwOptions& pw, double tolerance,
                                  const Preference& w_train, const Eigen::VectorXd& theta,
                                  const ObjectiveOptions& options, double gradient_scale = 0.0);

// --pw-rule adaptive (globally adaptive Gauss–Kronrod, as QUADPACK's qag): start from one
// piece per interval term (`pw.points` and `pw.pieces` are ignored); on each piece the
// 15-point Kronrod rule K and its embedded 7-point Gauss rule G give the piece's error
// estimate |K − G| of the normalised term Σ c_w J_w / Σ c_w, for the value and (per
// component) the gradient; bisect the piece with the largest estimate until the summed
// estimates, relative as in EstimateFromLadder (the gradient's to max(‖∇Q‖∞,
// gradient_scale)), are ≤ `tolerance`. The P(w) term is Q = K summed over the pieces.
// The values of G come from K's solves; its gradient needs a second evaluation on the 7
// Gauss nodes (the objective returns one summed gradient), so a piece costs 22 solves.
// Throws NumericalError naming the rule and the estimate reached when the next bisection
// would pass kMaxAdaptivePieces.
inline constexpr int kMaxAdaptivePieces = 64;
QuadratureChoice ChooseAdaptiveQuadrature(const Domain& domain, const PwOptions& pw, double tolerance,
                                          const Preference& w_train, const Eigen::VectorXd& theta,
                                          const ObjectiveOptions& options, double gradient_scale = 0.0);

// The summed |K15 − G7| estimate of MakeQuadrature's adaptive rule for `pw` as it stands
// (its `pieces`, or `points` equal pieces), without bisecting: `rdfl bench` without
// --pw-tolerance. `solves`: the preference solves it took (22 per piece).
struct AdaptiveEstimate {
  QuadratureErrorEstimate estimate;
  int solves = 0;
};
AdaptiveEstimate EstimateAdaptive(const Domain& domain, const PwOptions& pw, const Eigen::VectorXd& theta,
                                  const ObjectiveOptions& options, double gradient_scale = 0.0);

}  // namespace rdfl
