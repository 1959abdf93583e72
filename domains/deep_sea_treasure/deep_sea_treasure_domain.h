#pragma once
// "deep-sea-treasure": Vamplew et al. (2011)'s benchmark multi-objective MDP
// (docs/domains/deep-sea-treasure.md). An 11-row × 10-column sea; the submarine starts at
// the top-left cell; column c's floor holds a treasure at depth d_c = 1, 2, 3, 4, 4, 4, 7,
// 7, 9, 10 worth 1, 2, 3, 5, 8, 16, 24, 50, 74, 124, with rock below it. Four moves, a
// move off the grid or into rock stays. Reward bases: r1 the treasure, r0 = −1 per move.
//
// States: the 51 sea cells. The move onto a treasure pays it (and −1) and ends the
// voyage (its row is empty), as in Vamplew et al. and MO-Gymnasium, so discounted
// returns are theirs too: a treasure reached in L moves pays γ^(L−1)·v. γ = 0.99 by
// default (option gamma; gamma=1 is Vamplew's undiscounted task, which the exact planner
// solves from a proper start policy, but whose soft-Bellman fixed point does not exist at
// w = 1, where wandering forever earns τ log 4 per move and costs nothing).
//
// Problem instances per seed: seed 0 is Vamplew et al.'s deterministic sea. Seed s > 0
// draws a current ~ U[0.1, 0.3] from the seed: below the surface a move from a cell r rows
// deep fails (the submarine stays) with probability current·r/9, up to `current` at the
// deepest sea row; a move onto a treasure never fails, as in the model (the row pays the
// treasure, so a failed one would pay it without reaching it).
//
// Model class (4 parameters, misspecified): a move in direction a succeeds with
// probability σ(θ_a) and otherwise leaves the submarine where it is (a move onto a
// treasure never fails, so no treasure is paid twice). It cannot hold a failure rate that
// grows with depth (seeds > 0) nor, at seed 0, deterministic moves, which the bounds
// θ ∈ [−4, 4] keep out of reach (σ(4) ≈ 0.982).
#include <cstdint>
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

struct DeepSeaTreasureOptions {
  double gamma = 0.99;
  double tau = 0.1;
};

// The true dynamics' one parameter: seed 0's (no current), or the seed's draw.
struct DeepSeaTreasureDynamics {
  double current = 0.0;
  static DeepSeaTreasureDynamics ForSeed(std::uint64_t seed);
  // The probability that a move from a cell in sea row `row` (0: the surface) fails.
  double FailureAt(int row) const { return current * row / 9.0; }
};

class DeepSeaTreasureModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  // target[s·4 + a]: the cell move a leads to in the truth (s itself when blocked), −1 for
  // a move onto a treasure (the row terminates).
  DeepSeaTreasureModel(std::shared_ptr<const SparsityPattern> pattern, std::vector<int> target);
  int num_params() const override { return 4; }
  std::vector<std::string> param_names() const override { return {"up", "down", "left", "right"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(4, -4.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(4, 4.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(4, 2.0); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<int> target_;
};

class DeepSeaTreasureDomain final : public BasicDomain<DeepSeaTreasureModel> {
 public:
  explicit DeepSeaTreasureDomain(std::uint64_t seed = 0, DeepSeaTreasureOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  const DeepSeaTreasureDynamics& dynamics() const { return dynamics_; }

 private:
  DeepSeaTreasureDynamics dynamics_;
};

}  // namespace rdfl
