#pragma once
// The paper's multi-objective Mountain Car (§5.3, Table 3; facts in shared/domains.md §3;
// every choice below is argued in docs/domains/mountain-car.md).
//
// True environment: Gymnasium's MountainCar physics (MountainCarStep), episodes from
// position ~ U[−0.6, −0.4], velocity 0, truncated at 200 steps. Reward bases: basis 0
// is r1 = −1 per step, basis 1 is r0 = −0.1 per accelerating step (actions 0 and 2).
//
// Three views of it:
//  - the model (what rdfl learns): a coarse grid of (position, velocity) nodes (15×15)
//    with free successor logits per (node, action) over a 3×3 stencil of nodes around
//    where the true physics sends the node; P_θ = softmax of the logits. A Markov chain
//    on 225 nodes cannot reproduce the continuous dynamics: the misspecification.
//  - the true MDP for exact gradients: the same physics on a fine grid (81×81 by
//    default), each node's successor interpolated multilinearly onto the fine nodes;
//    the planner's Q is read there by multilinear interpolation (q_lift()).
//  - the reported returns: greedy rollouts in the continuous simulator from a fixed set
//    of start states drawn from the domain seed, undiscounted (SimulatedReturn).
// Positions span [−1.2, 0.5] on both grids: a car right of the goal line has already
// terminated, so no reachable state lies beyond it. Nodes with position 0.5 and
// velocity ≥ 0 are the goal: no successors, no reward. γ = 0.99 (γ = 1 is singular for
// a tabular policy that never reaches the goal).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/basic_domain.h"
#include "domains/common/grid.h"

namespace rdfl {

struct MountainCarOptions {
  int model_nodes = 15;  // per axis of the model grid (the paper's 15×15)
  int true_nodes = 81;   // per axis of the fine grid of the true MDP
  double gamma = 0.99;
  double tau = 0.1;  // soft-Bellman temperature (entropy bonus ≤ τ·log 3 per step)
  int mle_samples = 30000;
  int eval_starts = 50;    // start states of the reported rollouts
  std::uint64_t seed = 0;  // evaluation start states (MLE samples use FitMle's seed)
  // Default θ (restart 0 of DF/RDF, start of the MLE fit): "physics" puts the logits at
  // log(0.02 + interpolation weight of the true successor); "uniform" is all zeros.
  std::string prior = "physics";
  // The model class (docs/domains/mountain-car.md, "Misspecified model classes"):
  // "tabular" one logit per stencil entry; "physics" three parameters of a linearised
  // gravity (mountain_car_physics_model.h); "tied" 9 logits shared by all rows
  // (mountain_car_tied_model.h). All three share the tabular model's stencils.
  std::string model = "tabular";
};

// One step of Gymnasium's MountainCar (domains.md §3).
struct MountainCarState {
  double position = 0.0;
  double velocity = 0.0;
};
struct MountainCarStepResult {
  MountainCarState next;
  bool terminated = false;
};
MountainCarStepResult MountainCarStep(const MountainCarState& s, int action);

inline constexpr int kMountainCarActions = 3;
inline constexpr int kMountainCarHorizon = 200;
inline constexpr double kMountainCarGoal = 0.5;
// The reward bases of one step taking `action`: {r1, r0}.
double MountainCarTimeReward(int action);      // r1 = −1
double MountainCarThrottleReward(int action);  // r0 = −0.1 for actions 0 and 2

// A (position, velocity) grid on [−1.2, 0.5] × [−0.07, 0.07] with `nodes` per axis.
Grid MountainCarGrid(int nodes);
// Whether a grid node is a goal node (position at the goal line, velocity ≥ 0).
bool IsMountainCarGoalNode(const Grid& grid, int node);

class MountainCarModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  MountainCarModel(const Grid& grid, const std::string& prior);
  int num_params() const override { return pattern_->nnz(); }  // one logit per pattern entry
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override { return default_theta_; }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  const RowDependence* row_dependence() const override { return &deps_; }

  // The stencil entry of row `row` nearest to grid node `node` (per axis clamped into
  // the stencil). Used to assign sampled successors to pattern entries.
  int NearestEntry(int row, int node) const;

 private:
  const Grid& grid_;
  std::shared_ptr<const SparsityPattern> pattern_;
  RowDependence deps_;
  Eigen::VectorXd default_theta_;
};

class MountainCarDomain final : public BasicDomain<ModelClass> {
 public:
  explicit MountainCarDomain(MountainCarOptions options = {});
  const Problem& true_problem() const override { return true_problem_; }
  const QLift* q_lift() const override { return &lift_; }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override;

  // The undiscounted return of one greedy rollout from `start` with Q on `grid`.
  double Rollout(const Eigen::VectorXd& Q, const Grid& grid, const Preference& w, MountainCarState start,
                 int* steps = nullptr) const;
  const Grid& model_grid() const { return model_grid_; }
  const Grid& true_grid() const { return true_grid_; }
  const std::vector<double>& eval_start_positions() const { return eval_starts_; }
  // Counts per model pattern entry from `samples` transitions sampled uniformly over the
  // state box and the actions; `folded` (optional) receives how many successors fell
  // outside their row's stencil and were moved onto its nearest entry.
  std::vector<double> SampleCounts(std::uint64_t seed, int samples, int* folded = nullptr) const;

 private:
  MountainCarOptions options_;
  Grid model_grid_, true_grid_;
  Problem true_problem_;  // true_ (BasicDomain) is on these states, problem_ on the model's
  QLift lift_;
  std::vector<double> eval_starts_;
  // The tabular model on the model grid: owns the stencils every model class shares and
  // assigns MLE samples to pattern entries (model_ is the class planned with).
  std::unique_ptr<MountainCarModel> stencil_;
};

}  // namespace rdfl
