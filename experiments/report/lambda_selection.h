// Which λ of a sweep a practitioner who states δ should deploy (issue 31, class 7). Two
// rules read the same δ(λ) curve and can disagree:
//  - the paper's Fig 6 rule: the smallest λ whose training-return loss δ(λ) is within D
//    (small λ weigh the robust term most);
//  - Eq 6 itself: maximise J(avg) subject to δ ≤ D, i.e. the feasible λ with the best J(avg).
// They agree when J(avg) falls as λ grows; they differ when a larger feasible λ has a higher
// J(avg) (for instance when δ < 0 everywhere, RDF beating DF at w_train too).
#pragma once

#include <optional>
#include <vector>

#include "experiments/report/aggregate.h"

namespace rdfl {

struct LambdaSelection {
  std::optional<DeltaPoint> smallest_feasible;  // paper Fig 6; empty if no λ has δ ≤ D
  std::optional<DeltaPoint> best_feasible;      // paper Eq 6; ties go to the smaller λ
  bool rules_differ() const {
    return smallest_feasible && best_feasible && smallest_feasible->lambda != best_feasible->lambda;
  }
};

// `curve` as DeltaCurve gives it (any order); `max_delta` is D.
LambdaSelection SelectLambda(const std::vector<DeltaPoint>& curve, double max_delta);

}  // namespace rdfl
