#pragma once
// Reading a planned Q on the model's states at the states of a (finer) true MDP, and
// pulling a gradient with respect to the lifted Q back to the model's Q. The deployed
// policy in the true MDP is softmax(L Q / τ) (or greedy in L Q), so
//   ∂J/∂Q(s, a) = Σ_x L(x, s) ∂J/∂Q_true(x, a).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

namespace rdfl {

using QLift = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

// Q_true = L Q, both with rows s·m + a. L == nullptr: Q itself.
Eigen::VectorXd LiftQ(const QLift* L, const Eigen::VectorXd& Q, int num_actions);
// g_model = Lᵀ g_true (per action). L == nullptr: g_true itself.
Eigen::VectorXd PullBackQGradient(const QLift* L, const Eigen::VectorXd& g_true, int num_actions);
// Throws InputError naming `what` unless L is (n_true × n_model), non-negative, rows summing to 1.
void ValidateQLift(const QLift& L, int n_true, int n_model, const std::string& what);

}  // namespace rdfl
