#pragma once
// Multi-objective metrics of a set of deployed vector returns (one per policy, one entry
// per reward basis), as MO-Gymnasium and morl-baselines define them (docs/sweeps.md,
// "Multi-objective metrics"):
//  - the hypervolume of the points that dominate a reference point r: the Lebesgue
//    measure of ∪_i [r, V_i], in (return units)^K;
//  - the expected utility over P(w), EUM = Σ_j c_j max_i w_j·V_i: at each test
//    preference the best policy of the set is used, so EUM ≥ Σ_j c_j w_j·V_j (J_avg).
#include <Eigen/Core>
#include <vector>

namespace rdfl {

// Exact, any K ≥ 1: a sweep over the sorted points for K = 2, WFG (While, Bradstreet &
// Barone 2012) above, on the non-dominated points (docs/performance.md, "Hypervolume":
// a 6-objective CCS of 128 entries in milliseconds). A point not above r in every
// coordinate contributes nothing; an empty set has hypervolume 0. Throws InputError when
// a point's size differs from r's.
double Hypervolume(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& reference);

// The reference point rdfl uses when none is given: per basis, the lowest coordinate of
// `points` minus a tenth of their range (1 when the range is 0), so that every point
// dominates it (`rdfl plot`'s groups and `rdfl front`'s CCS). Empty for no points.
Eigen::VectorXd ReferenceBelow(const std::vector<Eigen::VectorXd>& points);

// EUM for the test preferences `w` (each of size K) with quadrature weights `c`.
double ExpectedUtility(const std::vector<Eigen::VectorXd>& returns, const std::vector<Eigen::VectorXd>& w,
                       const std::vector<double>& c);

}  // namespace rdfl
