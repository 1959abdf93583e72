#include "domains/fruit_tree/fruit_tree_domain.h"

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/rng.h"
#include "domains/common/mle.h"
#include "domains/common/sigmoid.h"
#include "domains/fruit_tree/fruit_tree_leaves.h"

namespace rdfl {

namespace {

constexpr int kBases = 6;

// Node v (heap order: children 2v + 1, 2v + 2) of the tree.
const double* Leaf(int depth, int index) {
  switch (depth) {
    case 5:
      return fruit_tree::kLeaves5[index];
    case 6:
      return fruit_tree::kLeaves6[index];
    default:
      return fruit_tree::kLeaves7[index];
  }
}

DomainDefaults FruitTreeDefaults() {
  return DefaultsFrom({{"w-train", "0.3/0.2/0.2/0.1/0.1/0.1"},
                       {"pw", "simplex:2"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "40"},
                       {"restarts", "2"}});
}

}  // namespace

FruitTreeDynamics FruitTreeDynamics::ForSeed(std::uint64_t seed, int forks) {
  FruitTreeDynamics d;
  d.fall.assign(forks, 0.0);
  if (seed == 0) return d;
  Rng rng(DeriveSeed(seed, 0xf7));
  std::uniform_real_distribution<double> fall(0.0, 0.2);
  for (double& p : d.fall) p = fall(rng);
  return d;
}

FruitTreeModel::FruitTreeModel(std::shared_ptr<const SparsityPattern> pattern, int inner_nodes,
                               int last_row_start)
    : pattern_(std::move(pattern)), inner_nodes_(inner_nodes), last_row_start_(last_row_start) {}

template <class T>
void FruitTreeModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int v = 0; v < last_row_start_; ++v) {  // inner nodes above the last inner row
    const T left = Sigmoid(theta[0]), right = Sigmoid(theta[1]);
    out.At(2 * v, 2 * v + 1) += left;
    out.At(2 * v, 2 * v + 2) += T(1.0) - left;
    out.At(2 * v + 1, 2 * v + 2) += right;
    out.At(2 * v + 1, 2 * v + 1) += T(1.0) - right;
  }
  (void)inner_nodes_;
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(FruitTreeModel)

FruitTreeDomain::FruitTreeDomain(std::uint64_t seed, FruitTreeOptions options)
    : BasicDomain(FruitTreeDefaults()) {
  const int d = options.depth;
  if (d < 5 || d > 7) throw InputError(Cat("fruit-tree: depth must be 5, 6 or 7, got ", d));
  const int n = (1 << d) - 1,
            last_row_start = (1 << (d - 1)) - 1;  // inner nodes; first of the last inner row
  dynamics_ = FruitTreeDynamics::ForSeed(seed, last_row_start);
  problem_.num_states = n;
  problem_.num_actions = 2;
  problem_.gamma = options.gamma;
  problem_.tau = options.tau;
  problem_.basis_names = {"protein", "carbs", "fats", "vitamins", "minerals", "water"};
  problem_.rewards = Eigen::MatrixXd::Zero(2 * n, kBases);
  problem_.start = Eigen::VectorXd::Zero(n);
  problem_.start[0] = 1.0;
  std::vector<std::vector<int>> rows(2 * n);
  for (int v = 0; v < n; ++v)
    for (int a = 0; a < 2; ++a) {
      const int child = 2 * v + 1 + a;
      if (v >= last_row_start) {  // the child is leaf (child − n) of the last row: paid, then the end
        const double* leaf = Leaf(d, child - n);
        for (int k = 0; k < kBases; ++k) problem_.rewards(2 * v + a, k) = leaf[k];
      } else {
        rows[2 * v + a] = {2 * v + 1, 2 * v + 2};
      }
    }
  // The moves from the last inner row pay a leaf and end the episode: empty rows. At seeds
  // > 0 a move from a fork with fall_v > 0 may end it too.
  std::vector<int> ending;
  for (int v = 0; v < last_row_start; ++v)
    if (dynamics_.fall[v] > 0.0) ending.insert(ending.end(), {2 * v, 2 * v + 1});
  for (int row = 2 * last_row_start; row < 2 * n; ++row) ending.push_back(row);
  problem_.termination = Termination::Rows(std::move(ending));
  auto pattern = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(n, std::move(rows)));
  true_.pattern = pattern;
  true_.values.assign(pattern->nnz(), 0.0);
  for (int v = 0; v < last_row_start; ++v)  // the move, unless the agent falls
    for (int a = 0; a < 2; ++a)
      true_.values[pattern->FindOrMinusOne(2 * v + a, 2 * v + 1 + a)] = 1.0 - dynamics_.fall[v];
  model_ = std::make_unique<FruitTreeModel>(pattern, n, last_row_start);
}

Eigen::VectorXd FruitTreeDomain::FitMle(std::uint64_t seed) const {
  return FitExpectedCountsMle(*model_, true_, seed);
}

}  // namespace rdfl
