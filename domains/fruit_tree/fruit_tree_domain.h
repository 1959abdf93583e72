#pragma once
// "fruit-tree": Yang, Sun & Narasimhan (2019)'s six-objective fruit tree as MO-Gymnasium's
// fruit-tree-v0 defines it (docs/domains/fruit-tree.md): a full binary tree of depth d
// (option depth 5, 6 or 7), the agent starts at the root and goes left or right; the move
// onto a leaf pays the leaf's six nutrients and ends the episode (fruit_tree_leaves.h).
// States: the 2^d − 1 inner nodes; K = 6; γ = 1 by default (option gamma; every episode
// lasts d steps, and a leaf reached at step d pays γ^(d−1) times its vector, as
// MO-Gymnasium's pareto_front(γ) does).
//
// Model class (2 parameters, misspecified): "left" goes left with probability σ(θ_left)
// and right otherwise, "right" goes right with probability σ(θ_right); the true moves are
// deterministic, which the bounds θ ∈ [−4, 4] keep out of reach.
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

struct FruitTreeOptions {
  int depth = 6;
  double gamma = 1.0;
  double tau = 0.1;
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
  explicit FruitTreeDomain(FruitTreeOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
};

}  // namespace rdfl
