#include "domains/mountain_car/mountain_car_domain.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "domains/common/mle.h"
#include "domains/mountain_car/mountain_car_physics_model.h"
#include "domains/mountain_car/mountain_car_tied_model.h"

namespace rdfl {

namespace {

// Gymnasium's MountainCar constants (domains.md §3).
constexpr double kMinPosition = -1.2;
constexpr double kMaxPosition = 0.6;
constexpr double kMaxSpeed = 0.07;
constexpr double kGoalVelocity = 0.0;
constexpr double kForce = 0.001;
constexpr double kGravity = 0.0025;
constexpr double kStartLo = -0.6, kStartHi = -0.4;

// Model logits live in this box: e^16 between two entries of a row is far beyond any
// probability the planner can tell from zero, and bounded logits keep Adam honest.
constexpr double kLogitLower = -8.0, kLogitUpper = 8.0;
// Default logits are log(kDefaultFloor + w) with w the interpolation weight of the true
// successor: every stencil entry keeps some mass, so the soft policy is smooth there.
constexpr double kDefaultFloor = 0.02;

// Per-axis index of the node nearest to coordinate x (clamped into the grid).
int NearestIndex(const Axis& ax, double x) {
  const int k = static_cast<int>(std::lround((x - ax.lo) / ax.step));
  return std::clamp(k, 0, ax.nodes - 1);
}

// A physics successor as grid coordinates: a terminated car sits on the goal line.
std::vector<double> SuccessorPoint(const MountainCarStepResult& r) {
  return {std::min(r.next.position, kMountainCarGoal), r.next.velocity};
}

// Start density on `grid`: the interpolation weights of position ~ U[−0.6, −0.4]
// (midpoint rule with many points), velocity 0.
Eigen::VectorXd StartDistribution(const Grid& grid) {
  Eigen::VectorXd d0 = Eigen::VectorXd::Zero(grid.num_nodes());
  constexpr int kPoints = 2000;
  for (int j = 0; j < kPoints; ++j) {
    const double x[2] = {kStartLo + (kStartHi - kStartLo) * (j + 0.5) / kPoints, 0.0};
    grid.Interpolate(x, Grid::Outside::kClamp, [&](int node, double w) { d0[node] += w / kPoints; });
  }
  return d0 / d0.sum();
}

// Rewards (n·m × 2) on a grid: goal nodes pay nothing (the episode is over there).
Eigen::MatrixXd GridRewards(const Grid& grid) {
  Eigen::MatrixXd R(grid.num_nodes() * kMountainCarActions, 2);
  for (int s = 0; s < grid.num_nodes(); ++s)
    for (int a = 0; a < kMountainCarActions; ++a) {
      const bool goal = IsMountainCarGoalNode(grid, s);
      R(s * kMountainCarActions + a, 0) = goal ? 0.0 : MountainCarTimeReward(a);
      R(s * kMountainCarActions + a, 1) = goal ? 0.0 : MountainCarThrottleReward(a);
    }
  return R;
}

Problem GridProblem(const Grid& grid, const MountainCarOptions& o) {
  Problem p;
  p.num_states = grid.num_nodes();
  p.num_actions = kMountainCarActions;
  p.gamma = o.gamma;
  p.tau = o.tau;
  // A step that reaches the goal ends the episode (no successor mass).
  p.termination = Termination::AnyRow();
  p.basis_names = {"r1: -1 per time step", "r0: -0.1 per accelerating step"};
  p.rewards = GridRewards(grid);
  p.start = StartDistribution(grid);
  return p;
}

}  // namespace

MountainCarStepResult MountainCarStep(const MountainCarState& s, int action) {
  if (action < 0 || action >= kMountainCarActions)
    throw InputError(Cat("mountain car: action ", action, " is not 0, 1 or 2"));
  MountainCarStepResult r;
  double velocity = s.velocity + (action - 1) * kForce - std::cos(3.0 * s.position) * kGravity;
  velocity = std::clamp(velocity, -kMaxSpeed, kMaxSpeed);
  double position = std::clamp(s.position + velocity, kMinPosition, kMaxPosition);
  if (position == kMinPosition && velocity < 0.0) velocity = 0.0;
  r.next = {position, velocity};
  r.terminated = position >= kMountainCarGoal && velocity >= kGoalVelocity;
  return r;
}

double MountainCarTimeReward(int) { return -1.0; }
double MountainCarThrottleReward(int action) { return action == 1 ? 0.0 : -0.1; }

Grid MountainCarGrid(int nodes) {
  if (nodes < 3)
    throw InputError(Cat("mountain car: a grid needs at least 3 nodes per axis (got ", nodes, ")"));
  return Grid({Axis{kMinPosition, (kMountainCarGoal - kMinPosition) / (nodes - 1), nodes},
               Axis{-kMaxSpeed, 2.0 * kMaxSpeed / (nodes - 1), nodes}});
}

bool IsMountainCarGoalNode(const Grid& grid, int node) {
  const auto k = grid.Unravel(node);
  return k[0] == grid.axis(0).nodes - 1 && grid.axis(1).node(k[1]) >= -1e-12;
}

// ---------------------------------------------------------------------------------
// The model class.

MountainCarModel::MountainCarModel(const Grid& grid, const std::string& prior) : grid_(grid) {
  const int n = grid.num_nodes();
  std::vector<std::vector<int>> rows(n * kMountainCarActions);
  for (int s = 0; s < n; ++s) {
    if (IsMountainCarGoalNode(grid, s)) continue;  // no successors: the episode is over
    const auto x = grid.Coordinates(s);
    for (int a = 0; a < kMountainCarActions; ++a) {
      // 3×3 nodes around the node nearest to the true successor, shifted to stay inside
      // the grid so that every row has 9 entries. It always holds the 2×2 cell that the
      // successor interpolates onto (one step moves less than one cell on a 15×15 grid).
      const auto next = SuccessorPoint(MountainCarStep({x[0], x[1]}, a));
      int center[2];
      for (int d = 0; d < 2; ++d)
        center[d] = std::clamp(NearestIndex(grid.axis(d), next[d]), 1, grid.axis(d).nodes - 2);
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          rows[s * kMountainCarActions + a].push_back(grid.Index({center[0] + i, center[1] + j}));
    }
  }
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, std::move(rows)));
  deps_.row_ptr = pattern_->row_ptr;  // row i depends on its own logits, entries row_ptr[i] …
  deps_.param.resize(pattern_->nnz());
  for (int e = 0; e < pattern_->nnz(); ++e) deps_.param[e] = e;

  default_theta_ =
      Eigen::VectorXd::Constant(pattern_->nnz(), prior == "uniform" ? 0.0 : std::log(kDefaultFloor));
  if (prior == "uniform") return;
  if (prior != "physics")
    throw InputError(Cat("mountain car: unknown prior '", prior, "' (accepted: physics, uniform)"));
  for (int s = 0; s < n; ++s) {
    if (IsMountainCarGoalNode(grid, s)) continue;
    const auto x = grid.Coordinates(s);
    for (int a = 0; a < kMountainCarActions; ++a) {
      const int row = s * kMountainCarActions + a;
      const auto next = SuccessorPoint(MountainCarStep({x[0], x[1]}, a));
      grid.Interpolate(next.data(), Grid::Outside::kClamp, [&](int node, double w) {
        const int e = NearestEntry(row, node);
        default_theta_[e] = std::log(std::exp(default_theta_[e]) + w);
      });
    }
  }
}

int MountainCarModel::NearestEntry(int row, int node) const {
  const int begin = pattern_->row_ptr[row], end = pattern_->row_ptr[row + 1];
  if (begin == end)
    throw InputError(Cat("mountain car model: row ", row, " (a goal node) has no successors"));
  // The stencil is a 3×3 block; its first entry is the block's lowest corner.
  const auto lo = grid_.Unravel(pattern_->col[begin]);
  auto k = grid_.Unravel(node);
  for (int d = 0; d < 2; ++d) k[d] = std::clamp(k[d], lo[d], lo[d] + 2);
  const int target = grid_.Index(k);
  const int e = pattern_->FindOrMinusOne(row, target);
  if (e < 0) throw NumericalError(Cat("mountain car model: the stencil of row ", row, " is not a 3x3 block"));
  return e;
}

std::vector<std::string> MountainCarModel::param_names() const {
  std::vector<std::string> names(pattern_->nnz());
  for (int row = 0; row < pattern_->rows; ++row)
    for (int e = pattern_->row_ptr[row]; e < pattern_->row_ptr[row + 1]; ++e) {
      const auto from = grid_.Unravel(row / kMountainCarActions), to = grid_.Unravel(pattern_->col[e]);
      names[e] = Cat("logit[x", from[0], ",v", from[1], ",a", row % kMountainCarActions, "->x", to[0], ",v",
                     to[1], "]");
    }
  return names;
}

Eigen::VectorXd MountainCarModel::lower_bounds() const {
  return Eigen::VectorXd::Constant(num_params(), kLogitLower);
}
Eigen::VectorXd MountainCarModel::upper_bounds() const {
  return Eigen::VectorXd::Constant(num_params(), kLogitUpper);
}

template <class T>
void MountainCarModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  for (int row = 0; row < pattern_->rows; ++row) {
    const int begin = pattern_->row_ptr[row], end = pattern_->row_ptr[row + 1];
    if (begin == end) continue;
    double shift = -1e300;  // the max logit, a double: exact derivatives, no overflow
    for (int e = begin; e < end; ++e) shift = std::max(shift, ValueOf(theta[e]));
    T sum(0.0);
    for (int e = begin; e < end; ++e) sum += (out.Entry(e) = exp(theta[e] - shift));  // one logit per entry
    for (int e = begin; e < end; ++e) out.Entry(e) /= sum;
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(MountainCarModel)

// ---------------------------------------------------------------------------------
// The domain.

namespace {

DomainDefaults MountainCarDefaults(const std::string& model) {
  // The same step relative to the parameter box for every class: 0.3 of the logits'
  // width 16; the physics parameters' boxes are 3, 3 and 1.7 wide (0.05 ≈ 0.3 · 3 / 16).
  const char* learning_rate = model == "physics" ? "0.05" : "0.3";
  return DefaultsFrom({{"w-train", "0.95"},
                       {"pw", "uniform:0.75:1"},
                       {"pw-points", "11"},
                       {"lambda", "1"},
                       {"learning-rate", learning_rate},
                       {"iterations", "60"},
                       {"restarts", "1"}});
}

}  // namespace

MountainCarDomain::MountainCarDomain(MountainCarOptions options)
    : BasicDomain(MountainCarDefaults(options.model)),
      options_(options),
      model_grid_(MountainCarGrid(options.model_nodes)),
      true_grid_(MountainCarGrid(options.true_nodes)) {
  if (!(options_.gamma > 0.0 && options_.gamma < 1.0))
    throw InputError(Cat("mountain car: gamma must be in (0, 1) (got ", options_.gamma,
                         "); gamma = 1 is singular for a policy that never reaches the goal"));
  problem_ = GridProblem(model_grid_, options_);
  true_problem_ = GridProblem(true_grid_, options_);
  stencil_ = std::make_unique<MountainCarModel>(model_grid_, options_.prior);
  if (options_.model == "tabular")
    model_ = std::make_unique<MountainCarModel>(model_grid_, options_.prior);
  else if (options_.model == "physics" && options_.prior != "physics")
    throw InputError(Cat("mountain car: --domain-option prior=", options_.prior,
                         " does not apply to model=physics (its default is the linearised true physics; "
                         "accepted with it: prior=physics)"));
  else if (options_.model == "physics")
    model_ = std::make_unique<MountainCarPhysicsModel>(model_grid_, stencil_->pattern());
  else if (options_.model == "tied")
    model_ =
        std::make_unique<MountainCarTiedModel>(model_grid_, stencil_->pattern(), stencil_->default_theta());
  else
    throw InputError(Cat("mountain car: --domain-option model: unknown '", options_.model,
                         "' (accepted: tabular, physics, tied)"));

  // True MDP: each fine node's deterministic successor interpolated onto the fine nodes;
  // a step reaching the goal terminates (no successor mass).
  std::vector<Eigen::Triplet<double>> triplets;
  for (int s = 0; s < true_grid_.num_nodes(); ++s) {
    if (IsMountainCarGoalNode(true_grid_, s)) continue;
    const auto x = true_grid_.Coordinates(s);
    for (int a = 0; a < kMountainCarActions; ++a) {
      const MountainCarStepResult r = MountainCarStep({x[0], x[1]}, a);
      if (r.terminated) continue;
      const double next[2] = {r.next.position, r.next.velocity};
      true_grid_.Interpolate(next, Grid::Outside::kClamp, [&](int node, double w) {
        triplets.emplace_back(s * kMountainCarActions + a, node, w);
      });
    }
  }
  true_ = TransitionsFromTriplets(true_problem_.num_rows(), true_grid_.num_nodes(), triplets);

  // Q lift: each fine node reads the model's Q by multilinear interpolation.
  std::vector<Eigen::Triplet<double>> lift;
  for (int x = 0; x < true_grid_.num_nodes(); ++x) {
    const auto c = true_grid_.Coordinates(x);
    model_grid_.Interpolate(c.data(), Grid::Outside::kClamp,
                            [&](int node, double w) { lift.emplace_back(x, node, w); });
  }
  lift_.resize(true_grid_.num_nodes(), model_grid_.num_nodes());
  lift_.setFromTriplets(lift.begin(), lift.end());

  // Reported rollouts start at stratified positions in [−0.6, −0.4] drawn from the seed.
  Rng rng(DeriveSeed(options_.seed, 0x5747));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < options_.eval_starts; ++i)
    eval_starts_.push_back(kStartLo + (kStartHi - kStartLo) * (i + u(rng)) / options_.eval_starts);
}

std::vector<double> MountainCarDomain::SampleCounts(std::uint64_t seed, int samples, int* folded) const {
  const auto& pat = *stencil_->pattern();
  std::vector<double> counts(pat.nnz(), 0.0);
  Rng rng(DeriveSeed(seed, 0x3c1e));
  std::uniform_real_distribution<double> pos(kMinPosition, kMountainCarGoal), vel(-kMaxSpeed, kMaxSpeed);
  std::uniform_int_distribution<int> act(0, kMountainCarActions - 1);
  if (folded) *folded = 0;
  for (int i = 0; i < samples; ++i) {
    const MountainCarState s{pos(rng), vel(rng)};
    const int a = act(rng);
    // Aggregation: a continuous state belongs to its nearest node, and so does its successor.
    const int from = model_grid_.Index(
        {NearestIndex(model_grid_.axis(0), s.position), NearestIndex(model_grid_.axis(1), s.velocity)});
    if (IsMountainCarGoalNode(model_grid_, from)) continue;  // goal rows are not learned
    const auto next = SuccessorPoint(MountainCarStep(s, a));
    const int to = model_grid_.Index(
        {NearestIndex(model_grid_.axis(0), next[0]), NearestIndex(model_grid_.axis(1), next[1])});
    const int row = from * kMountainCarActions + a;
    const int e = stencil_->NearestEntry(row, to);
    if (folded && pat.col[e] != to) ++*folded;
    counts[e] += 1.0;
  }
  return counts;
}

Eigen::VectorXd MountainCarDomain::FitMle(std::uint64_t seed) const {
  AdamOptions adam;
  adam.iterations = 400;
  adam.learning_rate = 0.1;
  return FitCountsMle(*model_, SampleCounts(seed, options_.mle_samples), adam, seed);
}

double MountainCarDomain::Rollout(const Eigen::VectorXd& Q, const Grid& grid, const Preference& w,
                                  MountainCarState s, int* steps) const {
  double J = 0.0;
  int t = 0;
  while (t < kMountainCarHorizon) {
    // Q at the continuous state by multilinear interpolation, then the greedy action.
    double q[kMountainCarActions] = {0.0, 0.0, 0.0};
    const double x[2] = {s.position, s.velocity};
    grid.Interpolate(x, Grid::Outside::kClamp, [&](int node, double weight) {
      for (int a = 0; a < kMountainCarActions; ++a) q[a] += weight * Q[node * kMountainCarActions + a];
    });
    const int a = static_cast<int>(std::max_element(q, q + kMountainCarActions) - q);
    J += w[0] * MountainCarTimeReward(a) + w[1] * MountainCarThrottleReward(a);
    ++t;
    const MountainCarStepResult r = MountainCarStep(s, a);
    if (r.terminated) break;
    s = r.next;
  }
  if (steps) *steps = t;
  return J;
}

std::optional<double> MountainCarDomain::SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w,
                                                         PolicyKind kind, double,
                                                         bool planned_on_truth) const {
  if (kind != PolicyKind::kGreedy) return std::nullopt;  // soft policy: exact evaluation in the fine MDP
  const Grid& grid = planned_on_truth ? true_grid_ : model_grid_;
  if (Q.size() != grid.num_nodes() * kMountainCarActions)
    throw InputError(Cat("mountain car: Q has ", Q.size(), " entries; the ",
                         planned_on_truth ? "true" : "model", " grid needs ",
                         grid.num_nodes() * kMountainCarActions));
  double total = 0.0;
  for (double x0 : eval_starts_) total += Rollout(Q, grid, w, {x0, 0.0});
  return total / static_cast<double>(eval_starts_.size());
}

}  // namespace rdfl
