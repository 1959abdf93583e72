#pragma once
// Finite-horizon soft backward induction, written once over the scalar T:
//   V_H = 0,  Q_t = R + γ P V_{t+1},  V_t = τ log Σ_a exp(Q_t/τ),  t = H−1 … 0.
// No fixed point is involved, so Jets carried through it give exact θ-derivatives
// directly (the legal alternative to γ = 1 without certain termination, math.md).
#include <vector>

#include "core/soft_bellman.h"
#include "core/transitions.h"

namespace rdfl {

// Returns Q_0 … Q_{H−1} (each n·m). Throws InputError if horizon < 1.
template <class T>
std::vector<VectorT<T>> SoftBackwardInduction(const Transitions<T>& P, const Eigen::VectorXd& R, double gamma,
                                              double tau, int num_actions, int horizon);

// The exact return of the time-dependent softmax policies softmax(Q_t/τ) in the true
// MDP P* over the same horizon, from the start distribution d0 (forward recursion).
double FiniteHorizonReturn(const std::vector<Eigen::VectorXd>& Q, const TransitionsD& P_true,
                           const Eigen::VectorXd& R, const Eigen::VectorXd& d0, double gamma, double tau,
                           int num_actions);

}  // namespace rdfl
