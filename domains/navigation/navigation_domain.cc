#include "domains/navigation/navigation_domain.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/memory_budget.h"
#include "domains/common/mle.h"

namespace rdfl {

namespace {

constexpr int kM = NavigationGrid::kActions;
constexpr int kK = NavigationGrid::kOffsets;
constexpr int kNorth = 0, kEast = 1, kSouth = 2, kWest = 3, kStay = 4;
constexpr double kPi = 3.14159265358979323846;

// The true environment's logit constants (the model learns one constant per feature).
constexpr double kTrueMove = 2.5, kTrueStay = 0.3, kRiver = 1.6, kVortex = 1.2, kMoveCost = 0.05;

// Softmax of five logits into probabilities, shifted by the largest value (as a double).
template <class T>
void Softmax5(const T* logits, T* p) {
  using std::exp;
  double shift = -1e300;
  for (int k = 0; k < kK; ++k) shift = std::max(shift, ValueOf(logits[k]));
  T sum(0.0);
  for (int k = 0; k < kK; ++k) sum += (p[k] = exp(logits[k] - shift));
  for (int k = 0; k < kK; ++k) p[k] /= sum;
}

}  // namespace

NavigationGrid::NavigationGrid(int size) : size_(size) {
  if (size < 2) throw InputError(Cat("navigation: size must be >= 2 (got ", size, ")"));
  // Measured peak: about 1 kB per state-action pair (train at size 100, 200, 400: 53, 158,
  // 600 MB), for the pattern, P*, P_θ, the Jet passes and the LU of the n × n system.
  const double pairs = 4.0 * size * size;
  RefuseIfItCannotFit(Cat("--domain-option size=", size), 1000.0 * pairs,
                      Cat(pairs, " state-action pairs at about 1 kB each"), "use a smaller size");
  const int n = num_states();
  std::vector<std::vector<int>> rows(static_cast<std::size_t>(n) * kM);
  for (int s = 0; s < n; ++s)
    for (int a = 0; a < kM; ++a)
      for (int k = 0; k < kK; ++k) rows[s * kM + a].push_back(Destination(s, k));
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, std::move(rows)));
  slot_.resize(static_cast<std::size_t>(n) * kM * kK);
  for (int row = 0; row < n * kM; ++row) {
    const auto begin = pattern_->col.begin() + pattern_->row_ptr[row];
    const auto end = pattern_->col.begin() + pattern_->row_ptr[row + 1];
    for (int k = 0; k < kK; ++k)
      slot_[row * kK + k] =
          static_cast<int>(std::lower_bound(begin, end, Destination(row / kM, k)) - pattern_->col.begin());
  }
}

int NavigationGrid::Destination(int s, int k) const {
  const int x = s % size_, y = s / size_;
  switch (k) {
    case kNorth:
      return y + 1 < size_ ? s + size_ : s;
    case kEast:
      return x + 1 < size_ ? s + 1 : s;
    case kSouth:
      return y > 0 ? s - size_ : s;
    case kWest:
      return x > 0 ? s - 1 : s;
    default:
      return s;
  }
}

std::vector<std::string> NavigationModel::param_names() const { return {"move", "stay", "east", "north"}; }

Eigen::VectorXd NavigationModel::default_theta() const {
  return (Eigen::VectorXd(4) << 2.0, 0.0, 0.5, 0.2).finished();
}

template <class T>
void NavigationModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  // The model's offset distribution depends on the action only: a 4 × 5 table.
  T table[kM][kK];
  for (int a = 0; a < kM; ++a) {
    T logits[kK];
    for (int k = 0; k < kK; ++k) logits[k] = T(0.0);
    logits[a] += theta[0];
    logits[kStay] += theta[1];
    logits[kEast] += theta[2];
    logits[kNorth] += theta[3];
    Softmax5(logits, table[a]);
  }
  out.Clear();
  for (int row = 0; row < out.rows(); ++row)
    for (int k = 0; k < kK; ++k) out.Entry(grid_.slot(row, k)) += table[row % kM][k];
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(NavigationModel)

namespace {

DomainDefaults NavigationDefaults() {
  return DefaultsFrom({{"w-train", "0.8"},
                       {"pw", "uniform:0.2:1"},
                       {"pw-points", "11"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "2"}});
}

}  // namespace

NavigationDomain::NavigationDomain(NavigationOptions options)
    : BasicDomain(NavigationDefaults()), options_(options), grid_(options.size) {
  model_ = std::make_unique<NavigationModel>(grid_);
  const int N = options_.size, n = grid_.num_states();
  problem_.num_states = n;
  problem_.num_actions = kM;
  problem_.gamma = options_.gamma;
  problem_.tau = options_.tau;
  problem_.basis_names = {"r1: checkerboard treasure", "r0: diagonal stripes minus a move cost"};
  problem_.rewards.resize(static_cast<Eigen::Index>(n) * kM, 2);
  problem_.start = Eigen::VectorXd::Constant(n, 1.0 / n);
  const double L = options_.period;
  const SparsityPattern& pat = *grid_.pattern();
  true_.pattern = grid_.pattern();
  true_.values.assign(pat.nnz(), 0.0);
  for (int s = 0; s < n; ++s) {
    const int x = s % N, y = s / N;
    const double r1 = std::cos(2 * kPi * x / L) * std::cos(2 * kPi * y / L);
    const double r0 = 0.5 * std::sin(2 * kPi * (x + y) / (1.5 * L));
    const double river = kRiver * std::sin(kPi * (y + 0.5) / N);
    const double vortex = kVortex * std::cos(kPi * (x + 0.5) / N);
    for (int a = 0; a < kM; ++a) {
      const int row = s * kM + a;
      problem_.rewards(row, 0) = r1;
      problem_.rewards(row, 1) = r0 - kMoveCost;
      double logits[kK] = {0, 0, 0, 0, 0}, p[kK];
      logits[a] += kTrueMove;
      logits[kStay] += kTrueStay;
      logits[kEast] += river;
      logits[kNorth] += vortex;
      Softmax5(logits, p);
      for (int k = 0; k < kK; ++k) true_.values[grid_.slot(row, k)] += p[k];
    }
  }
}

Eigen::VectorXd NavigationDomain::FitMle(std::uint64_t seed) const {
  // Exact expected transition counts under a uniform state-action distribution (the
  // limit of many samples), fitted by maximum likelihood.
  AdamOptions adam;
  adam.iterations = 200;
  adam.learning_rate = 0.05;
  return FitCountsMle(*model_, true_.values, adam, seed);
}

}  // namespace rdfl
