#pragma once
// The gradient check of an LQR domain (the counterpart of experiments/method/gradcheck.h, whose
// identity M·dQ*/dθ = B and Ridders machinery are tabular): one objective's θ-gradient
// computed every way the family has — the adjoint (reverse Riccati sweep / DARE IFT; with
// a linear truth only), forward Jets through plan and deployment, central differences —
// compared normwise, plus the Taylor-remainder test of the exact gradient, which needs no
// finite-difference step. Written on DecisionDomain, so it is the family's own modes
// (--grad-mode ift | unroll | fd) that are compared.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/finite_difference.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/objective.h"

namespace rdfl {

struct LqrGradientCheckOptions {
  double rtol_fd = 1e-6;      // ‖exact − fd‖∞ / ‖·‖∞ (central differences, no error estimate)
  double rtol_modes = 1e-9;   // adjoint vs forward Jets, normwise
  double taylor_step = 0.02;  // first step of the Taylor test, relative to the box width
  void Validate() const;      // InputError naming the field
};

struct LqrGradientCheckReport {
  Eigen::VectorXd theta;
  double value = 0.0;
  bool has_adjoint = false;           // a linear-Gaussian truth: the adjoint exists
  Eigen::VectorXd adjoint, jets, fd;  // adjoint empty without one
  double rel_error_fd = 0.0;          // exact (adjoint, else Jets) vs fd
  double rel_error_modes = 0.0;       // adjoint vs Jets (0 without an adjoint)
  TaylorTest taylor;                  // of the exact gradient along a random direction
  GradientHealth health;              // of the exact gradient's evaluation (--grad-mode ift)
  bool ok = false;
  std::vector<std::string> log;  // one line per failed comparison
};

LqrGradientCheckReport CheckLqrGradient(const DecisionDomain& domain,
                                        const std::vector<PreferenceTerm>& terms,
                                        const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                        const LqrGradientCheckOptions& check = {});

}  // namespace rdfl
