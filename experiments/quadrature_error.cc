#include "experiments/quadrature_error.h"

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
  DecisionObjective objective(domain, RdfTerms(q, w_train, 0.0), options);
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
    throw InputError(Cat("--pw-tolerance: must be in (0, 1) (got ", tolerance, ")"));
  if (!HasIntervalFamily(pw.spec))
    throw InputError(Cat("--pw-tolerance: P(w) ", Quoted(pw.spec, 60),
                         " has fixed nodes (points:, simplex:, dirichlet:); the tolerance applies to "
                         "uniform:, beta: and normal: intervals"));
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

}  // namespace rdfl
