#pragma once
// Preferences w on the simplex over the K reward bases (paper Eq 4, 5) and the
// quadrature that turns P(w) into points and weights (paper Eq 10).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rdfl {

// A point on the simplex of K reward-basis weights. For K = 2 the paper's scalar w
// is the weight of basis 0 (r1): weights = (w, 1 - w).
using Preference = Eigen::VectorXd;

Preference PreferenceFromScalar(double w);  // K = 2
// Parses "0.75" (K = 2) or "0.2/0.3/0.5" (any K); throws InputError naming `flag`.
Preference ParsePreference(const std::string& text, int num_bases, const std::string& flag);
std::string FormatPreference(const Preference& w);  // "0.75" for K = 2, else "a/b/c"

// R_w = Σ_k w_k r_k, one entry per state-action row.
Eigen::VectorXd CombineRewards(const Eigen::MatrixXd& rewards, const Preference& w);

}  // namespace rdfl
