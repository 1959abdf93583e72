#pragma once
// Restarted GMRES with right preconditioning (Saad, Iterative Methods, Alg. 9.5), on a
// CsrMatrix or its transpose. rdfl uses it with a preconditioner that is the LU of a
// *nearby* matrix (a neighbouring preference, an earlier Newton step or θ): then
// M⁻¹A = I + (small), and a handful of iterations reach 1e-13 where a new sparse
// factorisation would cost 10–50 triangular solves (docs/performance.md).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "solvers/sparse_lu.h"

namespace rdfl {

struct GmresOptions {
  double tolerance = 1e-13;  // on the true residual: ‖b − op(A) x‖₂ ≤ tolerance · ‖b‖₂
  int max_iterations = 30;   // total over restarts; the caller falls back to a direct solve
  int restart = 30;
};

// Storage kept between solves (the Krylov basis): allocating it anew for every solve
// costs page faults comparable to the iterations at large n.
struct GmresWorkspace {
  Eigen::MatrixXd V;
};

struct GmresResult {
  bool converged = false;
  int iterations = 0;
  double relative_residual = 0.0;  // the last true residual
};

// x = M⁻¹ v (out may not alias v). For transposed systems the caller passes M⁻ᵀ.
using Preconditioner = std::function<void(const double* v, double* out)>;

// Solves op(A) x = b, op(A) = A or Aᵀ. x holds the initial guess on entry (resized to
// A.n and zeroed if it has the wrong size).
GmresResult Gmres(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const Preconditioner& M,
                  const GmresOptions& options, std::vector<double>* x, GmresWorkspace* workspace = nullptr);

// y = op(A) x.
void Apply(const CsrMatrix& A, bool transpose, const double* x, double* y);

}  // namespace rdfl
