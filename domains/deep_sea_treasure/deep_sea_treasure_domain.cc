#include "domains/deep_sea_treasure/deep_sea_treasure_domain.h"

#include <array>
#include <cmath>
#include <random>

#include "core/error.h"
#include "core/rng.h"
#include "domains/common/mle.h"
#include "domains/common/sigmoid.h"

namespace rdfl {

namespace {

constexpr int kRows = 11, kCols = 10, kActions = 4;
constexpr std::array<int, kCols> kDepth = {1, 2, 3, 4, 4, 4, 7, 7, 9, 10};
constexpr std::array<double, kCols> kTreasure = {1, 2, 3, 5, 8, 16, 24, 50, 74, 124};
constexpr int kDr[kActions] = {-1, 1, 0, 0};  // up, down, left, right
constexpr int kDc[kActions] = {0, 0, -1, 1};

// Cell (r, c) → state index for the sea cells (row-major); −1 for rock and treasure.
struct Cells {
  std::array<std::array<int, kCols>, kRows> index{};
  int sea = 0;
  Cells() {
    for (auto& row : index) row.fill(-1);
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kCols; ++c)
        if (r < kDepth[c]) index[r][c] = sea++;
  }
};

DomainDefaults DeepSeaTreasureDefaults() {
  return DefaultsFrom({{"w-train", "0.5"},
                       {"pw", "uniform:0.3:0.7"},
                       {"pw-points", "9"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "2"}});
}

}  // namespace

DeepSeaTreasureDynamics DeepSeaTreasureDynamics::ForSeed(std::uint64_t seed) {
  DeepSeaTreasureDynamics d;
  if (seed == 0) return d;
  Rng rng(DeriveSeed(seed, 0xd57));
  d.current = std::uniform_real_distribution<double>(0.1, 0.3)(rng);
  return d;
}

DeepSeaTreasureModel::DeepSeaTreasureModel(std::shared_ptr<const SparsityPattern> pattern,
                                           std::vector<int> target)
    : pattern_(std::move(pattern)), target_(std::move(target)) {}

template <class T>
void DeepSeaTreasureModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < out.rows(); ++row) {
    const int s = row / kActions, t = target_[row];
    if (t < 0) continue;  // onto a treasure: the voyage ends, in the model as in the truth
    if (t == s) {
      out.At(row, s) += T(1.0);
      continue;
    }
    const T p = Sigmoid(theta[row % kActions]);
    out.At(row, t) += p;
    out.At(row, s) += T(1.0) - p;
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(DeepSeaTreasureModel)

DeepSeaTreasureDomain::DeepSeaTreasureDomain(std::uint64_t seed, DeepSeaTreasureOptions options)
    : BasicDomain(DeepSeaTreasureDefaults()), dynamics_(DeepSeaTreasureDynamics::ForSeed(seed)) {
  const Cells cells;
  const int n = cells.sea;
  std::vector<int> target(static_cast<std::size_t>(n) * kActions, -1);
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(n) * kActions);
  std::vector<int> depth_of(n);  // the sea row of each state
  problem_.num_states = n;
  problem_.num_actions = kActions;
  problem_.gamma = options.gamma;
  problem_.tau = options.tau;
  problem_.basis_names = {"r1: treasure value", "r0: -1 per move"};
  problem_.rewards = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n) * kActions, 2);
  problem_.start = Eigen::VectorXd::Zero(n);
  problem_.start[cells.index[0][0]] = 1.0;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const int s = cells.index[r][c];
      if (s < 0) continue;
      depth_of[s] = r;
      for (int a = 0; a < kActions; ++a) {
        const int row = s * kActions + a;
        problem_.rewards(row, 1) = -1.0;
        const int r2 = r + kDr[a], c2 = c + kDc[a];
        if (r2 >= 0 && r2 < kRows && c2 >= 0 && c2 < kCols && r2 == kDepth[c2]) {
          problem_.rewards(row, 0) = kTreasure[c2];  // onto a treasure: paid, and the voyage ends
          continue;
        }
        const bool sea = r2 >= 0 && r2 < kRows && c2 >= 0 && c2 < kCols && cells.index[r2][c2] >= 0;
        target[row] = sea ? cells.index[r2][c2] : s;
        rows[row] = {s, target[row]};
      }
    }
  // The moves onto a treasure end the voyage: their rows are empty, in the model as in the truth.
  std::vector<int> treasure_moves;
  for (int row = 0; row < n * kActions; ++row)
    if (target[row] < 0) treasure_moves.push_back(row);
  problem_.termination = Termination::Rows(std::move(treasure_moves));
  auto pattern = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, std::move(rows)));
  true_.pattern = pattern;
  true_.values.assign(pattern->nnz(), 0.0);
  // The move, or (seeds > 0, below the surface) the current holding the submarine where it is.
  for (int row = 0; row < n * kActions; ++row) {
    const int s = row / kActions, t = target[row];
    if (t < 0) continue;
    const double fail = t == s ? 1.0 : dynamics_.FailureAt(depth_of[s]);
    true_.values[pattern->FindOrMinusOne(row, t)] += 1.0 - fail;
    true_.values[pattern->FindOrMinusOne(row, s)] += fail;
  }
  model_ = std::make_unique<DeepSeaTreasureModel>(pattern, std::move(target));
}

Eigen::VectorXd DeepSeaTreasureDomain::FitMle(std::uint64_t seed) const {
  return FitExpectedCountsMle(*model_, true_, seed);
}

}  // namespace rdfl
