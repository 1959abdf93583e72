#pragma once
// One gradient computed every way and compared (Theseus' test_backwards.py, Ceres'
// GradientChecker::Probe): the implicit (adjoint) gradient against central finite
// differences and against unrolled Jets, the identity M·dQ*/dθ = B at the first term,
// and a Taylor-remainder test that needs no finite-difference step.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/finite_difference.h"
#include "core/domain.h"
#include "experiments/objective.h"

namespace rdfl {

struct GradientCheckOptions {
  // Up to this many parameters every component is checked; above it the check compares
  // directional derivatives along `directions` fixed pseudo-random ±1 vectors (one Jet
  // pass for the unrolled side, 2·directions pipeline solves for finite differences).
  int max_full_params = 40;
  int directions = 8;
  double fd_tolerance = 1e-6;        // IFT vs FD, normwise relative
  double unroll_tolerance = 1e-8;    // IFT vs unrolled Jets
  double identity_tolerance = 1e-10; // ‖M X − B‖∞ / max(1, ‖B‖∞)
};

struct GradientCheckReport {
  Eigen::VectorXd theta;
  double value = 0.0;
  bool directional = false;        // compared ∇J·d along random directions, not ∇J
  Eigen::VectorXd ift, unrolled, fd; // each ∇J, or ∇J·D when directional
  double rel_error_fd = 0.0;
  double rel_error_unrolled = 0.0;
  double identity_residual = 0.0;
  TaylorTest taylor;
  GradientHealth health;
  bool ok = false;
  std::vector<std::string> log;  // one line per failed check, naming both sides
};

GradientCheckReport CheckGradient(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                                  const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                  const GradientCheckOptions& check = {});

}  // namespace rdfl
