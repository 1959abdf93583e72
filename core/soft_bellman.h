#pragma once
// The soft-Bellman operator, written once over the scalar T (math.md "The planner"):
//   (𝒯 Q)(s,a) = R_w(s,a) + γ Σ_s' P(s'|s,a) V_Q(s'),
//   V_Q(s)     = τ log Σ_a exp(Q(s,a)/τ),  π_Q(a|s) = exp((Q(s,a) − V_Q(s))/τ).
// The log-sum-exp is shifted by max_a Q taken as a double (Drake soft_min_max.cc):
// exact derivatives for Jets, no overflow.
#include <Eigen/Core>

#include "core/scalar.h"
#include "core/transitions.h"

namespace rdfl {

template <class T>
using VectorT = Eigen::Matrix<T, Eigen::Dynamic, 1>;

// V[s] = τ log Σ_a exp(Q[s*m+a]/τ).
template <class T>
void SoftValue(const VectorT<T>& Q, int num_actions, double tau, VectorT<T>* V);

// Q = R + γ P V.
template <class T>
void SoftBackup(const Transitions<T>& P, const Eigen::VectorXd& R, double gamma, const VectorT<T>& V,
                VectorT<T>* Q);

// V and π from Q (double only: the policy is never differentiated through directly).
// V may be null when only the policy is wanted.
void SoftPolicy(const Eigen::VectorXd& Q, int num_actions, double tau, Eigen::VectorXd* V,
                Eigen::VectorXd* pi);

// One-hot greedy policy (ties to the lowest action index).
Eigen::VectorXd GreedyPolicy(const Eigen::VectorXd& Q, int num_actions);

}  // namespace rdfl
