#pragma once
// The worst-case regret over the support of P(w) (docs/math.md "Regret over the preference
// space"), found by search rather than read off a grid. The search sees the deployed
// method only through two callables, so that a test can plant a maximum:
//   deploy(w)  → the deployed policy's value vector V (K entries, exact in the true MDP)
//                and whether the policy is deterministic (greedy);
//   surface(w) → V*(w), the exact envelope.
// regret(w) = surface(w) − w·V(w).
//
// What makes the search exact for greedy deployments: while the deployed policy π stays
// the same, regret(w) = V*(w) − w·V^π is convex in w (V* is a maximum of linear functions),
// so its supremum over any segment on which π is deployed is at the segment's ends. Only
// the places where the deployed policy switches need to be located; two greedy policies
// are the same here when their value vectors agree to 1e-10 (relative): regret sees V only,
// and a switch of actions in states the policy never reaches changes nothing.
//  - K = 2, greedy: a grid over each interval of the support; every pair of neighbours
//    deploying different value vectors is bisected (recursively: a midpoint policy unlike both
//    ends splits the bracket) down to `switch_tolerance`, giving the piecewise-constant
//    profile of deployed policies. The worst case is the largest segment-end regret: exact
//    up to the tolerance, provided no policy is deployed only on a window narrower than
//    the grid spacing that starts and ends between two neighbours deploying the same
//    policy (such a window is invisible to any finite search of this kind).
//  - K = 2, soft: the policy moves continuously with w; the grid's local maxima are refined
//    by golden-section search on their neighbouring grid cells.
//  - K > 2: random samples of the support (Dirichlet(α) on the simplex) with the given
//    nodes; from the best few, the segments to their nearest samples deploying a different
//    policy are bisected (greedy), then a compass search along the directions e_i − e_j
//    with halving steps refines them (any policy).
//  - a discrete support (points:, --w): the maximum over its points, exactly.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/preference.h"

namespace rdfl {

struct DeployedValue {
  Eigen::VectorXd V;    // K: the deployed policy's return in each basis
  bool greedy = false;  // deterministic: constant between switches in w
};
using DeployFunction = std::function<DeployedValue(const Preference& w)>;
using SurfaceFunction = std::function<double(const Preference& w)>;

// Where P(w) has mass. K = 2: `intervals` of the scalar w (the weight of basis 0), or, when
// none, the discrete `points`. K > 2: the whole simplex under Dirichlet(`alpha`) (empty:
// the discrete `points` only).
struct RegretSupport {
  int bases = 2;
  std::vector<std::pair<double, double>> intervals;
  std::vector<double> alpha;
  std::vector<Preference> points;  // always searched (the quadrature's nodes)
  bool discrete() const { return bases == 2 ? intervals.empty() : alpha.empty(); }
};

struct WorstRegretOptions {
  int grid = 33;                   // K = 2: grid points per interval
  double switch_tolerance = 1e-6;  // bisection bracket, relative to the interval's length (K = 2) or 1
  int samples = 64;                // K > 2: random points of the simplex
  int starts = 4;                  // local refinements started from the best points
  // deploy() calls before the search stops (reported): a row's regret costs at most this
  // many plans beyond its J(avg)'s (cancer's deployed policies switch hundreds of times in w).
  int max_probes = 400;
  std::uint64_t seed = 0x7e9;  // of the K > 2 samples
  void Validate() const;       // InputError naming the field
};

// A stretch of w (K = 2) on which one greedy policy is deployed.
struct PolicySegment {
  double lo = 0.0, hi = 0.0;
  Eigen::VectorXd V;
};

struct WorstRegret {
  double regret = 0.0;
  Preference w;
  double sampled = 0.0;         // the largest regret at the initial grid / samples / points alone
  int probes = 0;               // deploy() calls
  bool budget_reached = false;  // max_probes stopped the search before it finished
  std::string method;           // "segments", "grid+golden-section", "samples+bisection+compass", "points"
  // K = 2 greedy over intervals: the profile of deployed policies, by interval then w.
  std::vector<PolicySegment> segments;
};

WorstRegret FindWorstRegret(const DeployFunction& deploy, const SurfaceFunction& surface,
                            const RegretSupport& support, const WorstRegretOptions& options = {});

}  // namespace rdfl
