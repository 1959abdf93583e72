#include "domains/chain/chain_domain.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "domains/common/mle.h"

namespace rdfl {

namespace {

constexpr int kStates = 8;
constexpr int kActions = 3;
constexpr int kOffsets = 3;  // landing offsets −1, 0, +1
constexpr double kContinue = 0.97;
constexpr int kStateParams = kStates * kOffsets;
constexpr int kParams = kStateParams + kActions * kOffsets;

int Successor(int s, int k) { return (s + k - 1 + kStates) % kStates; }

// The successors of a row, sorted by state index, and the offset each came from.
std::vector<std::pair<int, int>> SortedSuccessors(int s) {
  std::vector<std::pair<int, int>> out;
  for (int k = 0; k < kOffsets; ++k) out.emplace_back(Successor(s, k), k);
  std::sort(out.begin(), out.end());
  return out;
}

// A fixed pseudo-random number in [−1, 1] for (a, b, c).
double Hash(int a, int b, int c) {
  const std::uint64_t h = SplitMix64((static_cast<std::uint64_t>(a) << 40) ^
                                     (static_cast<std::uint64_t>(b) << 20) ^ static_cast<std::uint64_t>(c));
  return 2.0 * static_cast<double>(h >> 11) / 9007199254740992.0 - 1.0;
}

}  // namespace

SlipperyRingModel::SlipperyRingModel() {
  std::vector<std::vector<int>> rows(kStates * kActions);
  deps_.row_ptr.assign(1, 0);
  for (int s = 0; s < kStates; ++s)
    for (int a = 0; a < kActions; ++a) {
      for (int k = 0; k < kOffsets; ++k) rows[s * kActions + a].push_back(Successor(s, k));
      for (int k = 0; k < kOffsets; ++k) deps_.param.push_back(s * kOffsets + k);
      for (int k = 0; k < kOffsets; ++k) deps_.param.push_back(kStateParams + a * kOffsets + k);
      deps_.row_ptr.push_back(static_cast<int>(deps_.param.size()));
    }
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(kStates, std::move(rows)));
}

int SlipperyRingModel::num_params() const { return kParams; }

std::vector<std::string> SlipperyRingModel::param_names() const {
  std::vector<std::string> names;
  for (int s = 0; s < kStates; ++s)
    for (int k = 0; k < kOffsets; ++k) names.push_back(Cat("u[s=", s, ",k=", k - 1, "]"));
  for (int a = 0; a < kActions; ++a)
    for (int k = 0; k < kOffsets; ++k) names.push_back(Cat("g[a=", a, ",k=", k - 1, "]"));
  return names;
}

Eigen::VectorXd SlipperyRingModel::lower_bounds() const { return Eigen::VectorXd::Constant(kParams, -6.0); }
Eigen::VectorXd SlipperyRingModel::upper_bounds() const { return Eigen::VectorXd::Constant(kParams, 6.0); }

Eigen::VectorXd SlipperyRingModel::default_theta() const {
  Eigen::VectorXd theta(kParams);
  for (int j = 0; j < kParams; ++j) theta[j] = Hash(7, j, 1);
  for (int a = 0; a < kActions; ++a) theta[kStateParams + a * kOffsets + a] += 1.5;  // intended move likelier
  return theta;
}

template <class T>
void SlipperyRingModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  for (int s = 0; s < kStates; ++s)
    for (int a = 0; a < kActions; ++a) {
      T logits[kOffsets];
      double shift = -1e300;
      for (int k = 0; k < kOffsets; ++k) {
        logits[k] = theta[s * kOffsets + k] + theta[kStateParams + a * kOffsets + k];
        shift = std::max(shift, ValueOf(logits[k]));
      }
      T e[kOffsets], sum(0.0);
      for (int k = 0; k < kOffsets; ++k) sum += (e[k] = exp(logits[k] - shift));
      const int row = s * kActions + a;
      const auto succ = SortedSuccessors(s);
      for (int q = 0; q < kOffsets; ++q) out.InRow(row, q) = kContinue * e[succ[q].second] / sum;
    }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(SlipperyRingModel)

namespace {

DomainDefaults SlipperyRingDefaults() {
  return DefaultsFrom({{"w-train", "0.7"},
                       {"pw", "uniform:0.3:1"},
                       {"pw-points", "8"},
                       {"lambda", "1"},
                       {"learning-rate", "0.05"},
                       {"iterations", "80"},
                       {"restarts", "2"}});
}

}  // namespace

SlipperyRingDomain::SlipperyRingDomain() : BasicDomain(SlipperyRingDefaults()) {
  model_ = std::make_unique<SlipperyRingModel>();
  problem_.num_states = kStates;
  problem_.num_actions = kActions;
  problem_.gamma = 0.95;
  problem_.tau = 0.2;
  problem_.termination = Termination::AnyRow();  // every step continues with probability 0.97
  problem_.basis_names = {"r1: goal state 5", "r0: move cost and hazard state 2"};
  problem_.rewards.resize(kStates * kActions, 2);
  problem_.start = Eigen::VectorXd::Constant(kStates, 1.0 / kStates);
  std::vector<Eigen::Triplet<double>> triplets;
  for (int s = 0; s < kStates; ++s)
    for (int a = 0; a < kActions; ++a) {
      const int row = s * kActions + a;
      problem_.rewards(row, 0) = s == 5 ? 1.0 : 0.0;
      problem_.rewards(row, 1) = (a == 1 ? 0.0 : -0.3) + (s == 2 ? -0.5 : 0.0);
      // True offset logits with an (s, a) interaction the model cannot represent.
      double p[kOffsets], sum = 0.0;
      for (int k = 0; k < kOffsets; ++k) sum += (p[k] = std::exp(2.0 * (k == a) + 1.5 * Hash(s, a, k)));
      for (int k = 0; k < kOffsets; ++k) triplets.emplace_back(row, Successor(s, k), kContinue * p[k] / sum);
    }
  true_ = TransitionsFromTriplets(kStates * kActions, kStates, triplets);
}

Eigen::VectorXd SlipperyRingDomain::FitMle(std::uint64_t seed) const {
  // Sample transitions uniformly over (s, a) in the true MDP; count landings per entry.
  Rng rng(DeriveSeed(seed, 0x51));
  const auto& pat = *model_->pattern();
  std::vector<double> counts(pat.nnz(), 0.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 4000; ++i) {
    const int row = static_cast<int>(u(rng) * kStates * kActions) % (kStates * kActions);
    double x = u(rng);
    for (int e = true_.pattern->row_ptr[row]; e < true_.pattern->row_ptr[row + 1]; ++e) {
      x -= true_.values[e];
      if (x < 0) {
        const int next = true_.pattern->col[e];
        for (int f = pat.row_ptr[row]; f < pat.row_ptr[row + 1]; ++f)
          if (pat.col[f] == next) counts[f] += 1.0;
        break;
      }
    }
  }
  AdamOptions adam;
  adam.iterations = 300;
  adam.learning_rate = 0.05;
  return FitCountsMle(*model_, counts, adam, seed);
}

namespace {
constexpr int kCoarse = kStates / 2;
constexpr int kCoarseParams = kCoarse * kActions * kOffsets;
int CoarseSuccessor(int c, int k) { return (c + k - 1 + kCoarse) % kCoarse; }
}  // namespace

AggregatedRingModel::AggregatedRingModel() {
  std::vector<std::vector<int>> rows(kCoarse * kActions);
  deps_.row_ptr.assign(1, 0);
  for (int c = 0; c < kCoarse; ++c)
    for (int a = 0; a < kActions; ++a) {
      const int row = c * kActions + a;
      for (int k = 0; k < kOffsets; ++k) {
        rows[row].push_back(CoarseSuccessor(c, k));
        deps_.param.push_back(row * kOffsets + k);
      }
      deps_.row_ptr.push_back(static_cast<int>(deps_.param.size()));
    }
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(kCoarse, std::move(rows)));
}

int AggregatedRingModel::num_params() const { return kCoarseParams; }
Eigen::VectorXd AggregatedRingModel::lower_bounds() const {
  return Eigen::VectorXd::Constant(kCoarseParams, -6.0);
}
Eigen::VectorXd AggregatedRingModel::upper_bounds() const {
  return Eigen::VectorXd::Constant(kCoarseParams, 6.0);
}
Eigen::VectorXd AggregatedRingModel::default_theta() const {
  Eigen::VectorXd theta(kCoarseParams);
  for (int j = 0; j < kCoarseParams; ++j)
    theta[j] = Hash(11, j, 3) + (j % kOffsets == (j / kOffsets) % kActions ? 1.0 : 0.0);
  return theta;
}

template <class T>
void AggregatedRingModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  for (int row = 0; row < kCoarse * kActions; ++row) {
    const int c = row / kActions;
    double shift = -1e300;
    for (int k = 0; k < kOffsets; ++k) shift = std::max(shift, ValueOf(theta[row * kOffsets + k]));
    T e[kOffsets], sum(0.0);
    for (int k = 0; k < kOffsets; ++k) sum += (e[k] = exp(theta[row * kOffsets + k] - shift));
    std::vector<std::pair<int, int>> succ;
    for (int k = 0; k < kOffsets; ++k) succ.emplace_back(CoarseSuccessor(c, k), k);
    std::sort(succ.begin(), succ.end());
    for (int q = 0; q < kOffsets; ++q) out.InRow(row, q) = kContinue * e[succ[q].second] / sum;
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(AggregatedRingModel)

AggregatedRingDomain::AggregatedRingDomain() {
  const Problem& fine = ring_.problem();
  problem_ = fine;
  problem_.num_states = kCoarse;
  problem_.start = Eigen::VectorXd::Constant(kCoarse, 1.0 / kCoarse);
  problem_.rewards = Eigen::MatrixXd::Zero(kCoarse * kActions, fine.num_bases());
  for (int x = 0; x < kStates; ++x)
    for (int a = 0; a < kActions; ++a)
      problem_.rewards.row((x / 2) * kActions + a) += 0.5 * fine.rewards.row(x * kActions + a);
  // Ring state x sits at coarse coordinate x/2 − 0.25: interpolate between the two
  // nearest coarse states (periodically).
  std::vector<Eigen::Triplet<double>> t;
  for (int x = 0; x < kStates; ++x) {
    const double u = x / 2.0 - 0.25;
    const int lo = static_cast<int>(std::floor(u));
    const double frac = u - lo;
    t.emplace_back(x, (lo + kCoarse) % kCoarse, 1.0 - frac);
    t.emplace_back(x, (lo + 1) % kCoarse, frac);
  }
  lift_.resize(kStates, kCoarse);
  lift_.setFromTriplets(t.begin(), t.end());
}

Eigen::VectorXd AggregatedRingDomain::FitMle(std::uint64_t seed) const {
  // Aggregated transition frequencies of the true ring under a uniform state-action
  // distribution, fitted by maximum likelihood (exact expected counts, no sampling).
  const auto& pat = *model_.pattern();
  const TransitionsD& P = ring_.true_transitions();
  std::vector<double> counts(pat.nnz(), 0.0);
  for (int i = 0; i < P.rows(); ++i) {
    const int row = (i / kActions / 2) * kActions + i % kActions;
    for (int e = P.pattern->row_ptr[i]; e < P.pattern->row_ptr[i + 1]; ++e) {
      const int target = P.pattern->col[e] / 2;
      for (int f = pat.row_ptr[row]; f < pat.row_ptr[row + 1]; ++f)
        if (pat.col[f] == target) counts[f] += P.values[e];
    }
  }
  AdamOptions adam;
  adam.iterations = 300;
  return FitCountsMle(model_, counts, adam, seed);
}

}  // namespace rdfl
