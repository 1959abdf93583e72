#include "experiments/method/mo_metrics.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace rdfl {

namespace {

// Points given relative to the reference, every coordinate > 0.
double HypervolumeAboveZero(std::vector<Eigen::VectorXd> points) {
  if (points.empty()) return 0.0;
  const Eigen::Index d = points.front().size();
  if (d == 1) {
    double best = 0.0;
    for (const auto& p : points) best = std::max(best, p[0]);
    return best;
  }
  // Slices between consecutive values of the last coordinate, from the top down: the slice
  // (z_{i+1}, z_i] is covered by the (d−1)-dimensional union of the points reaching z_i.
  std::sort(points.begin(), points.end(), [d](const auto& a, const auto& b) { return a[d - 1] > b[d - 1]; });
  double volume = 0.0;
  std::vector<Eigen::VectorXd> reaching;
  for (std::size_t i = 0; i < points.size(); ++i) {
    reaching.push_back(points[i].head(d - 1));
    const double next = i + 1 < points.size() ? points[i + 1][d - 1] : 0.0;
    const double height = points[i][d - 1] - next;
    if (height > 0.0) volume += height * HypervolumeAboveZero(reaching);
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
  return HypervolumeAboveZero(std::move(above));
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
