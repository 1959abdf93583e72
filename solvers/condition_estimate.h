#pragma once
// The condition of a state-level system A = I − γ Π P in the ∞-norm, κ∞(A) = ‖A‖∞ ‖A⁻¹‖∞:
// the factor by which rounding in a solve with A (backward error ~ε) becomes a relative
// forward error, and so the factor the gradient's health record carries (issue 31).
//
// γ < 1: ‖A⁻¹‖∞ = ‖Σ_k (γΠP)^k‖∞ ≤ 1/(1 − γ), with equality when no row terminates
// (A⁻¹1 = 1/(1 − γ)·1): exact and free. γ = 1 (episodes end by termination): Hager's
// estimator (Higham 1988, LAPACK's dlacn2) of ‖A⁻ᵀ‖₁ = ‖A⁻¹‖∞ through the solver's own
// solves, about 4–10 of them; a lower bound, in practice within a factor 3 of the truth.
#include <string>

#include "solvers/gmres.h"
#include "solvers/sparse_lu.h"
#include "solvers/system_solver.h"

namespace rdfl {

double NormInf(const CsrMatrix& A);  // max_i Σ_j |A_ij|

// ‖A⁻¹‖∞ by Hager–Higham through `solver` (its direct LU, or GMRES to `options`); the
// summaries of its solves are added to *solves (if not null).
double EstimateInverseNormInf(const CsrMatrix& A, SystemSolver& solver, const GmresOptions& options,
                              const std::string& where, SolveStats* solves = nullptr);

// κ∞(A) as above: the bound 1/(1 − γ) when γ < 1, else the estimate.
double ConditionInf(const CsrMatrix& A, double gamma, SystemSolver& solver, const GmresOptions& options,
                    const std::string& where, SolveStats* solves = nullptr);

}  // namespace rdfl
