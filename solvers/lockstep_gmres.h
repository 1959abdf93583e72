#pragma once
// Restarted GMRES for a block of B systems with one pattern (solvers/lockstep_systems.h),
// run in lockstep: every step applies the preconditioner and the matrix to all B systems
// in one pass over the pattern, while each system keeps its own Krylov basis, Arnoldi
// index, restarts, budget and convergence test. A system that has converged (or spent its
// budget) stops updating; the others go on.
//
// System b follows exactly the iteration of Gmres (solvers/gmres.h) on system b alone,
// with the same Eigen operations on its own basis (Gram–Schmidt, rotations, the update)
// and the lockstep kernels' per-system arithmetic: its result is bit for bit the
// single-system GMRES's with the same preconditioner, whatever B and whichever systems
// share the block (test/solvers/lockstep_gmres_test.cc). What is shared is the sparse work; the
// Gram–Schmidt passes over each system's basis are not (docs/performance.md, "Lockstep
// solves").
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "solvers/gmres.h"
#include "solvers/lockstep_ilu0.h"
#include "solvers/lockstep_systems.h"

namespace rdfl {

// out = M_b⁻¹ v_b for every b, interleaved (n · B, may not alias). For transposed systems
// the caller passes M⁻ᵀ.
using LockstepPreconditioner = std::function<void(const double* v, double* out)>;

// Storage kept between solves: one Krylov basis per system and the interleaved buffers.
struct LockstepGmresWorkspace {
  std::vector<Eigen::MatrixXd> V;
  std::vector<double> in, mid;
};

// Solves op(A_b) x_b = b_b for every system b of A. x holds the initial guesses on entry
// (each resized to n and zeroed if it has the wrong size). `skip` (empty, or one flag per
// system): systems not to solve — their x is left as given and their result is
// "not converged, 0 iterations, relative residual +∞" (e.g. a system whose preconditioner
// failed).
std::vector<GmresResult> LockstepGmres(const LockstepSystems& A, bool transpose,
                                       const std::vector<std::vector<double>>& b,
                                       const LockstepPreconditioner& M, const GmresOptions& options,
                                       std::vector<std::vector<double>>* x,
                                       LockstepGmresWorkspace* workspace = nullptr,
                                       const std::vector<char>& skip = {});

// LockstepGmres preconditioned by the block's ILU(0) (factorised from A by the caller);
// the systems whose ILU(0) failed are skipped (reported as not converged, 0 iterations).
std::vector<GmresResult> LockstepIluGmres(const LockstepSystems& A, const LockstepIlu0& ilu, bool transpose,
                                          const std::vector<std::vector<double>>& b,
                                          const GmresOptions& options, std::vector<std::vector<double>>* x,
                                          LockstepGmresWorkspace* workspace = nullptr);

}  // namespace rdfl
