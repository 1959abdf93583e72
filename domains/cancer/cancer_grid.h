#pragma once
// The discretisation both the model and the true tabular MDP live on: nodes
// (t, MTD_i, C_j), t = 0 … T (the layer t = T only pays the terminal reward), so every
// transition goes from layer t to t+1 and the MDP is a DAG (γ = 1 is safe).
//
// A continuous successor (MTD', C') is spread over the nodes of layer t+1 with
//  - cubic B-spline weights along MTD (4 nodes, C² in MTD'): MTD' is the θ-dependent
//    coordinate, and C² weights keep J(θ) smooth enough for central finite differences
//    to agree with the implicit gradient to 1e-6 although thousands of rows each cross
//    nodes at their own θ (multilinear weights are only C⁰ there);
//  - linear weights along C (2 nodes): C' does not depend on θ (see CancerModel).
// Weights falling beyond an edge are folded onto the edge node (mass is kept: leaving
// the grid must not end the episode, which would skip the terminal tumour reward).
// Uniform cubic B-splines reproduce linear functions, so away from the edges the
// expected MTD of the spread equals MTD' exactly (the terminal reward is linear in MTD).
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/scalar.h"
#include "domains/common/grid.h"

namespace rdfl {

class CancerGrid {
 public:
  CancerGrid(int horizon, Axis mtd, Axis conc) : horizon_(horizon), mtd_(mtd), conc_(conc) {
    if (horizon < 1 || mtd.nodes < 4 || conc.nodes < 2 || !(mtd.step > 0) || !(conc.step > 0))
      throw InputError("cancer grid: needs horizon >= 1, >= 4 MTD nodes and >= 2 concentration nodes");
  }
  int horizon() const { return horizon_; }
  const Axis& mtd() const { return mtd_; }
  const Axis& conc() const { return conc_; }
  int layer_size() const { return mtd_.nodes * conc_.nodes; }
  int num_states() const { return (horizon_ + 1) * layer_size(); }
  int Index(int t, int i, int j) const { return (t * mtd_.nodes + i) * conc_.nodes + j; }
  int TimeOf(int s) const { return s / layer_size(); }
  int MtdIndexOf(int s) const { return (s / conc_.nodes) % mtd_.nodes; }
  int ConcIndexOf(int s) const { return s % conc_.nodes; }

  // Cubic B-spline weights of the point `mtd` on the MTD axis: f(i, weight), a node may
  // be reported more than once (folded edge mass); the weights sum to one.
  template <class T, class F>
  void MtdWeights(const T& mtd, F&& f) const {
    const T u = (mtd - mtd_.lo) / mtd_.step;
    const double uv = ValueOf(u);
    const int last = mtd_.nodes - 1;
    if (uv < -3.0) return f(0, T(1.0));           // all four nodes fold onto the edge
    if (uv > last + 3.0) return f(last, T(1.0));  // (constant weights, zero derivative)
    const int k = static_cast<int>(std::floor(uv));
    const T x = u - static_cast<double>(k), x2 = x * x, x3 = x2 * x, y = 1.0 - x;
    const T w[4] = {y * y * y / 6.0, (3.0 * x3 - 6.0 * x2 + 4.0) / 6.0,
                    (-3.0 * x3 + 3.0 * x2 + 3.0 * x + 1.0) / 6.0, x3 / 6.0};
    for (int q = 0; q < 4; ++q) f(std::clamp(k - 1 + q, 0, last), w[q]);
  }
  // The MTD nodes MtdWeights can report for any point in [lo, hi].
  void MtdSupport(double lo, double hi, int* first, int* last) const {
    const double u_lo = std::clamp((lo - mtd_.lo) / mtd_.step, -4.0, mtd_.nodes + 4.0);
    const double u_hi = std::clamp((hi - mtd_.lo) / mtd_.step, -4.0, mtd_.nodes + 4.0);
    *first = std::clamp(static_cast<int>(std::floor(u_lo)) - 1, 0, mtd_.nodes - 1);
    *last = std::clamp(static_cast<int>(std::floor(u_hi)) + 2, 0, mtd_.nodes - 1);
  }

  // Linear weights on the concentration axis (clamped into the axis), f(j, weight);
  // a zero upper weight is not reported.
  template <class F>
  void ConcWeights(double c, F&& f) const {
    const double u = std::clamp((c - conc_.lo) / conc_.step, 0.0, conc_.nodes - 1.0);
    const int k = std::min(static_cast<int>(std::floor(u)), conc_.nodes - 2);
    const double x = u - k;
    f(k, 1.0 - x);
    if (x > 0.0) f(k + 1, x);
  }

  // f(node, weight) for the spread of (mtd, c) over layer t.
  template <class T, class F>
  void Spread(int t, const T& mtd, double c, F&& f) const {
    ConcWeights(c, [&](int j, double wc) {
      MtdWeights(mtd, [&](int i, const T& wm) { f(Index(t, i, j), wm * wc); });
    });
  }

 private:
  int horizon_;
  Axis mtd_, conc_;
};

}  // namespace rdfl
