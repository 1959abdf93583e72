#pragma once
// "navigation": the scalable benchmark domain of docs/performance.md — an N × N
// stochastic grid world whose size is a flag (--domain-option size=N, 4·N² state-action
// pairs: N = 16 gives 10³, N = 112 gives 5·10⁴, N = 500 gives 10⁶). docs/domains/navigation.md.
//
// States s = y·N + x; actions a ∈ {north, east, south, west}. Each step lands at one of
// five offsets k ∈ {north, east, south, west, stay}; an offset leaving the grid bumps
// into the wall (the agent stays). The offset is drawn from softmax(ℓ(s, a)) with
//   true:   ℓ_k = κ*·[k = a] + σ*·[k = stay] + river(y)·[k = east] + vortex(x)·[k = north]
//   model:  ℓ_k = θ_move·[k = a] + θ_stay·[k = stay] + θ_east·[k = east] + θ_north·[k = north]
// The true drift varies across the grid (an eastward river strongest mid-height, a
// north/south vortex that flips sign across the width); the model's four constants
// cannot represent it — misspecified in the way decision-focused learning cares about.
// Reward bases (per state): r1 a checkerboard of treasure, r0 diagonal stripes minus a
// move cost. γ = 0.95 (option gamma), τ = 0.2, d0 uniform.
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

struct NavigationOptions {
  int size = 12;  // N: the grid is N × N
  double gamma = 0.95;
  double tau = 0.2;
  double period = 24.0;  // reward pattern period, in cells (independent of N)
};

// Per-state, per-offset destination of the N × N grid (walls bounce back to s).
class NavigationGrid {
 public:
  static constexpr int kActions = 4;
  static constexpr int kOffsets = 5;  // north, east, south, west, stay
  explicit NavigationGrid(int size);
  int size() const { return size_; }
  int num_states() const { return size_ * size_; }
  int Destination(int s, int k) const;
  // The shared sparsity pattern of P_θ and P*: s and its in-grid neighbours.
  const std::shared_ptr<const SparsityPattern>& pattern() const { return pattern_; }
  // slot(row, k): the pattern entry that offset k of row (s, a) adds its mass to.
  int slot(int row, int k) const { return slot_[row * kOffsets + k]; }

 private:
  int size_;
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<int> slot_;
};

class NavigationModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  explicit NavigationModel(const NavigationGrid& grid) : grid_(grid) {}
  int num_params() const override { return 4; }
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(4, -4.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(4, 6.0); }
  Eigen::VectorXd default_theta() const override;
  std::shared_ptr<const SparsityPattern> pattern() const override { return grid_.pattern(); }

 private:
  const NavigationGrid& grid_;
};

class NavigationDomain final : public BasicDomain<NavigationModel> {
 public:
  explicit NavigationDomain(NavigationOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;

 private:
  NavigationOptions options_;
  NavigationGrid grid_;
};

}  // namespace rdfl
