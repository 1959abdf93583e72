// "windy-corridor": an rdfl domain plugin in one file (docs/writing-a-domain.md).
//
// A walker on the segment [0, N−1] steps left, stays or steps right; a wind that
// varies along the corridor pushes it: x' = x + dir + 0.6 sin(π x / (N−1)). Leaving
// the segment ends the episode. The model class believes in a constant wind:
// x' = x + θ0·dir + θ1 (speed θ0, wind θ1), which it cannot get right everywhere.
// Both are read on the grid of integer positions by linear interpolation, so P_θ is
// differentiable in θ. Reward bases: r1 = reaching the right end, r0 = the left end
// minus a small cost per step.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/domain.h"             // Domain, Problem
#include "core/domain_config.h"      // DomainConfig (--domain-option)
#include "core/model_class.h"        // ModelClass, RDFL_MODEL_CLASS_SCALARS
#include "core/plugin_api.h"         // PluginRegistrar, RDFL_PLUGIN
#include "core/rng.h"                // Rng, DeriveSeed
#include "core/transition_writer.h"  // TransitionWriter: the checked way to write P_θ
#include "core/transitions.h"        // SparsityPattern, TransitionsFromTriplets
#include "domains/common/grid.h"     // Grid, Axis: multilinear interpolation

namespace {

using namespace rdfl;

constexpr int kActions = 3;  // left, stay, right
constexpr double kPi = 3.14159265358979323846;
double Direction(int a) { return a - 1.0; }

// The true simulator: one step from x with action a.
double TrueStep(double x, int a, int nodes) {
  return x + Direction(a) + 0.6 * std::sin(kPi * x / (nodes - 1));
}

class CorridorModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  explicit CorridorModel(const Grid& grid) : grid_(grid) {
    // The pattern: every node x + θ0·dir + θ1 can touch for θ inside the bounds.
    std::vector<std::vector<int>> rows(grid.num_nodes() * kActions);
    for (int s = 0; s < grid.num_nodes(); ++s)
      for (int a = 0; a < kActions; ++a) {
        // x + θ0·dir + θ1 is linear in θ: its extremes are at the corners of the box.
        double lowest = 1e300, highest = -1e300;
        for (double speed : {lo_[0], hi_[0]})
          for (double wind : {lo_[1], hi_[1]}) {
            lowest = std::min(lowest, s + speed * Direction(a) + wind);
            highest = std::max(highest, s + speed * Direction(a) + wind);
          }
        const int first = static_cast<int>(std::floor(lowest));
        const int last = static_cast<int>(std::floor(highest)) + 1;
        for (int k = std::max(first, 0); k <= std::min(last, grid.num_nodes() - 1); ++k)
          rows[s * kActions + a].push_back(k);
      }
    pattern_ =
        std::make_shared<SparsityPattern>(SparsityPattern::FromRows(grid.num_nodes(), std::move(rows)));
  }
  int num_params() const override { return 2; }
  std::vector<std::string> param_names() const override { return {"speed", "wind"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector2d(lo_[0], lo_[1]); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector2d(hi_[0], hi_[1]); }
  Eigen::VectorXd default_theta() const override { return Eigen::Vector2d(0.9, 0.15); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  const Grid& grid_;
  double lo_[2] = {0.5, -0.8}, hi_[2] = {1.5, 0.8};
  std::shared_ptr<const SparsityPattern> pattern_;
};

// Written once over T (double and Jet): interpolate x' onto the nodes of the row.
template <class T>
void CorridorModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < pattern_->rows; ++row) {
    const T next = T(double(row / kActions)) + theta[0] * Direction(row % kActions) + theta[1];
    // out.Add checks that (row, node) is in the pattern: a missing entry is an error
    // naming it, never a write into another entry.
    grid_.Interpolate(&next, Grid::Outside::kDrop,
                      [&](int node, const T& weight) { out.Add(row, node, weight); });
  }
}
RDFL_DEFINE_MODEL_CLASS_SCALARS(CorridorModel)

class CorridorDomain final : public Domain {
 public:
  explicit CorridorDomain(int nodes) : grid_({Axis{0.0, 1.0, nodes}}), model_(grid_) {
    const int n = grid_.num_nodes();
    problem_.num_states = n;
    problem_.num_actions = kActions;
    problem_.gamma = 0.9;
    problem_.tau = 0.2;
    // Mass blown past either end leaves the corridor: the episode ends (kDrop below).
    problem_.termination = Termination::AnyRow();
    problem_.basis_names = {"r1: right end", "r0: left end, step cost"};
    problem_.rewards = Eigen::MatrixXd::Zero(n * kActions, 2);
    problem_.start = Eigen::VectorXd::Zero(n);
    problem_.start[n / 2] = 1.0;
    std::vector<Eigen::Triplet<double>> triplets;
    for (int s = 0; s < n; ++s)
      for (int a = 0; a < kActions; ++a) {
        const int row = s * kActions + a;
        problem_.rewards(row, 0) = s == n - 1 ? 1.0 : 0.0;
        problem_.rewards(row, 1) = (s == 0 ? 1.0 : 0.0) - (a == 1 ? 0.0 : 0.05);
        const double next = TrueStep(s, a, n);
        grid_.Interpolate(&next, Grid::Outside::kDrop,
                          [&](int node, double w) { triplets.emplace_back(row, node, w); });
      }
    true_ = TransitionsFromTriplets(n * kActions, n, triplets);
  }
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return true_; }

  // Least squares of the displacement x' − x on (dir, 1) over sampled true steps.
  Eigen::VectorXd FitMle(std::uint64_t seed) const override {
    Rng rng(DeriveSeed(seed, 0xc0));
    std::uniform_real_distribution<double> pos(0.0, grid_.num_nodes() - 1.0);
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (int i = 0; i < 2000; ++i) {
      const double x = pos(rng);
      const int a = static_cast<int>(rng() % kActions);
      const Eigen::Vector2d features(Direction(a), 1.0);
      normal += features * features.transpose();
      rhs += features * (TrueStep(x, a, grid_.num_nodes()) - x);
    }
    const Eigen::Vector2d theta = normal.ldlt().solve(rhs);
    return theta.cwiseMax(model_.lower_bounds()).cwiseMin(model_.upper_bounds());
  }

 private:
  Grid grid_;
  CorridorModel model_;
  Problem problem_;
  TransitionsD true_;
};

void RegisterCorridor(PluginRegistrar& registrar) {
  registrar.AddDomain("windy-corridor",
                      "1-D corridor with a varying wind, constant-wind model; option nodes (11)",
                      [](const DomainConfig& config) {
                        return std::make_unique<CorridorDomain>(config.GetInt("nodes", 11, 3, 1001));
                      });
}

}  // namespace

RDFL_PLUGIN("windy-corridor", RegisterCorridor)
