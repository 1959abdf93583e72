#pragma once
// "fruit-tree": Yang, Sun & Narasimhan (2019)'s six-objective fruit tree as MO-Gymnasium's
// fruit-tree-v0 defines it (docs/domains/fruit-tree.md): a full binary tree of depth d
// (option depth 5, 6 or 7), the agent starts at the root and goes left or right; the move
// onto a leaf pays the leaf's six nutrients and ends the episode (fruit_tree_leaves.h).
// States: the 2^d − 1 inner nodes; K = 6; γ = 1 by default (option gamma; every episode
// lasts d steps, and a leaf reached at step d pays γ^(d−1) times its vector, as
// MO-Gymnasium's pareto_front(γ) does).
//
// Problem instances per seed: seed 0 is the published tree (deterministic moves). Seed
// s > 0 makes the branches brittle: each fork v above the last inner row draws its own
// probability fall_v ~ U[0, 0.2] from the seed, and a move from v ends the episode with
// probability fall_v, nothing paid (the agent falls). A path's leaf is then paid with its
// forks' survival probability, so every deterministic policy still reaches at most one
// leaf and the CCS stays at most 2^d entries (a slip to the other child instead would mix
// leaves and make the 6-objective CCS too large to enumerate). The moves onto leaves (the
// last inner row's) never fail: their rows pay the leaf, in the model as in the truth.
//
// Model class (2 parameters, misspecified): "left" goes left with probability σ(θ_left)
// and right otherwise, "right" goes right with probability σ(θ_right): it has no fall (its
// rows sum to one), and at every seed the true moves that do not fall are deterministic,
// which the bounds θ ∈ [−4, 4] keep out of reach.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/basic_domain.h"

namespace rdfl {

struct FruitTreeOptions {
  int depth = 6;
  double gamma = 1.0;
  double tau = 0.1;
};

// The true dynamics: the fall probability of each fork v (heap order) above the last inner
// row, 2^(d−1) − 1 of them; all 0 at seed 0, else the seed's draws.
struct FruitTreeDynamics {
  std::vector<double> fall;
  static FruitTreeDynamics ForSeed(std::uint64_t seed, int forks);
};

class FruitTreeModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  FruitTreeModel(std::shared_ptr<const SparsityPattern> pattern, int inner_nodes, int last_row_start);
  int num_params() const override { return 2; }
  std::vector<std::string> param_names() const override { return {"left", "right"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(2, -4.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(2, 4.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(2, 2.0); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  int inner_nodes_, last_row_start_;
};

class FruitTreeDomain final : public BasicDomain<FruitTreeModel> {
 public:
  explicit FruitTreeDomain(std::uint64_t seed = 0, FruitTreeOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  const FruitTreeDynamics& dynamics() const { return dynamics_; }

 private:
  FruitTreeDynamics dynamics_;
};

}  // namespace rdfl
