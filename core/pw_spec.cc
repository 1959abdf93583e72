#include "core/pw_spec.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

const char* PwGrammar() {
  return "accepted: uniform:LO:HI (0 <= LO < HI <= 1) | points:W[@C],W[@C],... (W in [0,1], C > 0), "
         "terms joined by '+'";
}

QuadratureRule ParseQuadratureRule(const std::string& text) {
  if (text == "mean") return QuadratureRule::kMean;
  if (text == "trapezoid") return QuadratureRule::kTrapezoid;
  throw InputError(Cat("--pw-rule: unknown rule '", text, "' (accepted: mean, trapezoid)"));
}

std::string ToString(QuadratureRule rule) {
  return rule == QuadratureRule::kMean ? "mean" : "trapezoid";
}

namespace {

struct WeightedPoints {
  std::vector<double> w;
  std::vector<double> c;  // un-normalised mass of each point
};

[[noreturn]] void Bad(const std::string& spec, const std::string& why) {
  throw InputError(Cat("--pw '", spec, "': ", why, "; ", PwGrammar()));
}

WeightedPoints UniformTerm(const std::string& spec, const std::vector<std::string>& f,
                           const PwOptions& options) {
  if (f.size() != 3) Bad(spec, "uniform takes two bounds, uniform:LO:HI");
  const double lo = ParseDouble(f[1], "--pw uniform LO");
  const double hi = ParseDouble(f[2], "--pw uniform HI");
  if (lo < 0.0 || hi > 1.0) Bad(spec, "bounds must lie in [0, 1]");
  if (!(lo < hi)) Bad(spec, "empty interval (need LO < HI)");
  const int k = options.points;
  WeightedPoints out;
  const double length = hi - lo;
  if (k == 1) {
    out.w = {0.5 * (lo + hi)};
    out.c = {length};
    return out;
  }
  for (int i = 0; i < k; ++i) {
    out.w.push_back(lo + length * i / (k - 1));
    double c = length / (options.rule == QuadratureRule::kMean ? k : (k - 1));
    if (options.rule == QuadratureRule::kTrapezoid && (i == 0 || i == k - 1)) c *= 0.5;
    out.c.push_back(c);
  }
  return out;
}

WeightedPoints PointsTerm(const std::string& spec, const std::string& body) {
  WeightedPoints out;
  if (Trim(body).empty()) Bad(spec, "points: needs at least one point");
  for (const auto& item : Split(body, ',')) {
    const auto parts = Split(item, '@');
    if (parts.size() > 2) Bad(spec, Cat("point '", item, "' has more than one '@'"));
    const double w = ParseDouble(parts[0], "--pw points W");
    const double c = parts.size() == 2 ? ParseDouble(parts[1], "--pw points weight C") : 1.0;
    if (w < 0.0 || w > 1.0) Bad(spec, Cat("point ", w, " lies outside [0, 1]"));
    if (!(c > 0.0)) Bad(spec, Cat("weight ", c, " must be > 0"));
    out.w.push_back(w);
    out.c.push_back(c);
  }
  return out;
}

}  // namespace

Quadrature MakeQuadrature(const PwOptions& options) {
  if (options.points < 1 || options.points > 100000)
    throw InputError(Cat("--pw-points: must be in [1, 100000] (got ", options.points, ")"));
  const std::string& spec = options.spec;
  if (Trim(spec).empty()) Bad(spec, "empty spec");
  WeightedPoints all;
  for (const auto& raw_term : Split(spec, '+')) {
    const std::string term = Trim(raw_term);
    const auto colon = term.find(':');
    const std::string family = term.substr(0, colon);
    WeightedPoints part;
    if (family == "uniform") {
      part = UniformTerm(spec, Split(term, ':'), options);
    } else if (family == "points") {
      if (colon == std::string::npos) Bad(spec, "points needs a list, points:W[@C],...");
      part = PointsTerm(spec, term.substr(colon + 1));
    } else {
      Bad(spec, Cat("unknown family '", family, "'"));
    }
    all.w.insert(all.w.end(), part.w.begin(), part.w.end());
    all.c.insert(all.c.end(), part.c.begin(), part.c.end());
  }
  const double total = std::accumulate(all.c.begin(), all.c.end(), 0.0);
  Quadrature q;
  for (std::size_t i = 0; i < all.w.size(); ++i) {
    q.points.push_back(PreferenceFromScalar(all.w[i]));
    q.weights.push_back(all.c[i] / total);
  }
  q.description = Cat(spec, " (", ToString(options.rule), ", ", options.points, " points per interval)");
  return q;
}

}  // namespace rdfl
