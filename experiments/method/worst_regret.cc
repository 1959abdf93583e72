#include "experiments/method/worst_regret.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {

void WorstRegretOptions::Validate() const {
  if (grid < 2) throw InputError(Cat("worst-case regret: grid must be >= 2 (got ", grid, ")"));
  if (!(switch_tolerance > 0.0 && switch_tolerance < 1.0))
    throw InputError(
        Cat("worst-case regret: switch_tolerance must be in (0, 1) (got ", switch_tolerance, ")"));
  if (samples < 0) throw InputError(Cat("worst-case regret: samples must be >= 0 (got ", samples, ")"));
  if (starts < 1) throw InputError(Cat("worst-case regret: starts must be >= 1 (got ", starts, ")"));
  if (max_probes < 1)
    throw InputError(Cat("worst-case regret: max_probes must be >= 1 (got ", max_probes, ")"));
}

namespace {

// The compass search stops at this step (simplex coordinates): finer moves change the
// regret of a smooth (soft) deployment by O(step²) near its maximum.
constexpr double kCompassMinStep = 1e-5;
constexpr double kCompassFirstStep = 0.05;

struct Probe {
  Preference w;
  DeployedValue deployed;
  double regret = 0.0;
};

class Search {
 public:
  Search(const DeployFunction& deploy, const SurfaceFunction& surface, const WorstRegretOptions& options,
         WorstRegret* out)
      : deploy_(deploy), surface_(surface), options_(options), out_(out) {}

  bool exhausted() const { return out_->probes >= options_.max_probes; }

  Probe At(const Preference& w) {
    ++out_->probes;
    Probe p{w, deploy_(w), 0.0};
    p.regret = RegretOf(p.deployed.V, w);
    Offer(w, p.regret);
    return p;
  }

  // The regret of the policy with value vector V at w (deployed there or not).
  double RegretOf(const Eigen::VectorXd& V, const Preference& w) const { return surface_(w) - w.dot(V); }

  void Offer(const Preference& w, double regret) {
    if (!have_ || regret > out_->regret) {
      out_->regret = regret;
      out_->w = w;
      have_ = true;
    }
  }

 private:
  const DeployFunction& deploy_;
  const SurfaceFunction& surface_;
  const WorstRegretOptions& options_;
  WorstRegret* out_;
  bool have_ = false;
};

// Greedy policies with the same value vector (to round-off): the same regret function.
bool SamePolicy(const DeployedValue& a, const DeployedValue& b) {
  if (!a.greedy || !b.greedy) return false;
  const double scale = 1.0 + std::max(a.V.cwiseAbs().maxCoeff(), b.V.cwiseAbs().maxCoeff());
  return (a.V - b.V).cwiseAbs().maxCoeff() <= 1e-10 * scale;
}

// K = 2, greedy: the deployed policies' profile on [a, b] between probes `pa` and `pb`.
void Refine(Search& search, const Probe& pa, const Probe& pb, double tolerance, bool* budget,
            std::vector<PolicySegment>* segments) {
  const double a = pa.w[0], b = pb.w[0];
  auto push = [&](double lo, double hi, const Probe& p) {
    if (!segments->empty() && segments->back().hi == lo &&
        SamePolicy(DeployedValue{segments->back().V, true}, p.deployed)) {
      segments->back().hi = hi;
      return;
    }
    segments->push_back({lo, hi, p.deployed.V});
  };
  if (SamePolicy(pa.deployed, pb.deployed)) {
    push(a, b, pa);
    return;
  }
  if (b - a <= tolerance || search.exhausted()) {
    *budget = *budget || (b - a > tolerance);
    const double s = 0.5 * (a + b);
    push(a, s, pa);
    push(s, b, pb);
    return;
  }
  const Probe pm = search.At(PreferenceFromScalar(0.5 * (a + b)));
  Refine(search, pa, pm, tolerance, budget, segments);
  Refine(search, pm, pb, tolerance, budget, segments);
}

// K = 2, soft: golden-section search for a maximum of the regret on [a, b].
void GoldenSection(Search& search, double a, double b, double tolerance) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = search.At(PreferenceFromScalar(c)).regret, fd = search.At(PreferenceFromScalar(d)).regret;
  while (b - a > tolerance && !search.exhausted()) {
    if (fc >= fd) {
      b = d, d = c, fd = fc;
      c = b - r * (b - a);
      fc = search.At(PreferenceFromScalar(c)).regret;
    } else {
      a = c, c = d, fc = fd;
      d = a + r * (b - a);
      fd = search.At(PreferenceFromScalar(d)).regret;
    }
  }
}

// The grid is the interval's `options.grid` even points and the support's points inside it
// (the quadrature's nodes), so that the profile agrees with the nodes' own probes.
void SearchInterval(Search& search, double lo, double hi, const std::vector<Preference>& nodes,
                    const WorstRegretOptions& options, WorstRegret* out, bool* any_soft) {
  std::vector<double> xs;
  for (int i = 0; i < options.grid; ++i)
    xs.push_back(i == options.grid - 1 ? hi : lo + (hi - lo) * i / (options.grid - 1));
  for (const auto& w : nodes)
    if (w[0] > lo && w[0] < hi) xs.push_back(w[0]);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<Probe> grid;
  for (double x : xs) {
    if (search.exhausted()) break;
    grid.push_back(search.At(PreferenceFromScalar(x)));
    out->sampled = std::max(out->sampled, grid.back().regret);
  }
  const double tolerance = options.switch_tolerance * (hi - lo);
  bool greedy = true;
  for (const auto& p : grid) greedy = greedy && p.deployed.greedy;
  if (greedy) {
    std::vector<PolicySegment> segments;
    for (std::size_t i = 0; i + 1 < grid.size(); ++i)
      Refine(search, grid[i], grid[i + 1], tolerance, &out->budget_reached, &segments);
    if (grid.size() == 1) segments.push_back({lo, lo, grid[0].deployed.V});
    // Convex on each segment: its supremum is at the segment's ends.
    for (const auto& s : segments)
      for (double e : {s.lo, s.hi})
        search.Offer(PreferenceFromScalar(e), search.RegretOf(s.V, PreferenceFromScalar(e)));
    out->segments.insert(out->segments.end(), segments.begin(), segments.end());
    return;
  }
  *any_soft = true;
  // The grid's local maxima, best first; each refined on its two neighbouring cells.
  std::vector<int> peaks;
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    const bool left = i == 0 || grid[i].regret >= grid[i - 1].regret;
    const bool right = i + 1 == static_cast<int>(grid.size()) || grid[i].regret >= grid[i + 1].regret;
    if (left && right) peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(), [&](int a, int b) { return grid[a].regret > grid[b].regret; });
  if (static_cast<int>(peaks.size()) > options.starts) peaks.resize(options.starts);
  for (int i : peaks) {
    const double a = grid[std::max(0, i - 1)].w[0];
    const double b = grid[std::min<int>(grid.size() - 1, i + 1)].w[0];
    if (b > a) GoldenSection(search, a, b, tolerance);
  }
}

Preference DirichletSample(const std::vector<double>& alpha, Rng& rng) {
  Preference w(alpha.size());
  for (std::size_t k = 0; k < alpha.size(); ++k) w[k] = std::gamma_distribution<double>(alpha[k], 1.0)(rng);
  return w / w.sum();
}

// K > 2, greedy: the switch between the policies deployed at a and b, by bisection of the
// segment; both policies' regrets where they meet.
void BisectSwitch(Search& search, Probe a, Probe b, double tolerance, std::vector<Probe>* found) {
  while ((b.w - a.w).cwiseAbs().maxCoeff() > tolerance && !search.exhausted()) {
    Probe m = search.At(0.5 * (a.w + b.w));
    if (SamePolicy(m.deployed, a.deployed))
      a = m;
    else
      b = m;
  }
  const Preference s = 0.5 * (a.w + b.w);
  for (const Probe* p : {&a, &b}) {
    Probe at{s, p->deployed, search.RegretOf(p->deployed.V, s)};
    search.Offer(s, at.regret);
    found->push_back(at);
  }
}

// Compass search on the simplex from `start`: moves of ±h along e_i − e_j, h halved when
// no move improves.
void Compass(Search& search, Probe start) {
  const int K = static_cast<int>(start.w.size());
  for (double h = kCompassFirstStep; h >= kCompassMinStep && !search.exhausted();) {
    bool improved = false;
    for (int i = 0; i < K && !improved && !search.exhausted(); ++i)
      for (int j = 0; j < K && !improved && !search.exhausted(); ++j) {
        if (i == j || start.w[j] < h) continue;
        Preference y = start.w;
        y[i] += h;
        y[j] -= h;
        const Probe p = search.At(y);
        if (p.regret > start.regret) start = p, improved = true;
      }
    if (!improved) h *= 0.5;
  }
}

void SearchSimplex(Search& search, const RegretSupport& support, const WorstRegretOptions& options,
                   WorstRegret* out) {
  std::vector<Probe> probes;
  for (const auto& w : support.points)
    if (!search.exhausted()) probes.push_back(search.At(w));
  Rng rng(options.seed);
  for (int i = 0; i < options.samples && !search.exhausted(); ++i)
    probes.push_back(search.At(DirichletSample(support.alpha, rng)));
  for (const auto& p : probes) out->sampled = std::max(out->sampled, p.regret);
  std::vector<int> order(probes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return probes[a].regret > probes[b].regret; });
  if (static_cast<int>(order.size()) > options.starts) order.resize(options.starts);
  std::vector<Probe> starts;
  for (int i : order) starts.push_back(probes[i]);
  for (int i : order) {
    if (!probes[i].deployed.greedy) continue;
    // Its nearest samples deploying another policy.
    std::vector<std::pair<double, int>> near;
    for (std::size_t j = 0; j < probes.size(); ++j)
      if (!SamePolicy(probes[i].deployed, probes[j].deployed) && probes[j].deployed.greedy)
        near.push_back({(probes[j].w - probes[i].w).norm(), static_cast<int>(j)});
    std::sort(near.begin(), near.end());
    for (std::size_t k = 0; k < near.size() && k < 4; ++k)
      BisectSwitch(search, probes[i], probes[near[k].second], options.switch_tolerance, &starts);
  }
  std::sort(starts.begin(), starts.end(), [](const Probe& a, const Probe& b) { return a.regret > b.regret; });
  if (static_cast<int>(starts.size()) > options.starts) starts.resize(options.starts);
  for (const auto& s : starts) Compass(search, s);
}

}  // namespace

WorstRegret FindWorstRegret(const DeployFunction& deploy, const SurfaceFunction& surface,
                            const RegretSupport& support, const WorstRegretOptions& options) {
  options.Validate();
  WorstRegret out;
  out.sampled = -std::numeric_limits<double>::infinity();
  Search search(deploy, surface, options, &out);
  if (support.discrete()) {
    if (support.points.empty()) throw InputError("worst-case regret: the support has no points");
    for (const auto& w : support.points) out.sampled = std::max(out.sampled, search.At(w).regret);
    out.method = "points";
  } else if (support.bases == 2) {
    bool any_soft = false;
    for (const auto& [lo, hi] : support.intervals)
      SearchInterval(search, lo, hi, support.points, options, &out, &any_soft);
    // Nodes outside every interval (a points: term beside intervals) are searched as points.
    for (const auto& w : support.points) {
      bool inside = false;
      for (const auto& [lo, hi] : support.intervals) inside = inside || (w[0] >= lo && w[0] <= hi);
      if (!inside && !search.exhausted()) out.sampled = std::max(out.sampled, search.At(w).regret);
    }
    out.method = any_soft ? "grid+golden-section" : "segments";
    if (any_soft) out.segments.clear();
  } else {
    SearchSimplex(search, support, options, &out);
    out.method = "samples+bisection+compass";
  }
  out.budget_reached = out.budget_reached || search.exhausted();
  return out;
}

}  // namespace rdfl
