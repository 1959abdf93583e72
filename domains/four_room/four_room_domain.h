#pragma once
// "four-room": Sutton, Precup & Singh (1999)'s four rooms with two goals, a stochastic
// multi-objective benchmark (docs/domains/four-room.md). A 13 × 13 map (104 free cells),
// start in the top-left room, goal A in the top-right room, goal B in the bottom-right
// corner. A move succeeds with probability `success` and otherwise goes in one of the other
// three directions, uniformly; into a wall it stays. In the two right rooms a wind pushes
// the agent one cell south (where free) with probability `wind` instead of its move. On a
// goal cell every action pays that goal's reward basis (+1) and ends the episode. K = 2:
// r1 = goal A reached, r2 = goal B reached; A is nearer, B farther but with the wind in its
// favour, so γ makes them conflict.
//
// Seed 0 is the documented instance (success 2/3 as in Sutton et al., wind 0.1); seed s > 0
// draws success ~ U[0.6, 0.8] and wind ~ U[0.05, 0.2] from the seed: a family of true
// dynamics, so seeds are problem instances, not only optimiser restarts.
//
// Model class (4 parameters, misspecified): the move in direction a succeeds with
// probability σ(θ_a), otherwise one of the other three directions, uniformly; no wind.
#include <cstdint>
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

struct FourRoomOptions {
  double gamma = 0.95;
  double tau = 0.01;
};

// The true dynamics' two parameters: seed 0's (2/3, 0.1), or the seed's draw.
struct FourRoomDynamics {
  double success = 2.0 / 3.0;
  double wind = 0.1;
  static FourRoomDynamics ForSeed(std::uint64_t seed);
};

class FourRoomModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  // moves[row][d]: the state direction d leads to from row's state (itself into a wall);
  // empty for a goal's rows (the episode ends).
  FourRoomModel(std::shared_ptr<const SparsityPattern> pattern, std::vector<std::vector<int>> moves);
  int num_params() const override { return 4; }
  std::vector<std::string> param_names() const override { return {"up", "down", "left", "right"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(4, -4.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(4, 4.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(4, 1.0); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<std::vector<int>> moves_;
};

class FourRoomDomain final : public BasicDomain<FourRoomModel> {
 public:
  FourRoomDomain(std::uint64_t seed, FourRoomOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  const FourRoomDynamics& dynamics() const { return dynamics_; }

 private:
  FourRoomDynamics dynamics_;
};

}  // namespace rdfl
