#include "domains/resource_gathering/resource_gathering_domain.h"

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/rng.h"
#include "domains/common/mle.h"
#include "domains/common/sigmoid.h"

namespace rdfl {

namespace {

constexpr int kSize = 5, kActions = 4;
constexpr int kHome = 4 * kSize + 2, kGold = 0 * kSize + 2, kGem = 1 * kSize + 4;
constexpr int kEnemy1 = 1 * kSize + 2, kEnemy2 = 0 * kSize + 3;
constexpr int kDr[kActions] = {-1, 1, 0, 0};  // up, down, left, right
constexpr int kDc[kActions] = {0, 0, -1, 1};

int State(int cell, int gold, int gem) { return (cell * 2 + gold) * 2 + gem; }

DomainDefaults ResourceGatheringDefaults() {
  return DefaultsFrom({{"w-train", "0.2/0.4/0.4"},
                       {"pw", "simplex:4"},
                       {"pw-points", "10"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "2"}});
}

}  // namespace

ResourceGatheringDynamics ResourceGatheringDynamics::ForSeed(std::uint64_t seed) {
  ResourceGatheringDynamics d;
  if (seed == 0) return d;
  Rng rng(DeriveSeed(seed, 0x26a));
  std::uniform_real_distribution<double> attack(0.05, 0.15);
  for (double& p : d.attack) p = attack(rng);
  return d;
}

ResourceGatheringModel::ResourceGatheringModel(std::shared_ptr<const SparsityPattern> pattern,
                                               std::vector<int> target, std::vector<double> survive_target,
                                               std::vector<double> survive_here)
    : pattern_(std::move(pattern)),
      target_(std::move(target)),
      survive_target_(std::move(survive_target)),
      survive_here_(std::move(survive_here)) {}

template <class T>
void ResourceGatheringModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < out.rows(); ++row) {
    const int s = row / kActions, t = target_[row];
    if (t < 0) continue;  // onto home: the episode ends, in the model as in the truth
    if (t == s) {
      out.At(row, s) += T(survive_here_[row]);
      continue;
    }
    const T p = Sigmoid(theta[row % kActions]);
    out.At(row, t) += p * survive_target_[row];
    out.At(row, s) += (T(1.0) - p) * survive_here_[row];
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(ResourceGatheringModel)

ResourceGatheringDomain::ResourceGatheringDomain(std::uint64_t seed, ResourceGatheringOptions options)
    : BasicDomain(ResourceGatheringDefaults()), dynamics_(ResourceGatheringDynamics::ForSeed(seed)) {
  // The probability of being killed on landing on `cell` (0 off the enemies).
  const auto kill = [this](int cell) {
    return cell == kEnemy1 ? dynamics_.attack[0] : cell == kEnemy2 ? dynamics_.attack[1] : 0.0;
  };
  const int n = kSize * kSize * 4, rows_total = n * kActions;
  std::vector<int> target(rows_total, -1);
  std::vector<double> survive_target(rows_total, 1.0), survive_here(rows_total, 1.0);
  std::vector<std::vector<int>> rows(rows_total);
  problem_.num_states = n;
  problem_.num_actions = kActions;
  problem_.gamma = options.gamma;
  problem_.tau = options.tau;
  problem_.basis_names = {"r1: -1 when killed by an enemy", "r2: gold brought home", "r3: gem brought home"};
  problem_.rewards = Eigen::MatrixXd::Zero(rows_total, 3);
  problem_.start = Eigen::VectorXd::Zero(n);
  problem_.start[State(kHome, 0, 0)] = 1.0;
  for (int cell = 0; cell < kSize * kSize; ++cell)
    for (int gold = 0; gold < 2; ++gold)
      for (int gem = 0; gem < 2; ++gem) {
        const int s = State(cell, gold, gem), r = cell / kSize, c = cell % kSize;
        for (int a = 0; a < kActions; ++a) {
          const int row = s * kActions + a;
          const int r2 = r + kDr[a], c2 = c + kDc[a];
          const int land = (r2 >= 0 && r2 < kSize && c2 >= 0 && c2 < kSize) ? r2 * kSize + c2 : cell;
          survive_here[row] = 1.0 - kill(cell);
          if (land == kHome) {  // the episode ends and pays what is carried
            problem_.rewards(row, 1) = gold;
            problem_.rewards(row, 2) = gem;
            continue;
          }
          const int t = State(land, gold || land == kGold, gem || land == kGem);
          target[row] = t;
          survive_target[row] = 1.0 - kill(land);
          if (kill(land) > 0.0) problem_.rewards(row, 0) = -kill(land);  // not −0 elsewhere
          rows[row] = {s, t};
        }
      }
  // The episode ends on the move home (an empty row) and, with the enemy's attack
  // probability, on a move from or onto an enemy: those rows sum below one, in the model as in the truth.
  std::vector<int> ending;
  for (int row = 0; row < rows_total; ++row)
    if (target[row] < 0 || survive_here[row] < 1.0 || survive_target[row] < 1.0) ending.push_back(row);
  problem_.termination = Termination::Rows(std::move(ending));
  auto pattern = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, std::move(rows)));
  true_.pattern = pattern;
  true_.values.assign(pattern->nnz(), 0.0);
  for (int row = 0; row < rows_total; ++row)
    if (target[row] >= 0) true_.values[pattern->FindOrMinusOne(row, target[row])] = survive_target[row];
  model_ = std::make_unique<ResourceGatheringModel>(pattern, std::move(target), std::move(survive_target),
                                                    std::move(survive_here));
}

Eigen::VectorXd ResourceGatheringDomain::FitMle(std::uint64_t seed) const {
  return FitExpectedCountsMle(*model_, true_, seed);
}

}  // namespace rdfl
