#pragma once
// dQ*/dθ by forward-mode Jets carried through repeated applications of the soft-Bellman
// operator (math.md, "three ways", item 2): start at the converged Q* with zero
// derivative parts, apply Q ← R + γ P_θ V(Q) with θ seeded, and stop once the
// derivative parts change by less than `tolerance` (relative) or after
// `max_iterations`. It converges to the implicit gradient as the iterations grow.
#include <Eigen/Core>

#include "core/model_class.h"
#include "core/problem.h"

namespace rdfl {

struct UnrollOptions {
  int max_iterations = 100000;
  double tolerance = 1e-14;
};

struct UnrolledJacobian {
  Eigen::MatrixXd dQ;  // (n·m) × p, or (n·m) × k: dQ*/dθ · D for directions D
  int iterations = 0;  // the most any pass needed
  bool converged = false;
};

// `directions` (p × k, may be null for the identity) seeds the Jets: the result is the
// directional derivative dQ*/dθ · D, in ceil(k / stride) passes.
UnrolledJacobian UnrolledQJacobian(const ModelClass& model, const Eigen::VectorXd& theta,
                                   const Problem& problem, const Eigen::VectorXd& R, double tau,
                                   const Eigen::VectorXd& Q_star, const UnrollOptions& options,
                                   const Eigen::MatrixXd* directions = nullptr);

}  // namespace rdfl
