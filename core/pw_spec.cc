#include "core/pw_spec.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <optional>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/quadrature_rules.h"

namespace rdfl {

const char* PwGrammar() {
  return "accepted: uniform:LO:HI | beta:A:B[:LO:HI] (1 <= A, B <= 500) | normal:MU:SIGMA:LO:HI | "
         "points:W[@C],... (C > 0) | simplex:N | dirichlet:A1/.../AK:N | simplex-gauss:N | "
         "dirichlet-gauss:A1/.../AK:N, with 0 <= LO < HI <= 1 and W in "
         "[0,1], "
         "terms joined by '+', optionally ';exclude=train' or ';exclude=W,...'";
}

constexpr EnumName<QuadratureRule> kQuadratureRuleNames[] = {
    {QuadratureRule::kMean, "mean"},
    {QuadratureRule::kTrapezoid, "trapezoid"},
    {QuadratureRule::kGauss, "gauss"},
    {QuadratureRule::kClenshawCurtis, "clenshaw-curtis"},
    {QuadratureRule::kAdaptive, "adaptive"}};

QuadratureRule ParseQuadratureRule(const std::string& text) {
  return ParseEnum(text, kQuadratureRuleNames, "--pw-rule", "rule");
}
std::string ToString(QuadratureRule rule) { return EnumToString(rule, kQuadratureRuleNames); }

namespace {

struct WeightedPoints {
  std::vector<Preference> w;
  std::vector<double> c;  // un-normalised mass of each point
  void Append(const WeightedPoints& o) {
    w.insert(w.end(), o.w.begin(), o.w.end());
    c.insert(c.end(), o.c.begin(), o.c.end());
  }
};

// More points than this would take minutes per gradient and gigabytes; refuse early.
constexpr std::size_t kMaxPoints = 200000;
// The largest Beta/Dirichlet parameter a spec may give. Gauss–Jacobi builds its Jacobi
// matrix from α², β² (quadrature_rules.cc): at A = 1e308 that overflowed into "the
// eigensolver failed"; up to this bound every rule integrates the density (the moments are
// checked in trust_input_test.cc). The densities are un-normalised, u^(A−1)(1−u)^(B−1), and
// peak near 2^−(A+B−2): at A + B <= 1000 that stays a normal double under every rule, and a
// Beta(500, 500) is already a spike of standard deviation 0.016.
constexpr double kMaxConcentration = 500.0;

[[noreturn]] void Bad(const std::string& spec, const std::string& why) {
  throw InputError(Cat("--pw ", Quoted(spec), ": ", why, "; ", PwGrammar()));
}

double Num(const std::string& text, const std::string& spec, const std::string& field) {
  try {
    return ParseDouble(text, Cat("--pw ", field));
  } catch (const InputError&) {
    Bad(spec, Cat(field, " must be a number (got ", Quoted(text, 40), ")"));
  }
}

void CheckInterval(const std::string& spec, double lo, double hi) {
  if (lo < 0.0 || hi > 1.0) Bad(spec, "bounds must lie in [0, 1]");
  if (!(lo < hi)) Bad(spec, "empty interval (need LO < HI)");
}

// A rule on [−1, 1] mapped to [lo, hi]: c_i = (hi − lo)/2 · v_i · density(w_i). The end
// points map to lo and hi exactly (PreferenceFromScalar(1 + 2e-16) would be negative).
WeightedPoints MappedRule(double lo, double hi, const RuleOnInterval& rule,
                          const std::function<double(double)>& density) {
  WeightedPoints out;
  const double half = 0.5 * (hi - lo);
  for (std::size_t i = 0; i < rule.x.size(); ++i) {
    const double x = rule.x[i];
    const double w = x <= -1.0 ? lo : x >= 1.0 ? hi : std::clamp(lo + half * (x + 1.0), lo, hi);
    out.w.push_back(PreferenceFromScalar(w));
    out.c.push_back(half * rule.w[i] * density(w));
  }
  return out;
}

// The rule's points on [lo, hi] with its weights times density(w), the interval's total
// mass being (hi − lo) for the uniform density. `jacobi` (beta only): the density is
// ((w−lo)/(hi−lo))^(A−1) ((hi−w)/(hi−lo))^(B−1), which Gauss–Jacobi weights carry exactly.
struct JacobiDensity {
  double a = 1.0, b = 1.0;
};
WeightedPoints IntervalTerm(double lo, double hi, const PwOptions& options,
                            const std::function<double(double)>& density,
                            const JacobiDensity* jacobi = nullptr) {
  if (options.rule == QuadratureRule::kGauss) {
    if (!jacobi) return MappedRule(lo, hi, GaussLegendre(options.points), density);
    // ∫ u^(A−1) (1−u)^(B−1) dw with x = 2u − 1: (1 − x) = 2(1 − u), (1 + x) = 2u, so
    // α = B − 1, β = A − 1 and the Jacobi weights carry a factor 2^(α+β) too many.
    const double alpha = jacobi->b - 1.0, beta = jacobi->a - 1.0;
    const double scale = std::pow(2.0, -(alpha + beta));
    return MappedRule(lo, hi, GaussJacobi(options.points, alpha, beta), [scale](double) { return scale; });
  }
  if (options.rule == QuadratureRule::kClenshawCurtis)
    return MappedRule(lo, hi, ClenshawCurtis(options.points), density);
  WeightedPoints out;
  const int k = options.points;
  const double length = hi - lo;
  for (int i = 0; i < k; ++i) {
    // The last point is `hi` exactly: lo + length·(k−1)/(k−1) may round above 1, and
    // PreferenceFromScalar(1 + 2e-16) has a negative weight (found by fuzz_pw_spec).
    const double w = k == 1 ? 0.5 * (lo + hi) : i == k - 1 ? hi : lo + length * i / (k - 1);
    double c = k == 1 ? length : length / (options.rule == QuadratureRule::kMean ? k : (k - 1));
    if (k > 1 && options.rule == QuadratureRule::kTrapezoid && (i == 0 || i == k - 1)) c *= 0.5;
    out.w.push_back(PreferenceFromScalar(w));
    out.c.push_back(c * density(w));
  }
  return out;
}

WeightedPoints PointsTerm(const std::string& spec, const std::string& body) {
  WeightedPoints out;
  if (Trim(body).empty()) Bad(spec, "points: needs at least one point");
  for (const auto& item : Split(body, ',')) {
    const auto parts = Split(item, '@');
    if (parts.size() > 2) Bad(spec, Cat("point ", Quoted(item, 40), " has more than one '@'"));
    const double w = Num(parts[0], spec, "point W");
    const double c = parts.size() == 2 ? Num(parts[1], spec, "point weight C") : 1.0;
    if (w < 0.0 || w > 1.0) Bad(spec, Cat("point ", w, " lies outside [0, 1]"));
    if (!(c > 0.0)) Bad(spec, Cat("weight ", c, " must be > 0"));
    out.w.push_back(PreferenceFromScalar(w));
    out.c.push_back(c);
  }
  return out;
}

// Every k ∈ N^K with Σ k = N, as w = k / N, lexicographic.
void Lattice(int K, int N, std::vector<int>& k, int pos, int left, std::vector<Preference>* out) {
  if (pos == K - 1) {
    k[pos] = left;
    Preference w(K);
    for (int i = 0; i < K; ++i) w[i] = static_cast<double>(k[i]) / N;
    out->push_back(w);
    return;
  }
  for (int v = left; v >= 0; --v) {
    k[pos] = v;
    Lattice(K, N, k, pos + 1, left - v, out);
  }
}

WeightedPoints SimplexTerm(const std::string& spec, const std::vector<std::string>& f, int K,
                           bool dirichlet) {
  std::vector<double> alpha;
  if (dirichlet) {
    if (f.size() != 3) Bad(spec, "dirichlet takes concentrations and a lattice size, dirichlet:A1/.../AK:N");
    for (const auto& a : Split(f[1], '/')) alpha.push_back(Num(a, spec, "dirichlet concentration"));
    if (static_cast<int>(alpha.size()) != K)
      Bad(spec, Cat("dirichlet needs K = ", K, " concentrations (got ", alpha.size(), ")"));
    for (double a : alpha)
      if (!(a >= 1.0 && a <= kMaxConcentration))
        Bad(spec, Cat("dirichlet concentrations must be >= 1 and <= ", kMaxConcentration, " (got ",
                      RoundTripText(a), "; the density is finite on the lattice)"));
  } else if (f.size() != 2) {
    Bad(spec, "simplex takes one lattice size, simplex:N");
  }
  const double n_value = Num(f.back(), spec, "lattice size N");
  if (n_value != std::floor(n_value) || n_value < 1 || n_value > 1000)
    Bad(spec, "lattice size N must be an integer in [1, 1000]");
  const int N = static_cast<int>(n_value);
  // Count before building: the lattice has C(N + K − 1, K − 1) points.
  double count = 1.0;
  for (int i = 1; i < K; ++i) count = count * (N + i) / i;
  if (count > static_cast<double>(kMaxPoints))
    Bad(spec, Cat("the lattice has ", count, " points (at most ", kMaxPoints, "); choose a smaller N"));
  WeightedPoints out;
  std::vector<int> k(K);
  Lattice(K, N, k, 0, N, &out.w);
  for (const auto& w : out.w) {
    double c = 1.0;
    if (dirichlet)
      for (int i = 0; i < K; ++i) c *= std::pow(w[i], alpha[i] - 1.0);
    out.c.push_back(c);
  }
  return out;
}

// uniform:, beta: and normal: — their bounds and un-normalised density.
struct ParsedInterval {
  double lo = 0.0, hi = 1.0;
  std::function<double(double)> density;
  std::optional<JacobiDensity> jacobi;  // beta: the density Gauss–Jacobi weights carry
};

ParsedInterval ParseInterval(const std::string& spec, const std::string& family,
                             const std::vector<std::string>& f) {
  if (family == "uniform") {
    if (f.size() != 3) Bad(spec, "uniform takes two bounds, uniform:LO:HI");
    const double lo = Num(f[1], spec, "uniform LO"), hi = Num(f[2], spec, "uniform HI");
    CheckInterval(spec, lo, hi);
    return {lo, hi, [](double) { return 1.0; }, std::nullopt};
  }
  if (family == "beta") {
    if (f.size() != 3 && f.size() != 5) Bad(spec, "beta takes beta:A:B or beta:A:B:LO:HI");
    const double a = Num(f[1], spec, "beta A"), b = Num(f[2], spec, "beta B");
    if (!(a >= 1.0 && b >= 1.0 && a <= kMaxConcentration && b <= kMaxConcentration))
      Bad(spec, Cat("beta needs A, B >= 1 and <= ", kMaxConcentration, " (got A = ", RoundTripText(a),
                    ", B = ", RoundTripText(b), "; the density must be finite at the end points)"));
    const double lo = f.size() == 5 ? Num(f[3], spec, "beta LO") : 0.0,
                 hi = f.size() == 5 ? Num(f[4], spec, "beta HI") : 1.0;
    CheckInterval(spec, lo, hi);
    auto density = [=](double w) {
      const double u = (w - lo) / (hi - lo);
      return std::pow(u, a - 1.0) * std::pow(1.0 - u, b - 1.0);
    };
    return {lo, hi, density, JacobiDensity{a, b}};
  }
  // normal
  if (f.size() != 5) Bad(spec, "normal takes normal:MU:SIGMA:LO:HI");
  const double mu = Num(f[1], spec, "normal MU"), sigma = Num(f[2], spec, "normal SIGMA");
  if (!(sigma > 0.0)) Bad(spec, "normal needs SIGMA > 0");
  const double lo = Num(f[3], spec, "normal LO"), hi = Num(f[4], spec, "normal HI");
  CheckInterval(spec, lo, hi);
  // ((w − μ)/σ)², not (w − μ)²/σ²: σ² underflows to 0 below σ ≈ 1e-154 and 0/0 is NaN.
  auto density = [=](double w) {
    const double z = (w - mu) / sigma;
    return std::exp(-0.5 * z * z);
  };
  return {lo, hi, density, std::nullopt};
}

bool IsIntervalFamily(const std::string& family) {
  return family == "uniform" || family == "beta" || family == "normal";
}

// The adaptive rule's break points of one interval term: the given ones (checked to run
// from lo to hi, strictly ascending) or `points` equal pieces.
std::vector<double> AdaptiveBreaks(const std::string& spec, const ParsedInterval& p, const PwOptions& options,
                                   std::size_t index) {
  if (options.pieces.empty()) {
    std::vector<double> breaks;
    for (int i = 0; i < options.points; ++i) breaks.push_back(p.lo + (p.hi - p.lo) * i / options.points);
    breaks.push_back(p.hi);
    return breaks;
  }
  if (index >= options.pieces.size())
    Bad(spec, Cat("the adaptive rule has pieces for ", options.pieces.size(), " interval terms only"));
  const std::vector<double>& b = options.pieces[index];
  bool ok = b.size() >= 2 && b.front() == p.lo && b.back() == p.hi;
  for (std::size_t i = 1; ok && i < b.size(); ++i) ok = b[i] > b[i - 1];
  if (!ok)
    Bad(spec, Cat("the adaptive rule has pieces of interval term ", index + 1,
                  " that do not run strictly ascending from LO to HI"));
  return b;
}

WeightedPoints AdaptiveTerm(const std::vector<double>& breaks, const std::function<double(double)>& density) {
  WeightedPoints out;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const KronrodPiece piece = MakeKronrodPiece(breaks[i], breaks[i + 1], density);
    out.w.insert(out.w.end(), piece.w.begin(), piece.w.end());
    out.c.insert(out.c.end(), piece.kronrod.begin(), piece.kronrod.end());
  }
  return out;
}

// simplex-gauss:N and dirichlet-gauss:A1/.../AK:N (Stroud's conical product).
WeightedPoints StroudTerm(const std::string& spec, const std::vector<std::string>& f, int K, bool dirichlet) {
  std::vector<double> alpha(K, 1.0);
  if (dirichlet) {
    if (f.size() != 3)
      Bad(spec, "dirichlet-gauss takes concentrations and a node count, dirichlet-gauss:A1/.../AK:N");
    alpha.clear();
    for (const auto& a : Split(f[1], '/')) alpha.push_back(Num(a, spec, "dirichlet-gauss concentration"));
    if (static_cast<int>(alpha.size()) != K)
      Bad(spec, Cat("dirichlet-gauss needs K = ", K, " concentrations (got ", alpha.size(), ")"));
    for (double a : alpha)
      if (!(a >= 1.0 && a <= kMaxConcentration))
        Bad(spec, Cat("dirichlet-gauss concentrations must be finite and >= 1, and <= ", kMaxConcentration,
                      " (got ", RoundTripText(a), ")"));
  } else if (f.size() != 2) {
    Bad(spec, "simplex-gauss takes one node count per axis, simplex-gauss:N");
  }
  const double n_value = Num(f.back(), spec, "node count N");
  if (n_value != std::floor(n_value) || n_value < 1 || n_value > 100)
    Bad(spec, "node count N must be an integer in [1, 100]");
  const int N = static_cast<int>(n_value);
  const double count = std::pow(static_cast<double>(N), K - 1);
  if (count > static_cast<double>(kMaxPoints))
    Bad(spec,
        Cat("the rule has N^(K-1) = ", count, " points (at most ", kMaxPoints, "); choose a smaller N"));
  const SimplexRule rule = StroudConicalProduct(N, alpha);
  WeightedPoints out;
  for (std::size_t i = 0; i < rule.points.size(); ++i) {
    out.w.push_back(Eigen::Map<const Eigen::VectorXd>(rule.points[i].data(), K));
    out.c.push_back(rule.weights[i]);
  }
  return out;
}

WeightedPoints Term(const std::string& spec, const std::string& term, const PwOptions& options,
                    std::size_t* interval_index) {
  const auto colon = term.find(':');
  const std::string family = term.substr(0, colon);
  const std::vector<std::string> f = Split(term, ':');
  const bool scalar_family = IsIntervalFamily(family) || family == "points";
  if (scalar_family && options.bases != 2)
    Bad(spec, Cat(Quoted(family, 40), " describes a scalar w (K = 2 bases); with K = ", options.bases,
                  " use simplex:N or dirichlet:…"));
  if (options.rule == QuadratureRule::kAdaptive && !IsIntervalFamily(family))
    throw InputError(Cat("--pw-rule adaptive: places nodes on uniform:, beta: and normal: intervals only (",
                         Quoted(spec, 60), " has ", Quoted(family, 40), ")"));
  if (IsIntervalFamily(family)) {
    const ParsedInterval p = ParseInterval(spec, family, f);
    const std::size_t index = (*interval_index)++;
    if (options.rule == QuadratureRule::kAdaptive)
      return AdaptiveTerm(AdaptiveBreaks(spec, p, options, index), p.density);
    return IntervalTerm(p.lo, p.hi, options, p.density, p.jacobi ? &*p.jacobi : nullptr);
  }
  if (family == "points") {
    if (colon == std::string::npos) Bad(spec, "points needs a list, points:W[@C],...");
    return PointsTerm(spec, term.substr(colon + 1));
  }
  if (family == "simplex" || family == "dirichlet")
    return SimplexTerm(spec, f, options.bases, family == "dirichlet");
  if (family == "simplex-gauss" || family == "dirichlet-gauss")
    return StroudTerm(spec, f, options.bases, family == "dirichlet-gauss");
  Bad(spec, Cat("unknown family ", Quoted(family, 40)));
}

}  // namespace

KronrodPiece MakeKronrodPiece(double lo, double hi, const std::function<double(double)>& density) {
  const KronrodPair& gk = GaussKronrod15();
  const WeightedPoints k = MappedRule(lo, hi, gk.kronrod, density);
  KronrodPiece piece{k.w, k.c, {}};
  // The same nodes under the Gauss weights: the mapped masses scale with the rule's weights.
  for (std::size_t i = 0; i < k.c.size(); ++i)
    piece.gauss.push_back(k.c[i] * gk.gauss_w[i] / gk.kronrod.w[i]);
  return piece;
}

std::vector<IntervalFamilyTerm> AdaptiveIntervalTerms(const PwOptions& options) {
  const std::string& spec = options.spec;
  if (spec.find(';') != std::string::npos)
    throw InputError(Cat("--pw-rule adaptive: cannot take a ;exclude= modifier (", Quoted(spec, 60), ")"));
  std::vector<IntervalFamilyTerm> terms;
  for (const auto& raw : Split(Trim(spec), '+')) {
    const std::string term = Trim(raw);
    const std::string family = term.substr(0, term.find(':'));
    if (!IsIntervalFamily(family) || options.bases != 2)
      throw InputError(Cat("--pw-rule adaptive: places nodes on uniform:, beta: and normal: intervals only (",
                           Quoted(spec, 60), " has ", Quoted(family, 40), ")"));
    const ParsedInterval p = ParseInterval(spec, family, Split(term, ':'));
    terms.push_back({p.lo, p.hi, p.density});
  }
  return terms;
}

Quadrature MakeQuadrature(const PwOptions& options, const Preference* w_train) {
  if (options.points < 1 || options.points > 100000)
    throw InputError(Cat("--pw-points: must be in [1, 100000] (got ", options.points, ")"));
  if (options.bases < 2) throw InputError(Cat("--bases: must be >= 2 (got ", options.bases, ")"));
  // Gauss builds a dense n x n Jacobi eigenproblem and Clenshaw-Curtis O(n²) weights:
  // 100000 points would need 80 GB. Both converge long before kMaxHighOrderPoints
  // (`rdfl quadrature`, docs/performance.md).
  // adaptive: `points` equal pieces of 15 nodes each.
  if ((options.rule == QuadratureRule::kGauss || options.rule == QuadratureRule::kClenshawCurtis ||
       options.rule == QuadratureRule::kAdaptive) &&
      options.points > kMaxHighOrderPoints)
    throw InputError(Cat("--pw-points: the ", ToString(options.rule), " rule takes at most ",
                         kMaxHighOrderPoints,
                         options.rule == QuadratureRule::kAdaptive ? " pieces" : " points",
                         " per interval (got ", options.points, ")"));
  const std::string& spec = options.spec;
  const auto semicolon = spec.find(';');
  const std::string body = Trim(spec.substr(0, semicolon));
  if (body.empty()) Bad(spec, "empty spec");
  if (options.rule == QuadratureRule::kAdaptive && semicolon != std::string::npos)
    throw InputError(Cat("--pw-rule adaptive: cannot take a ;exclude= modifier (", Quoted(spec, 60),
                         "): removing a node would void its piece's error estimate"));
  WeightedPoints all;
  std::size_t interval_index = 0;
  for (const auto& raw_term : Split(body, '+')) {
    all.Append(Term(spec, Trim(raw_term), options, &interval_index));
    if (all.w.size() > kMaxPoints)
      Bad(spec, Cat("more than ", kMaxPoints, " preference points in all; use fewer terms or --pw-points"));
  }
  if (!options.pieces.empty() && interval_index != options.pieces.size())
    Bad(spec, Cat("the adaptive rule has pieces for ", options.pieces.size(),
                  " interval terms, the spec has ", interval_index));

  std::vector<Preference> excluded;
  if (semicolon != std::string::npos) {
    const std::string modifier = Trim(spec.substr(semicolon + 1));
    if (modifier.rfind("exclude=", 0) != 0) Bad(spec, Cat("unknown modifier ", Quoted(modifier, 40)));
    const std::string what = modifier.substr(8);
    if (what == "train") {
      if (!w_train) Bad(spec, "exclude=train needs a training preference here");
      excluded.push_back(*w_train);
    } else {
      for (const auto& w : Split(what, ',')) {
        const double x = Num(w, spec, "exclude W");
        if (options.bases != 2) Bad(spec, "exclude=W takes scalar points (K = 2); use exclude=train");
        excluded.push_back(PreferenceFromScalar(x));
      }
    }
  }
  // An excluded preference that is not a node of W would drop nothing: the "excluded" P(w)
  // would silently be the full one (cancer's 6 points 0.5, 0.6, … never hold w_train 0.75).
  for (const auto& e : excluded) {
    bool found = false;
    for (std::size_t i = 0; i < all.w.size() && !found; ++i)
      found = (all.w[i] - e).cwiseAbs().maxCoeff() < 1e-9;
    if (!found)
      Bad(spec, Cat("exclude: ", FormatPreference(e), " is not a point of W under ", ToString(options.rule),
                    " with ", options.points,
                    " points per interval, so nothing would be excluded; choose --pw-points so "
                    "that it is a node, or leave a gap around it with '+' (uniform:0.5:0.7+uniform:0.8:1)"));
  }
  Quadrature q;
  double total = 0.0;
  for (std::size_t i = 0; i < all.w.size(); ++i) {
    if (std::isnan(all.c[i])) Bad(spec, "the density cannot be normalised (it is NaN at a point)");
    if (all.c[i] <= 0.0) continue;  // zero density (e.g. a Beta end point)
    bool drop = false;
    for (const auto& e : excluded) drop = drop || (all.w[i] - e).cwiseAbs().maxCoeff() < 1e-9;
    if (drop) continue;
    q.points.push_back(all.w[i]);
    q.weights.push_back(all.c[i]);
    total += all.c[i];
  }
  if (q.points.empty()) Bad(spec, "no preference points remain (all excluded or of zero density)");
  // A density that is NaN or infinite at a point, or masses that overflow their sum
  // (points:W@1e308,...), cannot be normalised into weights: refuse, never NaN weights.
  if (!std::isfinite(total))
    Bad(spec,
        "the density cannot be normalised (its values at the points are not finite or their sum overflows)");
  for (double& c : q.weights) {
    c /= total;
    if (!(c > 0.0 && std::isfinite(c)))
      Bad(spec, "the density cannot be normalised (a point's weight underflows against the total)");
  }
  if (options.rule == QuadratureRule::kAdaptive) {
    std::size_t pieces = 0;
    for (const auto& b : options.pieces) pieces += b.size() - 1;
    q.description = options.pieces.empty() ? Cat(spec, " (adaptive, ", options.points,
                                                 " equal pieces per interval, 15 nodes each)")
                                           : Cat(spec, " (adaptive, ", pieces, " pieces, 15 nodes each)");
  } else {
    q.description = Cat(spec, " (", ToString(options.rule), ", ", options.points, " points per interval)");
  }
  return q;
}

}  // namespace rdfl
