#include "experiments/method/regret_reference.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <utility>

#include "core/error.h"
#include "solvers/exact_front.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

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
  const Problem& truth = domain.true_problem();
  ExactFront front;
  try {
    front = ComputeExactFront(truth, domain.true_transitions());
  } catch (const InputError& e) {  // the true MDP itself (a state that cannot terminate at γ = 1)
    throw NumericalError(Cat("the exact CCS of the true MDP cannot be computed: ", e.what()));
  }
  auto ref = std::make_shared<RegretReference>();
  ref->ccs = front.ccs.entries;
  ref->epsilon = front.ccs.epsilon;
  ref->planner_calls = front.ccs.planner_calls;
  ref->seconds = front.ccs.seconds;
  for (auto& e : ref->ccs) e.policy.clear();  // the policies are rdfl front's; regret needs the values
  ref->uniform_random = UniformRandomValue(truth, domain.true_transitions());
  cache.entries.emplace_back(key, ref);
  if (cache.entries.size() > kCacheEntries) cache.entries.pop_front();
  ++cache.computed;
  return ref;
}

int RegretReferencesComputed() {
  Cache& cache = TheCache();
  std::lock_guard<std::mutex> lock(cache.mutex);
  return cache.computed;
}

}  // namespace rdfl
