#pragma once
// "resource-gathering": Barrett & Narayanan (2008)'s three-objective gathering task as
// MO-Gymnasium's resource-gathering-v0 defines it (docs/domains/resource-gathering.md).
// A 5 × 5 grid, home H at the bottom centre (row 4, column 2), gold at (0, 2), a gem at
// (1, 4), enemies at (1, 2) and (0, 3). Four moves; a move off the grid stays. The cell
// the agent lands on (also when the move was blocked) decides: gold or gem is picked up;
// on an enemy cell the agent is killed with that enemy's attack probability (0.1 at seed
// 0; the episode ends); on H the
// episode ends and pays what is carried. Reward bases, in MO-Gymnasium's order:
// r1 = −1 when killed, r2 = +1 for gold brought home, r3 = +1 for the gem brought home.
// States (cell, has gold, has gem): 100. γ = 0.96 by default (option gamma): undiscounted,
// a policy that never returns home has value 0, and the soft planner's entropy bonus
// grows without bound.
//
// Problem instances per seed: seed 0 is the published task (each enemy kills with
// probability 0.1). Seed s > 0 draws each enemy's attack probability from U[0.05, 0.15],
// independently: which enemy is the more dangerous, and how much, varies by instance.
//
// Model class (4 parameters, misspecified): a move in direction a onto a non-home cell
// succeeds with probability σ(θ_a) and otherwise leaves the agent where it is (the attack
// probability of the cell it stays on still applies: the model knows the instance's
// enemies, whose expected −1 is in the reward r1); moves onto H never fail. The true moves
// are deterministic, which the bounds θ ∈ [−4, 4] keep out of reach.
#include <array>
#include <cstdint>
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

struct ResourceGatheringOptions {
  double gamma = 0.96;
  double tau = 0.01;  // at 0.02 and above even the greedy policy of the soft Q brings nothing home
};

// The true dynamics' parameters: the attack probabilities of the enemies at (1, 2) and
// (0, 3); seed 0's (0.1, 0.1), or the seed's draw.
struct ResourceGatheringDynamics {
  std::array<double, 2> attack = {0.1, 0.1};
  static ResourceGatheringDynamics ForSeed(std::uint64_t seed);
};

class ResourceGatheringModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  // target[row]: the state row (s, a) leads to when the move succeeds (−1: home, the
  // episode ends); survive[row]: the probability of not being killed on landing there.
  ResourceGatheringModel(std::shared_ptr<const SparsityPattern> pattern, std::vector<int> target,
                         std::vector<double> survive_target, std::vector<double> survive_here);
  int num_params() const override { return 4; }
  std::vector<std::string> param_names() const override { return {"up", "down", "left", "right"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(4, -4.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(4, 4.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(4, 2.0); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<int> target_;
  std::vector<double> survive_target_, survive_here_;
};

class ResourceGatheringDomain final : public BasicDomain<ResourceGatheringModel> {
 public:
  explicit ResourceGatheringDomain(std::uint64_t seed = 0, ResourceGatheringOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  const ResourceGatheringDynamics& dynamics() const { return dynamics_; }

 private:
  ResourceGatheringDynamics dynamics_;
};

}  // namespace rdfl
