#include "experiments/method/regret_reference.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <utility>

#include "core/error.h"
#include "solvers/exact_front.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

double RegretReference::VStar(const Preference& w) const {
  if (exact_ccs()) return CcsSurface(ccs, w);
  const std::vector<double> key(w.data(), w.data() + w.size());
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  if (!planner_) planner_ = std::make_unique<DeterministicPlanner>(truth_, P_);
  const DeterministicPolicy policy = planner_->Solve(w, warm_);
  warm_ = policy.action;
  const double v = w.dot(policy.value);
  memo_.emplace(key, v);
  return v;
}

std::vector<double> RegretReference::Breakpoints() const {
  std::vector<double> out;
  for (const auto& e : ccs)
    for (double w : {e.w_low, e.w_high})
      if (w > 0.0 && w < 1.0) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// FNV-1a over the bytes of everything that defines the true MDP.
class Fingerprint {
 public:
  template <class T>
  void Add(const T* data, std::size_t count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < count * sizeof(T); ++i) hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
  }
  template <class T>
  void Add(const T& value) {
    Add(&value, 1);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

std::uint64_t TrueMdpFingerprint(const Domain& domain) {
  const Problem& truth = domain.true_problem();
  const TransitionsD& P = domain.true_transitions();
  Fingerprint f;
  f.Add(truth.num_states);
  f.Add(truth.num_actions);
  f.Add(truth.gamma);
  f.Add(truth.rewards.rows());
  f.Add(truth.rewards.cols());
  f.Add(truth.rewards.data(), truth.rewards.size());
  f.Add(truth.start.data(), truth.start.size());
  f.Add(P.pattern->row_ptr.data(), P.pattern->row_ptr.size());
  f.Add(P.pattern->col.data(), P.pattern->col.size());
  f.Add(P.values.data(), P.values.size());
  f.Add(static_cast<int>(truth.termination.kind));
  f.Add(truth.termination.rows.data(), truth.termination.rows.size());
  return f.value();
}

std::optional<Eigen::VectorXd> UniformRandomValue(const Problem& truth, const TransitionsD& P) {
  const int K = truth.num_bases();
  const Eigen::VectorXd pi = Eigen::VectorXd::Constant(truth.num_rows(), 1.0 / truth.num_actions);
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  Eigen::VectorXd V(K);
  try {
    for (int k = 0; k < K; ++k)
      V[k] = evaluator.Evaluate(truth, P, truth.rewards.col(k), pi, false, "the uniform-random policy").J;
  } catch (const NumericalError&) {
    return std::nullopt;  // improper under γ = 1: no finite baseline
  }
  if (!V.allFinite()) return std::nullopt;
  return V;
}

struct Cache {
  std::mutex mutex;
  // Few entries: a sweep over seeds of a domain whose truth varies by seed holds one per seed.
  std::deque<std::pair<std::uint64_t, std::shared_ptr<const RegretReference>>> entries;
  int computed = 0;
};
Cache& TheCache() {
  static Cache cache;
  return cache;
}
constexpr std::size_t kCacheEntries = 16;

}  // namespace

std::shared_ptr<const RegretReference> RegretReferenceFor(const Domain& domain) {
  const std::uint64_t key = TrueMdpFingerprint(domain);
  Cache& cache = TheCache();
  // Held while computing: concurrent cells of one sweep then wait for one computation
  // instead of each doing it.
  std::lock_guard<std::mutex> lock(cache.mutex);
  for (const auto& [k, ref] : cache.entries)
    if (k == key) return ref;
  auto ref = std::make_shared<RegretReference>(domain.true_problem(), domain.true_transitions());
  cache.entries.emplace_back(key, ref);
  if (cache.entries.size() > kCacheEntries) cache.entries.pop_front();
  ++cache.computed;
  return ref;
}

RegretReference::RegretReference(const Problem& truth, const TransitionsD& P, int max_ccs_planner_calls)
    : truth_(truth), P_(P) {
  const auto start = std::chrono::steady_clock::now();
  ExactFrontOptions options;
  options.support.max_planner_calls = max_ccs_planner_calls;
  try {
    const ExactFront front = ComputeExactFront(truth_, P_, options);
    ccs = front.ccs.entries;
    epsilon = front.ccs.epsilon;
    planner_calls = front.ccs.planner_calls;
    for (auto& e : ccs) e.policy.clear();  // the policies are rdfl front's; regret needs the values
  } catch (const NumericalError&) {
    // Over the budget (or a planner failure, which VStar meets again and reports where).
    ccs.clear();
    planner_calls = max_ccs_planner_calls;
  } catch (const InputError& e) {  // the true MDP itself (a state that cannot terminate at γ = 1)
    throw NumericalError(Cat("the exact CCS of the true MDP cannot be computed: ", e.what()));
  }
  const int K = truth_.num_bases();
  for (int k = 0; k < K; ++k)
    value_scale = std::max(value_scale, 1.0 + std::abs(VStar(Eigen::VectorXd::Unit(K, k))));
  for (const auto& e : ccs) value_scale = std::max(value_scale, 1.0 + e.value.cwiseAbs().maxCoeff());
  // Pointwise: policy iteration stops at a Bellman residual of round-off (deterministic_planner.h).
  if (!exact_ccs()) epsilon = 1e-9 * value_scale;
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  uniform_random = UniformRandomValue(truth_, P_);
}

int RegretReferencesComputed() {
  Cache& cache = TheCache();
  std::lock_guard<std::mutex> lock(cache.mutex);
  return cache.computed;
}

}  // namespace rdfl
