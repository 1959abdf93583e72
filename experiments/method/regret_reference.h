#pragma once
// What regret is measured against (docs/math.md "Regret over the preference space"): the
// exact convex coverage set of a tabular domain's true MDP (solvers/exact_front.h), whose
// upper surface V*(w) = max_{U ∈ CCS} w·U is the best return any policy achieves at w,
// and the value vector of the uniform-random policy, the zero of "fraction captured".
//
// When the CCS is too large to enumerate within kMaxCcsPlannerCalls planner calls (cancer's
// finite-horizon grid has hundreds of entries per patient; fruit-tree at depth ≥ 6 needs
// thousands of corner weights), V*(w) is computed pointwise instead: exact policy iteration
// at each w asked for (solvers/deterministic_planner.h, warm-started, memoised). V* is then
// exact where it is evaluated, but its breakpoints are unknown, so the exact integrals that
// need them are left out (regret.h).
//
// Both depend on the true MDP only, so they are computed once per distinct true MDP and
// process (RegretReferenceFor keys a small cache by a fingerprint of the true transitions,
// rewards, start distribution, γ and termination): compare's methods and regions and a
// sweep's cells on one domain instance share one computation.
#include <Eigen/Core>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "core/domain.h"
#include "solvers/deterministic_planner.h"
#include "solvers/linear_support.h"

namespace rdfl {

inline constexpr int kMaxCcsPlannerCalls = 100;

class RegretReference {
 public:
  // The exact CCS, or (empty ccs) the pointwise planner on copies of the true MDP.
  RegretReference(const Problem& truth, const TransitionsD& P,
                  int max_ccs_planner_calls = kMaxCcsPlannerCalls);

  bool exact_ccs() const { return !ccs.empty(); }
  std::vector<CcsEntry> ccs;
  double epsilon = 0.0;      // V*(w) ≤ VStar(w) + ε for every w (ε-CCS, or the planner's round-off)
  int planner_calls = 0;     // of the CCS search (pointwise: the search abandoned at the budget)
  double value_scale = 1.0;  // 1 + the largest |V_k| at the simplex's vertices
  double seconds = 0.0;      // of the CCS computation
  // The uniform-random policy's value vector (K), exact in the true MDP; none when it is not
  // proper (γ = 1 and some state cannot terminate under it).
  std::optional<Eigen::VectorXd> uniform_random;
  int num_bases() const { return truth_.num_bases(); }
  // max_π w·V^π: the CCS's surface, or one exact policy iteration at w (thread-safe).
  double VStar(const Preference& w) const;
  // K = 2 with the exact CCS: the breakpoints of V* (where two entries' lines cross),
  // ascending, in (0, 1).
  std::vector<double> Breakpoints() const;

 private:
  Problem truth_;
  TransitionsD P_;
  mutable std::mutex mutex_;
  mutable std::unique_ptr<DeterministicPlanner> planner_;
  mutable std::vector<int> warm_;
  mutable std::map<std::vector<double>, double> memo_;
};

// The reference of `domain`'s true MDP (computed on first use; thread-safe).
std::shared_ptr<const RegretReference> RegretReferenceFor(const Domain& domain);
// How many references the cache computed (a test checks that rows share them).
int RegretReferencesComputed();

}  // namespace rdfl
