#pragma once
// The convex coverage set (CCS) of a multi-objective MDP under linear scalarisation, by
// optimistic linear support (Roijers, Whiteson & Oliehoek 2014; Roijers 2016, ch. 4) over
// an exact single-objective planner (docs/math.md "Exact fronts").
//
// The partial CCS S defines the upper surface u(w) = max_{V ∈ S} w·V on the simplex, a
// convex piecewise-linear function; its corner weights are the vertices of its pieces.
// Each unchecked corner is handed to the planner; a value vector that beats u there by
// more than ε joins S, and the corners are updated. When every corner is checked, S is an
// ε-CCS: V*(w) − u(w) ≤ ε (+ the planner's own error) for every w of the simplex, since
// V* − w·U is convex on U's piece and so is largest at one of its corners.
//
// Corner weights are exact: each solves the K × K system of Σ w = 1 and K − 1 active
// constraints (w·V = w·U for neighbouring entries U, or w_k = 0); for K = 2 these are the
// breakpoints where two entries' lines cross.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "core/preference.h"

namespace rdfl {

// What the planner returns at a weight: the value vector of an optimal deterministic
// policy and the policy itself (one action per state).
struct PlannedValue {
  Eigen::VectorXd value;
  std::vector<int> policy;
};
using ScalarisedPlanner = std::function<PlannedValue(const Preference& w)>;

struct LinearSupportOptions {
  // Absolute: a planner value joins the CCS only if it beats u(w) by more than ε.
  // Negative: round-off level, 1e-9 · (1 + the largest |value| of the first solution).
  double epsilon = -1.0;
  int max_planner_calls = 100000;  // NumericalError beyond
  void Validate() const;           // InputError naming the field
};

struct CcsEntry {
  Eigen::VectorXd value;            // K
  std::vector<int> policy;          // one action per state
  std::vector<Preference> corners;  // the vertices of the region where it is optimal
  double w_low = 0, w_high = 0;     // K = 2: the region as an interval of w (weight of basis 0)
};

struct VisitedCorner {
  Preference w;
  double surface = 0.0;   // u(w) before the call (−inf for the first)
  double planner = 0.0;   // w·V of the planner's solution
  bool improved = false;  // the solution joined the CCS
};

struct CcsResult {
  std::vector<CcsEntry> entries;  // K = 2: the envelope's pieces by increasing w; else in order of discovery
  std::vector<VisitedCorner> visited;
  double epsilon = 0.0;  // the ε used
  int planner_calls = 0;
  double seconds = 0.0;
};

CcsResult OptimisticLinearSupport(const ScalarisedPlanner& planner, int num_bases,
                                  const LinearSupportOptions& options = {});

// max_{U ∈ entries} w·U.
double CcsSurface(const std::vector<CcsEntry>& entries, const Preference& w);

}  // namespace rdfl
