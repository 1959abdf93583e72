#pragma once
// The state-level linear systems of the soft-Bellman planner and of policy evaluation.
//
// On state-action pairs the Newton/IFT matrix is M = I − γ P Π ((n·m) × (n·m)). Every
// solve with M reduces to one with the n × n matrix A = I − γ Π P (Woodbury-style):
//     M⁻¹ = I + γ P A⁻¹ Π,        M⁻ᵀ = I + γ Πᵀ A⁻ᵀ Pᵀ,
// so rdfl factorises only A, whose sparsity pattern is fixed by P's pattern (the soft
// policy is dense over actions). The same A = I − γ P*_π with P*_π = Π P* is the policy
// evaluation matrix of math.md. This class precomputes A's pattern once per P pattern
// and where each entry of P lands in it, so assembling A at a new (θ, π) is one pass.
#include <Eigen/Core>
#include <memory>

#include "core/transitions.h"
#include "solvers/sparse_lu.h"

namespace rdfl {

class StateSystem {
 public:
  StateSystem(std::shared_ptr<const SparsityPattern> pattern, int num_actions);

  // A = I − γ Π P, with Π[s, s·m+a] = pi[s·m+a].
  void Assemble(const TransitionsD& P, const Eigen::VectorXd& pi, double gamma, CsrMatrix* A) const;
  const SparsityPattern& transition_pattern() const { return *pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  int num_actions_;
  CsrMatrix skeleton_;     // A's pattern (values unused)
  std::vector<int> dest_;  // entry e of P -> index into A's values
  std::vector<int> diag_;  // state s -> index of A(s, s)
};

// (Π x)[s] = Σ_a pi[s·m+a] x[s·m+a]  and its transpose (Πᵀ v)[s·m+a] = pi[s·m+a] v[s].
Eigen::VectorXd ApplyPolicy(const Eigen::VectorXd& pi, int num_actions, const Eigen::VectorXd& x);
Eigen::VectorXd ApplyPolicyTranspose(const Eigen::VectorXd& pi, int num_actions, const Eigen::VectorXd& v);
// P x (rows n·m) and Pᵀ y (rows n).
Eigen::VectorXd Multiply(const TransitionsD& P, const Eigen::VectorXd& x);
Eigen::VectorXd MultiplyTranspose(const TransitionsD& P, const Eigen::VectorXd& y);

}  // namespace rdfl
