#include "experiments/method/mo_metrics.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace rdfl {

namespace {

using Points = std::vector<Eigen::VectorXd>;

// a weakly dominates b (maximisation): a ≥ b in every coordinate.
bool WeaklyDominates(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a.array() >= b.array()).all();
}

// The points no other point weakly dominates (of equal points, the first is kept).
Points NonDominated(const Points& points) {
  Points kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < points.size() && !dominated; ++j)
      dominated = j != i && WeaklyDominates(points[j], points[i]) && (j < i || points[j] != points[i]);
    if (!dominated) kept.push_back(points[i]);
  }
  return kept;
}

// K = 2, points > 0: sorted by the first coordinate, descending, each adds the strip its
// second coordinate rises above the best so far.
double Hypervolume2d(Points points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a[0] > b[0]; });
  double volume = 0.0, height = 0.0;
  for (const auto& p : points)
    if (p[1] > height) {
      volume += p[0] * (p[1] - height);
      height = p[1];
    }
  return volume;
}

// WFG (While, Bradstreet & Barone 2012, "A fast way of calculating exact hypervolumes",
// IEEE TEC 16(1)): the union's volume is the sum of each point's exclusive contribution,
//   HV(p_1..p_n) = Σ_k [ |[0, p_k]| − HV(limit_k) ],  limit_k = {min(p_k, p_j) : j > k},
// where the limit set (the part of p_k's box already covered by the later points) is
// reduced to its non-dominated points before the recursion. Points sorted by the last
// coordinate (descending) keep the limit sets small, as in the paper. Points given
// relative to the reference, every coordinate > 0.
double Wfg(Points points) {
  if (points.empty()) return 0.0;
  const Eigen::Index K = points.front().size();
  if (K == 1) {
    double best = 0.0;
    for (const auto& p : points) best = std::max(best, p[0]);
    return best;
  }
  if (K == 2) return Hypervolume2d(std::move(points));
  std::sort(points.begin(), points.end(), [K](const auto& a, const auto& b) { return a[K - 1] > b[K - 1]; });
  double volume = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    Points limit;
    limit.reserve(points.size() - k - 1);
    for (std::size_t j = k + 1; j < points.size(); ++j) limit.push_back(points[k].cwiseMin(points[j]));
    volume += points[k].prod() - Wfg(NonDominated(limit));
  }
  return volume;
}

}  // namespace

double Hypervolume(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& reference) {
  std::vector<Eigen::VectorXd> above;
  for (const auto& p : points) {
    if (p.size() != reference.size())
      throw InputError(
          Cat("hypervolume: a return has ", p.size(), " entries, the reference point ", reference.size()));
    const Eigen::VectorXd shifted = p - reference;
    if ((shifted.array() > 0.0).all()) above.push_back(shifted);
  }
  return Wfg(NonDominated(above));
}

Eigen::VectorXd ReferenceBelow(const std::vector<Eigen::VectorXd>& points) {
  if (points.empty()) return Eigen::VectorXd();
  Eigen::VectorXd lo = points.front(), hi = lo;
  for (const auto& V : points) {
    lo = lo.cwiseMin(V);
    hi = hi.cwiseMax(V);
  }
  return lo - (hi - lo).unaryExpr([](double x) { return x > 0.0 ? 0.1 * x : 1.0; });
}

double ExpectedUtility(const std::vector<Eigen::VectorXd>& returns, const std::vector<Eigen::VectorXd>& w,
                       const std::vector<double>& c) {
  if (w.size() != c.size()) throw InputError("expected utility: one weight per test preference");
  double eum = 0.0;
  for (std::size_t j = 0; j < w.size(); ++j) {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& V : returns) best = std::max(best, w[j].dot(V));
    eum += c[j] * best;
  }
  return eum;
}

}  // namespace rdfl
