#pragma once
// The discounted Stein (discrete Lyapunov) equation X = Q + γ Aᵀ X A, for the soft-LQR
// family: Kleinman's policy evaluation, the deployed return's occupancy moments and the
// DARE's implicit-function adjoint (docs/math.md, "Soft LQR").
//
// Solved densely in Kronecker form, (I − γ Aᵀ⊗Aᵀ) vec X = vec Q, by partial-pivot LU:
// n²×n² is 64×64 at n = 8 (≈ 0.1 ms) and stays under a second to n ≈ 30, the sizes of
// the domains this family is for; Bartels–Stewart would be needed beyond. Written over
// the scalar (double and Jet), so forward Jets differentiate the solve exactly.
#include <string>

#include "core/linear_gaussian.h"

namespace rdfl {

// Throws NumericalError naming `where` if γ ρ(A)² ≥ 1 (no unique bounded solution), which
// the callers check first by spectral radius, or if the system is singular.
template <class T>
MatrixX<T> SolveStein(const MatrixX<T>& A, const MatrixX<T>& Q, double gamma, const std::string& where);

// The spectral radius of a real square matrix (eigenvalues by Eigen's EigenSolver).
double SpectralRadius(const Eigen::MatrixXd& A);

}  // namespace rdfl
