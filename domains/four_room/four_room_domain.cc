#include "domains/four_room/four_room_domain.h"

#include <algorithm>
#include <array>
#include <random>

#include "core/rng.h"
#include "domains/common/mle.h"
#include "domains/common/sigmoid.h"

namespace rdfl {

namespace {

constexpr int kActions = 4;
constexpr int kDr[kActions] = {-1, 1, 0, 0};  // up, down, left, right
constexpr int kDc[kActions] = {0, 0, -1, 1};
constexpr int kSize = 13;
// Sutton, Precup & Singh (1999), Fig. 2: walls '#', hallways at (3, 6), (6, 2), (7, 9), (10, 6).
constexpr std::array<const char*, kSize> kMap = {
    "#############",  //
    "#     #     #",  //
    "#     #     #",  //
    "#           #",  //
    "#     #     #",  //
    "#     #     #",  //
    "## ####     #",  //
    "#     ### ###",  //
    "#     #     #",  //
    "#     #     #",  //
    "#           #",  //
    "#     #     #",  //
    "#############",
};
constexpr int kStartR = 1, kStartC = 1, kGoalAR = 3, kGoalAC = 9, kGoalBR = 11, kGoalBC = 11;

bool Free(int r, int c) { return r >= 0 && r < kSize && c >= 0 && c < kSize && kMap[r][c] != '#'; }
bool Windy(int c) { return c >= 7; }  // the two right rooms

DomainDefaults FourRoomDefaults() {
  return DefaultsFrom({{"w-train", "0.7"},
                       {"pw", "uniform:0.2:0.8"},
                       {"pw-points", "7"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "2"}});
}

}  // namespace

FourRoomDynamics FourRoomDynamics::ForSeed(std::uint64_t seed) {
  FourRoomDynamics d;
  if (seed == 0) return d;
  Rng rng(DeriveSeed(seed, 0x4400));
  d.success = std::uniform_real_distribution<double>(0.6, 0.8)(rng);
  d.wind = std::uniform_real_distribution<double>(0.05, 0.2)(rng);
  return d;
}

FourRoomModel::FourRoomModel(std::shared_ptr<const SparsityPattern> pattern,
                             std::vector<std::vector<int>> moves)
    : pattern_(std::move(pattern)), moves_(std::move(moves)) {}

template <class T>
void FourRoomModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < out.rows(); ++row) {
    const std::vector<int>& to = moves_[row];
    if (to.empty()) continue;  // a goal: the episode ends
    const int a = row % kActions;
    const T p = Sigmoid(theta[a]);
    for (int d = 0; d < kActions; ++d) out.At(row, to[d]) += d == a ? p : (T(1.0) - p) / 3.0;
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(FourRoomModel)

FourRoomDomain::FourRoomDomain(std::uint64_t seed, FourRoomOptions options)
    : BasicDomain(FourRoomDefaults()), dynamics_(FourRoomDynamics::ForSeed(seed)) {
  std::array<std::array<int, kSize>, kSize> index{};
  int n = 0;
  for (int r = 0; r < kSize; ++r)
    for (int c = 0; c < kSize; ++c) index[r][c] = Free(r, c) ? n++ : -1;
  const int goal_a = index[kGoalAR][kGoalAC], goal_b = index[kGoalBR][kGoalBC];
  const int rows_total = n * kActions;
  problem_.num_states = n;
  problem_.num_actions = kActions;
  problem_.gamma = options.gamma;
  problem_.tau = options.tau;
  problem_.basis_names = {"r1: goal A (top-right room) reached", "r2: goal B (bottom-right corner) reached"};
  problem_.rewards = Eigen::MatrixXd::Zero(rows_total, 2);
  problem_.start = Eigen::VectorXd::Zero(n);
  problem_.start[index[kStartR][kStartC]] = 1.0;
  std::vector<std::vector<int>> moves(rows_total), columns(rows_total);
  std::vector<std::vector<double>> true_probability(rows_total);
  std::vector<int> ending;
  for (int r = 0; r < kSize; ++r)
    for (int c = 0; c < kSize; ++c) {
      const int s = index[r][c];
      if (s < 0) continue;
      auto step = [&](int d) { return Free(r + kDr[d], c + kDc[d]) ? index[r + kDr[d]][c + kDc[d]] : s; };
      for (int a = 0; a < kActions; ++a) {
        const int row = s * kActions + a;
        if (s == goal_a || s == goal_b) {  // every action pays the goal and ends the episode
          problem_.rewards(row, s == goal_a ? 0 : 1) = 1.0;
          ending.push_back(row);
          continue;
        }
        for (int d = 0; d < kActions; ++d) moves[row].push_back(step(d));
        // The truth: the move (success, else another direction), or in the right rooms the wind.
        const double wind = Windy(c) ? dynamics_.wind : 0.0;
        std::vector<std::pair<int, double>> next;
        for (int d = 0; d < kActions; ++d)
          next.push_back(
              {step(d), (1.0 - wind) * (d == a ? dynamics_.success : (1.0 - dynamics_.success) / 3.0)});
        if (wind > 0.0) next.push_back({step(1), wind});  // south, or stays against a wall
        std::sort(next.begin(), next.end());
        for (const auto& [col, p] : next) {
          if (!columns[row].empty() && columns[row].back() == col) {
            true_probability[row].back() += p;
          } else {
            columns[row].push_back(col);
            true_probability[row].push_back(p);
          }
        }
      }
    }
  problem_.termination = Termination::Rows(std::move(ending));
  auto pattern = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, columns));
  true_.pattern = pattern;
  true_.values.assign(pattern->nnz(), 0.0);
  for (int row = 0; row < rows_total; ++row)
    for (std::size_t k = 0; k < columns[row].size(); ++k)
      true_.values[pattern->FindOrMinusOne(row, columns[row][k])] = true_probability[row][k];
  model_ = std::make_unique<FourRoomModel>(pattern, std::move(moves));
}

Eigen::VectorXd FourRoomDomain::FitMle(std::uint64_t seed) const {
  return FitExpectedCountsMle(*model_, true_, seed);
}

}  // namespace rdfl
