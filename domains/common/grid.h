#pragma once
// Regular grids over a box and multilinear interpolation onto their nodes, written over
// the scalar T so that a model class "s' = f_θ(s, a), then interpolate" is
// differentiable in θ (the weights are piecewise linear in the continuous successor).
#include <cmath>
#include <vector>

#include "core/error.h"
#include "core/scalar.h"

namespace rdfl {

struct Axis {
  double lo = 0.0;    // first node
  double step = 1.0;  // node spacing
  int nodes = 1;      // nodes at lo + k·step, k = 0 … nodes−1
  double node(int k) const { return lo + step * k; }
};

class Grid {
 public:
  explicit Grid(std::vector<Axis> axes) : axes_(std::move(axes)) {
    num_nodes_ = 1;
    for (const Axis& a : axes_) {
      if (a.nodes < 1 || !(a.step > 0.0)) throw InputError("grid: every axis needs >= 1 node and a step > 0");
      num_nodes_ *= a.nodes;
    }
  }
  int dims() const { return static_cast<int>(axes_.size()); }
  int num_nodes() const { return num_nodes_; }
  const Axis& axis(int d) const { return axes_[d]; }

  // Row-major node index (last axis fastest) from per-axis indices.
  int Index(const std::vector<int>& k) const {
    int idx = 0;
    for (int d = 0; d < dims(); ++d) idx = idx * axes_[d].nodes + k[d];
    return idx;
  }
  std::vector<int> Unravel(int idx) const {
    std::vector<int> k(dims());
    for (int d = dims() - 1; d >= 0; --d) {
      k[d] = idx % axes_[d].nodes;
      idx /= axes_[d].nodes;
    }
    return k;
  }
  std::vector<double> Coordinates(int idx) const {
    const auto k = Unravel(idx);
    std::vector<double> x(dims());
    for (int d = 0; d < dims(); ++d) x[d] = axes_[d].node(k[d]);
    return x;
  }

  // What happens to interpolation mass that falls on a node index outside [0, nodes):
  // kDrop removes it (episode termination), kClamp moves the point onto the boundary.
  enum class Outside { kDrop, kClamp };

  // Calls f(node_index, weight) for the 2^d corners of the cell containing x. Corners
  // whose weight is a constant zero (the point sits exactly on a node along an axis
  // whose coordinate does not depend on θ) are skipped, so that they need no place in a
  // fixed sparsity pattern.
  template <class T, class F>
  void Interpolate(const T* x, Outside outside, F&& f) const {
    const int d = dims();
    std::vector<int> base(d);
    std::vector<T> frac(d);
    for (int a = 0; a < d; ++a) {
      const Axis& ax = axes_[a];
      T u = (x[a] - ax.lo) / ax.step;
      if (outside == Outside::kClamp) {
        if (ValueOf(u) < 0.0) u = T(0.0);
        if (ValueOf(u) > ax.nodes - 1) u = T(static_cast<double>(ax.nodes - 1));
      }
      int k = static_cast<int>(std::floor(ValueOf(u)));
      if (outside == Outside::kClamp && k >= ax.nodes - 1) k = std::max(0, ax.nodes - 2);
      base[a] = k;
      frac[a] = u - static_cast<double>(k);
    }
    std::vector<int> corner(d);
    for (int mask = 0; mask < (1 << d); ++mask) {
      T weight(1.0);
      bool skip = false, outside_grid = false;
      for (int a = 0; a < d; ++a) {
        const bool upper = (mask >> a) & 1;
        const T wa = upper ? frac[a] : T(1.0) - frac[a];
        if (IsConstantZero(wa)) {
          skip = true;
          break;
        }
        weight *= wa;
        corner[a] = base[a] + (upper ? 1 : 0);
        if (corner[a] < 0 || corner[a] >= axes_[a].nodes) outside_grid = true;
      }
      if (skip || outside_grid) continue;  // dropped mass terminates (kDrop)
      f(Index(corner), weight);
    }
  }

 private:
  static bool IsConstantZero(double w) { return w == 0.0; }
  static bool IsConstantZero(const Jet& w) { return w.a == 0.0 && w.v.isZero(); }

  std::vector<Axis> axes_;
  int num_nodes_ = 1;
};

}  // namespace rdfl
