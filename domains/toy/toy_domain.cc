#include "domains/toy/toy_domain.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "domains/common/defaults_for_bases.h"

namespace rdfl {

double ToySquareWave(double s1) { return std::fmod(s1, 5.0) < 2.5 ? 5.0 : -1.0; }
double ToyQuadratic(double s2) { return s2 <= 13.0 ? 200.0 * (s2 / 13.0) * (s2 / 13.0) - 1.0 : -201.0; }

namespace {

constexpr int kActions = 2;

// Nodes at k·h ≤ box.
int NodesPerAxis(const ToyOptions& o) { return static_cast<int>(std::floor(o.box / o.spacing + 1e-9)) + 1; }

Grid MakeGrid(const ToyOptions& o) {
  const int nodes = NodesPerAxis(o);
  return Grid({Axis{0.0, o.spacing, nodes}, Axis{0.0, o.spacing, nodes}});
}

// The same nodes in units of the spacing. Steps are interpolated here, as k + c/h: a
// coordinate that does not move is then the integer k exactly, whereas k·h read back
// as (k·h)/h can land an ulp below k (h = 0.4: (3·0.4)/0.4 = 2.9999999999999996) and
// spread a sliver of mass onto the neighbouring node, outside the pattern.
Grid MakeIndexGrid(const ToyOptions& o) {
  const int nodes = NodesPerAxis(o);
  return Grid({Axis{0.0, 1.0, nodes}, Axis{0.0, 1.0, nodes}});
}

}  // namespace

ToyModel::ToyModel(const ToyOptions& options) : grid_(MakeIndexGrid(options)), options_(options) {
  // Every node that s + c·a can touch for c in [c_lower, c_upper], in the arithmetic of
  // FillRow (k + c/h), so that the pattern and the interpolation agree to the bit.
  const Grid& grid = grid_;
  const double h = options.spacing;
  std::vector<std::vector<int>> rows(grid.num_nodes() * kActions);
  for (int s = 0; s < grid.num_nodes(); ++s)
    for (int a = 0; a < kActions; ++a) {
      const Axis& ax = grid.axis(a);
      auto k = grid.Unravel(s);
      const int k_lo = static_cast<int>(std::floor(static_cast<double>(k[a]) + options.c_lower / h));
      const int k_hi = static_cast<int>(std::floor(static_cast<double>(k[a]) + options.c_upper / h)) + 1;
      for (int kk = k_lo; kk <= std::min(k_hi, ax.nodes - 1); ++kk) {
        k[a] = kk;
        rows[s * kActions + a].push_back(grid.Index(k));
      }
    }
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(grid.num_nodes(), std::move(rows)));
}

template <class T>
void ToyModel::FillRow(int row, const T& step, TransitionWriter<T>& out) const {
  const int s = row / kActions, a = row % kActions;
  const auto k = grid_.Unravel(s);
  T next[2] = {T(static_cast<double>(k[0])), T(static_cast<double>(k[1]))};
  next[a] += step / options_.spacing;
  grid_.Interpolate(next, Grid::Outside::kDrop,
                    [&](int node, const T& weight) { out.Add(row, node, weight); });
}

template <class T>
void ToyModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int row = 0; row < pattern_->rows; ++row) FillRow(row, theta[0], out);
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(ToyModel)

namespace {

DomainDefaults ToyDefaults() {
  return DefaultsFrom({{"w-train", "1"},
                       {"pw", "uniform:0.5:1"},
                       {"pw-points", "11"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "8"}});
}

}  // namespace

ToyDomain::ToyDomain(ToyOptions options)
    : BasicDomain(DefaultsForBases(ToyDefaults(), options.bases)),
      options_(options),
      grid_(MakeGrid(options)) {
  const Grid index_grid = MakeIndexGrid(options_);
  const int n = grid_.num_nodes();
  problem_.num_states = n;
  problem_.num_actions = kActions;
  problem_.gamma = 1.0;
  problem_.tau = 0.5;
  // Mass that leaves the box ends the episode (kDrop); which rows lose it depends on θ.
  problem_.termination = Termination::AnyRow();
  problem_.basis_names = {"r1: square wave in s1", "r0: quadratic in s2"};
  if (options_.bases == 3) problem_.basis_names.push_back("r2: -1 per step (time cost)");
  problem_.rewards.resize(n * kActions, options_.bases);
  problem_.start = Eigen::VectorXd::Zero(n);
  problem_.start[grid_.Index({0, 0})] = 1.0;
  std::vector<Eigen::Triplet<double>> triplets;
  for (int s = 0; s < n; ++s) {
    const auto x = grid_.Coordinates(s);
    for (int a = 0; a < kActions; ++a) {
      const int row = s * kActions + a;
      const bool stays = x[a] + options_.theta_true[a] <= options_.box;
      problem_.rewards(row, 0) = stays ? ToySquareWave(x[0]) : 0.0;
      problem_.rewards(row, 1) = stays ? ToyQuadratic(x[1]) : 0.0;
      if (options_.bases == 3) problem_.rewards(row, 2) = stays ? kToyStepCost : 0.0;
      if (!stays) continue;
      const auto k = grid_.Unravel(s);
      double next[2] = {static_cast<double>(k[0]), static_cast<double>(k[1])};  // in units of h, as the model
      next[a] += options_.theta_true[a] / options_.spacing;
      index_grid.Interpolate(next, Grid::Outside::kDrop,
                             [&](int node, double weight) { triplets.emplace_back(row, node, weight); });
    }
  }
  true_ = TransitionsFromTriplets(n * kActions, n, triplets);
  model_ = std::make_unique<ToyModel>(options_);
}

Eigen::VectorXd ToyDomain::FitMle(std::uint64_t seed) const {
  // Least squares for s' = s + c·a (Gaussian noise): c = mean displacement along a.
  Rng rng(DeriveSeed(seed, 0x70c));
  std::uniform_real_distribution<double> pos(0.0, options_.box);
  std::bernoulli_distribution coin(0.5);
  double sum = 0.0;
  for (int i = 0; i < options_.mle_samples; ++i) {
    const double s[2] = {pos(rng), pos(rng)};
    const int a = coin(rng) ? 1 : 0;
    const double displacement = (s[a] + options_.theta_true[a]) - s[a];
    sum += displacement;
  }
  const double c = sum / options_.mle_samples;
  return Eigen::VectorXd::Constant(1, std::clamp(c, options_.c_lower, options_.c_upper));
}

std::optional<double> ToyDomain::SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w,
                                                 PolicyKind kind, double, bool) const {
  if (kind != PolicyKind::kGreedy) return std::nullopt;  // the soft policy: exact evaluation on the grid
  double s[2] = {0.0, 0.0}, J = 0.0;
  for (int step = 0; step < 100000; ++step) {
    // Q at the continuous state by multilinear interpolation of the planner's grid Q.
    double q[kActions] = {0.0, 0.0};
    grid_.Interpolate(s, Grid::Outside::kClamp, [&](int node, double weight) {
      for (int a = 0; a < kActions; ++a) q[a] += weight * Q[node * kActions + a];
    });
    const int a = q[1] > q[0] ? 1 : 0;
    double next[2] = {s[0], s[1]};
    next[a] += options_.theta_true[a];
    if (next[0] > options_.box || next[1] > options_.box) return J;
    J += w[0] * ToySquareWave(s[0]) + w[1] * ToyQuadratic(s[1]);
    if (options_.bases == 3) J += w[2] * kToyStepCost;
    s[0] = next[0];
    s[1] = next[1];
  }
  throw NumericalError("toy simulator: an episode exceeded 100000 steps");
}

}  // namespace rdfl
