#pragma once
// Exact evaluation of a stationary policy in the true MDP P* (math.md "The true return"):
//   V^π = (I − γ P*_π)⁻¹ r_π,   J = d0ᵀ V^π,   Q^π = R_w + γ P* V^π,
//   ρᵀ  = d0ᵀ (I − γ P*_π)⁻¹   (discounted visitation; one transposed solve),
// and the policy gradient pushed through the softmax:
//   ∂J/∂Q(s,b) = ρ(s) π(b|s) (Q^π(s,b) − V^π(s)) / τ.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"

namespace rdfl {

struct PolicyEvaluation {
  Eigen::VectorXd V;    // n
  Eigen::VectorXd Qpi;  // n·m
  Eigen::VectorXd rho;  // n (empty unless requested)
  double J = 0.0;
  double rcond = 0.0;
};

class PolicyEvaluator {
 public:
  explicit PolicyEvaluator(LuBackend backend);
  PolicyEvaluation Evaluate(const Problem& problem, const TransitionsD& P_true, const Eigen::VectorXd& R,
                            const Eigen::VectorXd& pi, bool with_visitation, const std::string& where);
  const LuStats& stats() const { return lu_->stats(); }

 private:
  std::unique_ptr<SparseLu> lu_;
  std::unique_ptr<StateSystem> system_;
  CsrMatrix A_;
};

// ∂J/∂Q for the softmax policy π = softmax(Q/τ) (needs the visitation ρ).
Eigen::VectorXd ReturnGradientWrtQ(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int num_actions,
                                   double tau);

}  // namespace rdfl
