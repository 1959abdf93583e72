#pragma once
// The implicit θ-gradient of the soft-Bellman fixed point (math.md, "The implicit
// gradient"), in the form Drake's SAP solver uses: the fixed point is solved in double,
// the Bellman operator is evaluated with θ as Jets while Q* is held constant, and the
// double factorisation of the Jacobian is reused.
//
//   B = ∂𝒯_θ/∂θ |_{Q*} = γ (∂P_θ/∂θ) V*                      ((n·m) × p)
//   dQ*/dθ = M⁻¹ B          forward mode, M = I − γ P Π
//   Mᵀ y = ∂L/∂Q*,  ∇θ L = Bᵀ y                              adjoint mode, one solve
//
// All solves with M go through the n × n factorisation of A = I − γ Π P (see
// solvers/state_system.h). The adjoint contraction Bᵀ y = γ Σ_e z_e ∂P_e/∂θ with
// z_e = y[row e]·V*[col e] is linear in z, so RDF accumulates z over every preference
// and pays for the Jet passes through P_θ once, not once per w.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/seeding.h"
#include "core/model_class.h"
#include "core/transitions.h"
#include "solvers/gmres.h"
#include "solvers/policy_evaluation.h"
#include "solvers/sparse_lu.h"
#include "solvers/system_solver.h"

namespace rdfl {

// B = γ (∂P_θ/∂θ) V, dense (n·m) × p.
Eigen::MatrixXd BellmanParameterJacobian(const ModelClass& model, const SeedPlan& plan,
                                         const Eigen::VectorXd& theta, const Eigen::VectorXd& V,
                                         double gamma);

// dQ*/dθ = M⁻¹ B = B + γ P A⁻¹ (Π B), with `A_lu` the factorisation of A = I − γ Π P.
Eigen::MatrixXd ImplicitQJacobian(const TransitionsD& P, const Eigen::VectorXd& pi, int num_actions,
                                  double gamma, const SparseLu& A_lu, const Eigen::MatrixXd& B);

// The cotangent the adjoint takes: g = ∂J/∂Q for the softmax policy π = softmax(Q/τ),
// J the return of π evaluated in `eval` (which needs the visitation ρ).
Eigen::VectorXd ReturnGradientWrtQ(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int num_actions,
                                   double tau);

// One soft-Bellman adjoint solve and its own check (as jaxopt's root_vjp: cotangent in,
// one transposed solve, everything the caller needs to trust it out).
struct SoftBellmanAdjoint {
  Eigen::VectorXd y;      // M⁻ᵀ g
  double residual = 0.0;  // ‖Mᵀy − g‖∞ / max(1, ‖g‖∞): at most 1e-8, else NumericalError
  double error = 0.0;     // ‖Mᵀy − g‖∞
  double rhs_norm = 0.0;  // ‖g‖∞
  double cancelling_terms = 0.0;  // ‖y‖∞ + ‖γ Πᵀ Pᵀ y‖∞: the size of what cancels in Mᵀy,
                                  // from which the caller judges the precision (GradientHealth)
  SolveSummary solve;             // what the transposed solve did
};

// y = M⁻ᵀ g = g + γ Πᵀ u with Aᵀ u = Pᵀ g, A = `jacobian` (the planner's, already prepared
// in `solver`, so a direct solver reuses its factorisation), then Mᵀy = y − γ Πᵀ Pᵀ y
// checked against g. `u` holds the initial guess on entry (GMRES; a direct solver ignores
// it) and the solution on exit, for the next preference's guess. NumericalError naming
// `where` if the relative residual exceeds 1e-8.
SoftBellmanAdjoint AdjointSolve(const TransitionsD& P, const Eigen::VectorXd& pi, int num_actions,
                                double gamma, const CsrMatrix& jacobian, const Eigen::VectorXd& g,
                                const GmresOptions& linear, SystemSolver& solver, std::vector<double>* u,
                                const std::string& where);

// z_e += weight · y[row e] · V[col e] over the pattern's entries.
void AccumulateAdjointOuter(const SparsityPattern& pattern, const Eigen::VectorXd& y,
                            const Eigen::VectorXd& V, double weight, std::vector<double>* z);

// Σ_e z_e ∂P_θ,e/∂θ (length p), by the plan's Jet passes through the model.
Eigen::VectorXd ContractTransitionDerivative(const ModelClass& model, const SeedPlan& plan,
                                             const Eigen::VectorXd& theta, const std::vector<double>& z);

// The same in two halves: P_θ in Jets for every pass of the plan (independent of z, so
// it can be computed while the preferences are being solved), then the contraction.
// The result is bit-identical to the one-call form.
using TransitionJets = std::vector<std::vector<Jet>>;
TransitionJets EvaluateTransitionJets(const ModelClass& model, const SeedPlan& plan,
                                      const Eigen::VectorXd& theta);
Eigen::VectorXd ContractTransitionDerivative(const ModelClass& model, const SeedPlan& plan,
                                             const TransitionJets& jets, const std::vector<double>& z);

// ‖M X − B‖∞ / max(1, ‖B‖∞), the identity check M·dQ/dθ = B (M applied as I − γ P Π).
double ImplicitIdentityResidual(const TransitionsD& P, const Eigen::VectorXd& pi, int num_actions,
                                double gamma, const Eigen::MatrixXd& X, const Eigen::MatrixXd& B);

}  // namespace rdfl
