#pragma once
// The planner, policy evaluation and adjoint solve of the decision-focused gradient with
// every linear system solved through a NearbySolver (solvers/nearby_solver.h) instead of
// a factorisation of its own. The mathematics is that of planner.h, policy_evaluation.h
// and autodiff/implicit_gradient.h (math.md); only the linear algebra differs:
//  - Newton on V − F(V) is inexact Newton–Krylov: step k is solved to the relative
//    residual η_k = min(10⁻², r_k) (Eisenstat–Walker "choice 2"-like forcing, so the
//    convergence stays quadratic), the stopping test ‖F(V) − V‖∞ ≤ 10⁻¹² max(1, ‖V‖∞)
//    is unchanged, so the fixed point is as accurate as the direct planner's;
//  - the Jacobian at the solution is assembled but not factorised: the adjoint solve
//    runs GMRES on it preconditioned by the reference factorisation;
//  - V^π, ρ and the adjoint are solved to GmresOptions::tolerance (1e-13), starting
//    from the neighbouring preference's solutions.
#include <Eigen/Core>
#include <string>

#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/nearby_solver.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/state_system.h"

namespace rdfl {

// `jacobian` receives A = I − γ Π P at the solution (assembled, not factorised).
PlannerSolution PlanNearby(const Problem& problem, const TransitionsD& P, const StateSystem& system,
                           const Eigen::VectorXd& R, double tau, const Eigen::VectorXd* warm_V,
                           const PlannerOptions& options, const GmresOptions& linear, NearbySolver& solver,
                           CsrMatrix* jacobian, const std::string& where);

// `guess` (may be null): a neighbouring evaluation whose V and ρ start GMRES.
PolicyEvaluation EvaluateNearby(const Problem& truth, const TransitionsD& P_true, const StateSystem& system,
                                const Eigen::VectorXd& R, const Eigen::VectorXd& pi, bool with_visitation,
                                const GmresOptions& linear, NearbySolver& solver, const PolicyEvaluation* guess,
                                const std::string& where);

// y = M⁻ᵀ g = g + γ Πᵀ u with Aᵀ u = Pᵀ g (A = `jacobian`); `u` holds the initial guess
// on entry and the solution on exit.
Eigen::VectorXd AdjointSolveNearby(const TransitionsD& P, const Eigen::VectorXd& pi, int num_actions, double gamma,
                                   const CsrMatrix& jacobian, const Eigen::VectorXd& g, const GmresOptions& linear,
                                   NearbySolver& solver, std::vector<double>* u, const std::string& where);

}  // namespace rdfl
