#include "experiments/method/quadrature_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/parse.h"
#include "core/stopwatch.h"

namespace rdfl {

QuadratureTerm EvaluateQuadratureTerm(const Domain& domain, PwOptions pw, int points,
                                      const Preference& w_train, const Eigen::VectorXd& theta,
                                      const ObjectiveOptions& options) {
  pw.points = points;
  const Quadrature q = MakeQuadrature(pw, &w_train);
  // λ = 0: the λ J(w_train) term of J_rdf is one preference and has no quadrature error.
  DecisionObjective objective(domain, MakeTerms(ObjectiveKind::kRdf, w_train, q, 0.0), options);
  const Stopwatch watch;
  const ObjectiveValue v = objective.Evaluate(theta, true);
  QuadratureTerm t{points, static_cast<int>(q.points.size()), v.value, v.gradient, watch.Seconds()};
  if (!std::isfinite(t.value) || !t.gradient.allFinite())
    throw NumericalError(Cat("P(w) quadrature: the ", ToString(pw.rule), " rule with ", points,
                             " points per interval gave a non-finite value or gradient"));
  return t;
}

double RelativeDifference(double a, double reference) {
  return std::abs(a - reference) / std::max(std::abs(reference), 1e-300);
}

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  if (reference.size() == 0) return 0.0;
  const double scale = reference.cwiseAbs().maxCoeff();
  return (a - reference).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

int NextLadderPoints(int points) { return std::max(2 * points - 1, points + 1); }

namespace {

// Distances of the three rules as fractions of the finest one's size.
struct LadderDistances {
  double to_next = 0.0, to_finest = 0.0, next_to_finest = 0.0;
};

LadderDistances ValueDistances(const QuadratureTerm& a, const QuadratureTerm& b, const QuadratureTerm& c) {
  const double scale = std::max(std::abs(c.value), 1e-300);
  return {std::abs(a.value - b.value) / scale, std::abs(a.value - c.value) / scale,
          std::abs(b.value - c.value) / scale};
}

LadderDistances GradientDistances(const QuadratureTerm& a, const QuadratureTerm& b, const QuadratureTerm& c,
                                  double gradient_scale) {
  if (c.gradient.size() == 0) return {};
  const double scale = std::max({c.gradient.cwiseAbs().maxCoeff(), gradient_scale, 1e-300});
  auto d = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return (x - y).cwiseAbs().maxCoeff() / scale;
  };
  return {d(a.gradient, b.gradient), d(a.gradient, c.gradient), d(b.gradient, c.gradient)};
}

// Below this relative distance the rules agree to the solver's own accuracy (fixed points
// to 1e-12, gradients to ~1e-11 after the sums): there is nothing left to resolve.
constexpr double kAgreementFloor = 1e-10;

double Estimate(const LadderDistances& d) {
  // Resolved: the finer pair agrees at least three times as well as the coarser one, as
  // it does once the rule converges (the trapezoid's O(n⁻²) gives 4 per doubling, the
  // others more), and the rules agree to better than 10 %. If not, J_w has a feature none
  // of the three rules resolves yet (a policy switch in w narrower than their node
  // spacing: the toy at its default θ, docs/performance.md) and their differences say
  // nothing about the error.
  if (std::max(d.to_next, d.to_finest) <= kAgreementFloor) return std::max(d.to_next, d.to_finest);
  const bool converging = d.next_to_finest <= d.to_next / 3.0;
  const double estimate = std::max(d.to_next, d.to_finest);
  if (!converging || estimate > 0.1) return std::numeric_limits<double>::infinity();
  return estimate;
}

}  // namespace

QuadratureErrorEstimate EstimateFromLadder(const QuadratureTerm& at_n, const QuadratureTerm& next,
                                           const QuadratureTerm& after_next, double gradient_scale) {
  return {Estimate(ValueDistances(at_n, next, after_next)),
          Estimate(GradientDistances(at_n, next, after_next, gradient_scale))};
}

bool HasIntervalFamily(const std::string& spec) {
  const std::string body = spec.substr(0, spec.find(';'));
  for (const std::string& term : Split(body, '+')) {
    const std::string family = Trim(term).substr(0, Trim(term).find(':'));
    if (family == "uniform" || family == "beta" || family == "normal") return true;
  }
  return false;
}

QuadratureChoice ChooseQuadrature(const Domain& domain, const PwOptions& pw, double tolerance,
                                  const Preference& w_train, const Eigen::VectorXd& theta,
                                  const ObjectiveOptions& options, double gradient_scale) {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw InputError(Cat("--pw-tolerance: must be in (0, 1) (got ", RoundTripText(tolerance), ")"));
  if (!HasIntervalFamily(pw.spec))
    throw InputError(Cat("--pw-tolerance: P(w) ", Quoted(pw.spec, 60),
                         " has fixed nodes (points:, simplex:, dirichlet:); the tolerance applies to "
                         "uniform:, beta: and normal: intervals"));
  if (pw.rule == QuadratureRule::kAdaptive)
    return ChooseAdaptiveQuadrature(domain, pw, tolerance, w_train, theta, options, gradient_scale);
  const Stopwatch watch;
  QuadratureChoice choice;
  choice.pw = pw;
  std::vector<QuadratureTerm> ladder;
  auto add = [&](int n) {
    ladder.push_back(EvaluateQuadratureTerm(domain, pw, n, w_train, theta, options));
    choice.ladder.push_back(n);
    choice.solves += ladder.back().nodes;
  };
  add(2);
  add(NextLadderPoints(2));
  for (std::size_t k = 0;; ++k) {
    const int finest = NextLadderPoints(ladder.back().points);
    if (finest > kMaxHighOrderPoints) {
      const double reached =
          EstimateFromLadder(ladder[k], ladder[k + 1], ladder.back(), gradient_scale).Max();
      throw NumericalError(Cat("--pw-tolerance ", tolerance, ": the ", ToString(pw.rule),
                               " rule's estimated error at ", ladder[k].points, " points per interval is ",
                               std::isfinite(reached)
                                   ? Cat("still ", reached)
                                   : std::string("unresolved (the rules disagree: J_w has a "
                                                 "feature narrower than their node spacing)"),
                               ", and the next check would need more than ", kMaxHighOrderPoints,
                               " points; loosen the tolerance or choose another --pw-rule"));
    }
    add(finest);
    const QuadratureErrorEstimate e =
        EstimateFromLadder(ladder[k], ladder[k + 1], ladder[k + 2], gradient_scale);
    if (e.Max() <= tolerance) {
      choice.pw.points = ladder[k].points;
      choice.nodes = ladder[k].nodes;
      choice.estimate = e;
      choice.gradient_norm =
          ladder[k + 2].gradient.size() ? ladder[k + 2].gradient.cwiseAbs().maxCoeff() : 0.0;
      break;
    }
  }
  choice.seconds = watch.Seconds();
  return choice;
}

namespace {

// One piece [a, b] of interval term `term`: the un-normalised sums of c_w J_w (N), of c_w
// (D) and of c_w ∇J_w under the Kronrod (K) and embedded Gauss (G) weights.
struct KronrodPieceSums {
  std::size_t term = 0;
  double a = 0.0, b = 0.0;
  double NK = 0.0, NG = 0.0, DK = 0.0, DG = 0.0;
  Eigen::VectorXd gK, gG;
  int nodes = 0, solves = 0;
};

KronrodPieceSums EvaluatePiece(const Domain& domain, const IntervalFamilyTerm& term, std::size_t index,
                               double a, double b, const Eigen::VectorXd& theta,
                               const ObjectiveOptions& options) {
  KronrodPieceSums s;
  s.term = index;
  s.a = a;
  s.b = b;
  s.gK = s.gG = Eigen::VectorXd::Zero(theta.size());
  const KronrodPiece piece = MakeKronrodPiece(a, b, term.density);
  std::vector<PreferenceTerm> kronrod, gauss;
  std::vector<double> gauss_of_kronrod;  // the Gauss mass of each Kronrod term
  for (std::size_t i = 0; i < piece.w.size(); ++i) {
    if (!std::isfinite(piece.kronrod[i]))
      throw NumericalError(Cat("--pw-rule adaptive: the density is not finite at w = ", piece.w[i][0]));
    if (!(piece.kronrod[i] > 0.0)) continue;  // zero density (a normal's far tail)
    kronrod.push_back({piece.w[i], piece.kronrod[i], "test"});
    gauss_of_kronrod.push_back(piece.gauss[i]);
    if (piece.gauss[i] > 0.0) gauss.push_back({piece.w[i], piece.gauss[i], "test"});
    s.DK += piece.kronrod[i];
    s.DG += piece.gauss[i];
  }
  s.nodes = static_cast<int>(kronrod.size());
  if (kronrod.empty()) return s;
  const ObjectiveValue k = DecisionObjective(domain, kronrod, options).Evaluate(theta, true);
  s.NK = k.value;
  s.gK = k.gradient;
  for (std::size_t i = 0; i < kronrod.size(); ++i) s.NG += gauss_of_kronrod[i] * k.terms[i].J;
  s.solves = static_cast<int>(kronrod.size());
  if (!gauss.empty()) {
    s.gG = DecisionObjective(domain, gauss, options).Evaluate(theta, true).gradient;
    s.solves += static_cast<int>(gauss.size());
  }
  if (!std::isfinite(s.NK) || !std::isfinite(s.NG) || !s.gK.allFinite() || !s.gG.allFinite())
    throw NumericalError(
        Cat("--pw-rule adaptive: the piece [", a, ", ", b, "] gave a non-finite value or gradient"));
  return s;
}

// The pieces' error estimates of the normalised Q = N / D: to first order
// δQ = (δN − Q δD) / D with δ = K − G, for the value and for each gradient component.
struct AdaptiveTotals {
  double value = 0.0;
  Eigen::VectorXd gradient;
  double D = 0.0;
};

AdaptiveTotals Totals(const std::vector<KronrodPieceSums>& pieces) {
  AdaptiveTotals t;
  double N = 0.0;
  t.gradient = Eigen::VectorXd::Zero(pieces.front().gK.size());
  for (const auto& p : pieces) {
    N += p.NK;
    t.D += p.DK;
    t.gradient += p.gK;
  }
  if (!(t.D > 0.0)) throw NumericalError("--pw-rule adaptive: the density has no mass at the Kronrod nodes");
  t.value = N / t.D;
  t.gradient /= t.D;
  return t;
}

double PieceValueError(const KronrodPieceSums& p, const AdaptiveTotals& t) {
  return std::abs((p.NK - p.NG) - t.value * (p.DK - p.DG)) / t.D / std::max(std::abs(t.value), 1e-300);
}

Eigen::VectorXd PieceGradientError(const KronrodPieceSums& p, const AdaptiveTotals& t) {
  return (((p.gK - p.gG) - t.gradient * (p.DK - p.DG)) / t.D).cwiseAbs();
}

}  // namespace

namespace {

// The summed estimate over the pieces, and the piece to bisect next.
struct AdaptiveAssessment {
  QuadratureErrorEstimate estimate;
  std::size_t worst = 0;
  double gradient_norm = 0.0;
};

AdaptiveAssessment Assess(const std::vector<KronrodPieceSums>& pieces, double gradient_scale) {
  const AdaptiveTotals totals = Totals(pieces);
  AdaptiveAssessment out;
  out.gradient_norm = totals.gradient.size() ? totals.gradient.cwiseAbs().maxCoeff() : 0.0;
  const double scale = std::max({out.gradient_norm, gradient_scale, 1e-300});
  Eigen::VectorXd gradient_error = Eigen::VectorXd::Zero(totals.gradient.size());
  double worst_score = -1.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const double v = PieceValueError(pieces[i], totals);
    const Eigen::VectorXd g = PieceGradientError(pieces[i], totals);
    out.estimate.value += v;
    gradient_error += g;
    const double score = std::max(v, g.size() ? g.maxCoeff() / scale : 0.0);
    if (score > worst_score) {
      worst_score = score;
      out.worst = i;
    }
  }
  out.estimate.gradient = gradient_error.size() ? gradient_error.maxCoeff() / scale : 0.0;
  return out;
}

// The pieces of MakeQuadrature's adaptive rule for `pw` (its `pieces`, or `points` equal
// pieces per interval term), evaluated.
std::vector<KronrodPieceSums> EvaluateRulePieces(const Domain& domain, const PwOptions& pw,
                                                 const std::vector<IntervalFamilyTerm>& terms,
                                                 const Eigen::VectorXd& theta,
                                                 const ObjectiveOptions& options) {
  MakeQuadrature(pw);  // validates the pieces against the spec
  std::vector<KronrodPieceSums> pieces;
  for (std::size_t t = 0; t < terms.size(); ++t) {
    std::vector<double> breaks = pw.pieces.empty() ? std::vector<double>{} : pw.pieces[t];
    if (breaks.empty()) {
      for (int i = 0; i < pw.points; ++i)
        breaks.push_back(terms[t].lo + (terms[t].hi - terms[t].lo) * i / pw.points);
      breaks.push_back(terms[t].hi);
    }
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i)
      pieces.push_back(EvaluatePiece(domain, terms[t], t, breaks[i], breaks[i + 1], theta, options));
  }
  return pieces;
}

}  // namespace

AdaptiveEstimate EstimateAdaptive(const Domain& domain, const PwOptions& pw, const Eigen::VectorXd& theta,
                                  const ObjectiveOptions& options, double gradient_scale) {
  if (pw.rule != QuadratureRule::kAdaptive)
    throw InputError(Cat("EstimateAdaptive: needs --pw-rule adaptive (got ", ToString(pw.rule), ")"));
  const std::vector<KronrodPieceSums> pieces =
      EvaluateRulePieces(domain, pw, AdaptiveIntervalTerms(pw), theta, options);
  AdaptiveEstimate out;
  out.estimate = Assess(pieces, gradient_scale).estimate;
  for (const auto& p : pieces) out.solves += p.solves;
  return out;
}

QuadratureChoice ChooseAdaptiveQuadrature(const Domain& domain, const PwOptions& pw, double tolerance,
                                          const Preference& w_train, const Eigen::VectorXd& theta,
                                          const ObjectiveOptions& options, double gradient_scale) {
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw InputError(Cat("--pw-tolerance: must be in (0, 1) (got ", RoundTripText(tolerance), ")"));
  (void)w_train;  // adaptive refuses ;exclude=, the only use of w_train in a spec
  const std::vector<IntervalFamilyTerm> terms = AdaptiveIntervalTerms(pw);
  const Stopwatch watch;
  QuadratureChoice choice;
  choice.pw = pw;
  std::vector<KronrodPieceSums> pieces;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    pieces.push_back(EvaluatePiece(domain, terms[i], i, terms[i].lo, terms[i].hi, theta, options));
    choice.solves += pieces.back().solves;
  }
  for (;;) {
    const AdaptiveAssessment assessed = Assess(pieces, gradient_scale);
    const QuadratureErrorEstimate& e = assessed.estimate;
    const std::size_t worst = assessed.worst;
    if (e.Max() <= tolerance) {
      choice.estimate = e;
      choice.gradient_norm = assessed.gradient_norm;
      break;
    }
    if (static_cast<int>(pieces.size()) + 1 > kMaxAdaptivePieces)
      throw NumericalError(Cat("--pw-tolerance ", tolerance, ": the adaptive rule's estimated error with ",
                               pieces.size(), " pieces is still ", e.Max(),
                               ", and the next bisection would pass ", kMaxAdaptivePieces,
                               " pieces; loosen the tolerance or choose another --pw-rule"));
    // Bisect the worst piece: its halves replace it, in place, so pieces stay in order.
    const KronrodPieceSums old = pieces[worst];
    const double mid = 0.5 * (old.a + old.b);
    const IntervalFamilyTerm& term = terms[old.term];
    pieces[worst] = EvaluatePiece(domain, term, old.term, old.a, mid, theta, options);
    pieces.insert(pieces.begin() + static_cast<std::ptrdiff_t>(worst) + 1,
                  EvaluatePiece(domain, term, old.term, mid, old.b, theta, options));
    choice.solves += pieces[worst].solves + pieces[worst + 1].solves;
  }
  // The chosen pieces as break points per interval term, for MakeQuadrature.
  choice.pw.pieces.assign(terms.size(), {});
  for (const auto& p : pieces) {
    auto& breaks = choice.pw.pieces[p.term];
    if (breaks.empty()) breaks.push_back(p.a);
    breaks.push_back(p.b);
  }
  choice.pieces = static_cast<int>(pieces.size());
  choice.pw.points = choice.pieces;  // reported as the rule's size; MakeQuadrature uses `pieces`
  for (const auto& p : pieces) choice.nodes += p.nodes;
  choice.seconds = watch.Seconds();
  return choice;
}

}  // namespace rdfl
