#include "experiments/report/lambda_selection.h"

namespace rdfl {

LambdaSelection SelectLambda(const std::vector<DeltaPoint>& curve, double max_delta) {
  LambdaSelection s;
  for (const auto& p : curve) {
    if (!(p.delta <= max_delta)) continue;  // infeasible (the constraint of Eq 6)
    if (!s.smallest_feasible || p.lambda < s.smallest_feasible->lambda) s.smallest_feasible = p;
    if (!s.best_feasible || p.J_avg > s.best_feasible->J_avg ||
        (p.J_avg == s.best_feasible->J_avg && p.lambda < s.best_feasible->lambda))
      s.best_feasible = p;
  }
  return s;
}

}  // namespace rdfl
