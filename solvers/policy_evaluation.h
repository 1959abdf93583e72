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
#include "solvers/gmres.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"
#include "solvers/system_solver.h"

namespace rdfl {

struct PolicyEvaluation {
  Eigen::VectorXd V;    // n
  Eigen::VectorXd Qpi;  // n·m
  Eigen::VectorXd rho;  // n (empty unless requested)
  double J = 0.0;
  double rcond = 0.0;
  SolveStats solves;  // the summaries of this evaluation's Prepare and solves, summed
};

// The one policy evaluation: A = I − γ Π P* assembled by `system`, V^π (and ρ) solved
// through `solver` (to `linear`'s tolerance if it is iterative). `guess` (may be null):
// a neighbouring evaluation whose V and ρ start GMRES.
PolicyEvaluation EvaluatePolicy(const Problem& truth, const TransitionsD& P_true, const StateSystem& system,
                                const Eigen::VectorXd& R, const Eigen::VectorXd& pi, bool with_visitation,
                                const GmresOptions& linear, SystemSolver& solver,
                                const PolicyEvaluation* guess, const std::string& where);

// EvaluatePolicy with a direct solver and the state system of its own.
class PolicyEvaluator {
 public:
  explicit PolicyEvaluator(LuBackend backend);
  PolicyEvaluation Evaluate(const Problem& problem, const TransitionsD& P_true, const Eigen::VectorXd& R,
                            const Eigen::VectorXd& pi, bool with_visitation, const std::string& where);
  SolveStats stats() const { return solver_.stats(); }

 private:
  SystemSolver solver_;
  std::unique_ptr<StateSystem> system_;
};

}  // namespace rdfl
