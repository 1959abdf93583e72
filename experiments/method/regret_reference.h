#pragma once
// What regret is measured against (docs/math.md "Regret over the preference space"): the
// exact convex coverage set of a tabular domain's true MDP (solvers/exact_front.h), whose
// upper surface V*(w) = max_{U ∈ CCS} w·U is the best return any policy achieves at w,
// and the value vector of the uniform-random policy, the zero of "fraction captured".
//
// Both depend on the true MDP only, so they are computed once per distinct true MDP and
// process (RegretReferenceFor keys a small cache by a fingerprint of the true transitions,
// rewards, start distribution, γ and termination): compare's methods and regions and a
// sweep's cells on one domain instance share one computation.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/domain.h"
#include "solvers/linear_support.h"

namespace rdfl {

struct RegretReference {
  std::vector<CcsEntry> ccs;
  double epsilon = 0.0;  // the ε-CCS's ε: V*(w) ≤ VStar(w) + ε for every w
  int planner_calls = 0;
  double seconds = 0.0;  // of the CCS computation
  // The uniform-random policy's value vector (K), exact in the true MDP; none when it is not
  // proper (γ = 1 and some state cannot terminate under it).
  std::optional<Eigen::VectorXd> uniform_random;
  int num_bases() const { return ccs.empty() ? 0 : static_cast<int>(ccs.front().value.size()); }
  double VStar(const Preference& w) const { return CcsSurface(ccs, w); }
  // K = 2: the breakpoints of V* (where two entries' lines cross), ascending, in (0, 1).
  std::vector<double> Breakpoints() const;
};

// The reference of `domain`'s true MDP (computed on first use; thread-safe).
std::shared_ptr<const RegretReference> RegretReferenceFor(const Domain& domain);
// How many references the cache computed (a test checks that rows share them).
int RegretReferencesComputed();

}  // namespace rdfl
