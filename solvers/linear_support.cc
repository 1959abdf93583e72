#include "solvers/linear_support.h"

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace rdfl {

void LinearSupportOptions::Validate() const {
  if (!(epsilon > 0.0 || epsilon < 0.0) || !std::isfinite(epsilon))
    throw InputError(
        Cat("--epsilon: must be a positive number (or negative for round-off level), got ", epsilon));
  if (max_planner_calls < 1)
    throw InputError(Cat("max_planner_calls: must be >= 1, got ", max_planner_calls));
}

double CcsSurface(const std::vector<CcsEntry>& entries, const Preference& w) {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& e : entries) best = std::max(best, w.dot(e.value));
  return best;
}

namespace {

constexpr double kWeightTolerance = 1e-9;  // two corner weights closer than this are one

// K = 2: the exact upper envelope max_i f_i(w), f_i(w) = (w, 1 − w)·V_i on [0, 1], walked
// from w = 0: from the entry on top at w, the next is the one whose line crosses it first
// to the right (ties: the steeper). Each entry on it gets the interval between its
// crossings and those two ends as corners; an entry the walk never reaches is optimal
// nowhere (it was within the search's tie tolerance of the surface only) and is dropped,
// so that no entry of a K = 2 CCS is a point that no weight maximises, and neighbouring
// intervals meet exactly at the crossing of their lines. Entries come out by increasing w.
std::vector<CcsEntry> EnvelopeOfLines(std::vector<CcsEntry> entries) {
  if (entries.empty()) return entries;
  auto slope = [&](std::size_t i) { return entries[i].value[0] - entries[i].value[1]; };
  auto at0 = [&](std::size_t i) { return entries[i].value[1]; };
  std::size_t current = 0;
  for (std::size_t i = 1; i < entries.size(); ++i)
    if (at0(i) > at0(current) || (at0(i) == at0(current) && slope(i) > slope(current))) current = i;
  std::vector<CcsEntry> envelope;
  double w = 0.0;
  while (true) {
    double cross = std::numeric_limits<double>::infinity();
    std::size_t next = entries.size();
    for (std::size_t j = 0; j < entries.size(); ++j) {
      if (!(slope(j) > slope(current))) continue;
      // (c, 1 − c)·(V_current − V_j) = 0, in differences of the values (as exact as they are).
      const Eigen::VectorXd d = entries[current].value - entries[j].value;
      const double c = std::max(w, d[1] / (d[1] - d[0]));
      if (c < cross || (c == cross && next < entries.size() && slope(j) > slope(next))) cross = c, next = j;
    }
    CcsEntry e = entries[current];
    e.w_low = w;
    e.w_high = next == entries.size() || cross >= 1.0 ? 1.0 : cross;
    e.corners = {PreferenceFromScalar(e.w_low), PreferenceFromScalar(e.w_high)};
    const bool last = e.w_high == 1.0;
    if (e.w_high > e.w_low || (last && envelope.empty())) envelope.push_back(std::move(e));
    if (last) break;
    w = cross;
    current = next;
  }
  return envelope;
}

struct Corner {
  Preference w;
  bool checked = false;
};

// The state of the search: the partial CCS, its upper surface's corners, and the weights
// the planner has already been asked about.
class LinearSupport {
 public:
  LinearSupport(int K, double epsilon) : K_(K), epsilon_(epsilon) {
    for (int k = 0; k < K; ++k) corners_.push_back({Preference::Unit(K, k), false});
  }

  void SetScale(double scale) {
    if (epsilon_ < 0.0) epsilon_ = 1e-9 * (1.0 + scale);
    tie_ = std::min(1e-10 * (1.0 + scale), 0.1 * epsilon_);
  }
  double epsilon() const { return epsilon_; }

  double Surface(const Preference& w) const {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& e : entries_) best = std::max(best, w.dot(e.value));
    return best;
  }

  // The first unchecked corner, or nullptr when the search is done.
  Corner* NextCorner() {
    for (auto& c : corners_)
      if (!c.checked) return &c;
    return nullptr;
  }

  void Visit(const Preference& w, double surface, const PlannedValue& solution) {
    const double planner = w.dot(solution.value);
    const bool improved = !std::isfinite(surface) || planner > surface + epsilon_;
    visited_.push_back({w, surface, planner, improved});
    if (improved) {
      Add(solution);
    } else {
      for (auto& c : corners_)
        if ((c.w - w).cwiseAbs().maxCoeff() <= kWeightTolerance) c.checked = true;
    }
  }

  CcsResult Finish() {
    CcsResult out;
    out.visited = visited_;
    out.epsilon = epsilon_;
    for (const auto& e : entries_) {
      CcsEntry entry;
      entry.value = e.value;
      entry.policy = e.policy;
      entry.corners = CornersOf(e.value);
      out.entries.push_back(std::move(entry));
    }
    if (K_ == 2) out.entries = EnvelopeOfLines(std::move(out.entries));
    return out;
  }

 private:
  // The corners where `value` is on the surface (within the tie tolerance).
  std::vector<Preference> CornersOf(const Eigen::VectorXd& value) const {
    std::vector<Preference> out;
    for (const auto& c : corners_)
      if (c.w.dot(value) >= Surface(c.w) - tie_) out.push_back(c.w);
    return out;
  }

  // Adds a value vector that beats the surface at some corner and rebuilds the corner
  // list: the corners it beats go, and the vertices of its own region come in. Each
  // such vertex is cut out by K − 1 constraints drawn from the entries on the surface at
  // a corner it beats or ties (every neighbour of its region is one: docs/math.md) and
  // the simplex's faces.
  void Add(const PlannedValue& solution) {
    const Eigen::VectorXd& V = solution.value;
    std::vector<Corner> kept;
    std::vector<int> pool;  // indices into entries_
    for (const auto& c : corners_) {
      const double u = Surface(c.w), diff = c.w.dot(V) - u;
      if (diff >= -tie_)
        for (int i = 0; i < static_cast<int>(entries_.size()); ++i)
          if (c.w.dot(entries_[i].value) >= u - tie_ && std::find(pool.begin(), pool.end(), i) == pool.end())
            pool.push_back(i);
      if (diff <= tie_) kept.push_back(c);
    }
    entries_.push_back(solution);
    // Constraints 0..pool-1: w·(V − U) = 0; pool..pool+K−1: w_k = 0.
    const int p = static_cast<int>(pool.size()), total = p + K_, r = K_ - 1;
    std::vector<Corner> fresh;
    std::vector<int> pick(r);
    for (int i = 0; i < r; ++i) pick[i] = i;
    Eigen::MatrixXd M(K_, K_);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(K_);
    b[0] = 1.0;
    while (r <= total) {
      M.row(0).setOnes();
      for (int i = 0; i < r; ++i) {
        if (pick[i] < p) {
          M.row(i + 1) = (V - entries_[pool[pick[i]]].value).transpose();
        } else {
          M.row(i + 1).setZero();
          M(i + 1, pick[i] - p) = 1.0;
        }
        const double norm = M.row(i + 1).norm();
        if (norm > 0) M.row(i + 1) /= norm;
      }
      Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
      lu.setThreshold(1e-12);
      if (lu.rank() == K_) {
        Preference w = lu.solve(b);
        if (w.minCoeff() >= -kWeightTolerance) {
          w = w.cwiseMax(0.0);
          w /= w.sum();
          if (w.dot(V) >= Surface(w) - tie_ && !Near(kept, w) && !Near(fresh, w)) fresh.push_back({w, false});
        }
      }
      // Next (K − 1)-subset of {0, …, total − 1} in lexicographic order.
      int i = r - 1;
      while (i >= 0 && pick[i] == total - r + i) --i;
      if (i < 0) break;
      ++pick[i];
      for (int j = i + 1; j < r; ++j) pick[j] = pick[j - 1] + 1;
    }
    for (auto& c : fresh)
      for (const auto& v : visited_)
        if ((c.w - v.w).cwiseAbs().maxCoeff() <= kWeightTolerance && v.planner <= Surface(c.w) + epsilon_)
          c.checked = true;
    corners_ = std::move(kept);
    corners_.insert(corners_.end(), fresh.begin(), fresh.end());
    Prune();
  }

  // Drops the entries that are optimal on no open set of weights (their corners span
  // less than the simplex's K − 1 dimensions): the surface is the same without them.
  void Prune() {
    std::vector<PlannedValue> kept;
    for (const auto& e : entries_) {
      const auto corners = CornersOf(e.value);
      if (corners.size() < static_cast<std::size_t>(K_)) continue;
      Eigen::MatrixXd D(static_cast<Eigen::Index>(corners.size()) - 1, K_);
      for (std::size_t i = 1; i < corners.size(); ++i) D.row(i - 1) = (corners[i] - corners[0]).transpose();
      Eigen::FullPivLU<Eigen::MatrixXd> lu(D);
      lu.setThreshold(kWeightTolerance);
      if (lu.rank() == K_ - 1) kept.push_back(e);
    }
    entries_ = std::move(kept);
  }

  static bool Near(const std::vector<Corner>& corners, const Preference& w) {
    for (const auto& c : corners)
      if ((c.w - w).cwiseAbs().maxCoeff() <= kWeightTolerance) return true;
    return false;
  }

  int K_;
  double epsilon_;
  double tie_ = 0.0;
  std::vector<PlannedValue> entries_;
  std::vector<Corner> corners_;
  std::vector<VisitedCorner> visited_;
};

}  // namespace

CcsResult OptimisticLinearSupport(const ScalarisedPlanner& planner, int num_bases,
                                  const LinearSupportOptions& options) {
  options.Validate();
  if (num_bases < 2) throw InputError(Cat("linear support: needs K >= 2 reward bases, got ", num_bases));
  const auto t0 = std::chrono::steady_clock::now();
  LinearSupport search(num_bases, options.epsilon);
  int calls = 0;
  bool scaled = false;
  while (Corner* corner = search.NextCorner()) {
    if (calls >= options.max_planner_calls)
      throw NumericalError(Cat("linear support: ", calls, " planner calls without closing the front"));
    const Preference w = corner->w;
    const double surface = search.Surface(w);
    const PlannedValue solution = planner(w);
    ++calls;
    if (solution.value.size() != num_bases)
      throw NumericalError(Cat("linear support: the planner returned ", solution.value.size(),
                               " values, expected ", num_bases));
    if (!scaled) {
      search.SetScale(solution.value.cwiseAbs().maxCoeff());
      scaled = true;
    }
    search.Visit(w, surface, solution);
  }
  CcsResult out = search.Finish();
  out.planner_calls = calls;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace rdfl
