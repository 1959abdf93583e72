#pragma once
// One gradient computed every way and compared (Theseus' test_backwards.py, Ceres'
// GradientChecker::Probe, torch.autograd.gradcheck): the implicit (adjoint) gradient
// against finite differences that carry their own error estimate, against unrolled
// Jets, the identity M·dQ*/dθ = B at the first term, and a Taylor-remainder test that
// needs no finite-difference step.
//
// The finite-difference comparison, per component j (or per direction):
//   |ift_j − fd_j| ≤ atol + rtol · max(|ift_j|, |fd_j|) + safety · fd_error_j
// where fd_error_j is the estimated error of fd_j: Ridders' extrapolation error (or,
// with a fixed step H, Richardson's estimate of the truncation error) plus the noise of
// J — measured at θ as the spread of J between a cold and a warm fixed-point solve,
// floored at round-off — amplified by 1/step. A correct gradient therefore fails only
// if the FD error estimate is off by more than `safety`, and a wrong one passes only if
// its error is below the tolerance, which the report states (`resolution`). A component
// whose FD estimate is uncertain to more than 10% of its value is not judged but warned
// (`inconclusive`, `warnings`): there J is flat to round-off or steeper than the steps.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autodiff/finite_difference.h"
#include "core/domain.h"
#include "experiments/method/objective.h"

namespace rdfl {

// --rtol's one range for both families (the tabular and the LQR check): [0, 1).
void ValidateGradcheckRtol(double rtol);

struct GradientCheckOptions {
  // Up to this many parameters every component is checked; above it the check compares
  // directional derivatives along `directions` fixed pseudo-random ±1 vectors (one Jet
  // pass for the unrolled side, one finite-difference estimate per direction).
  int max_full_params = 40;
  int directions = 8;
  double rtol = 1e-6;    // relative tolerance of IFT vs FD, per component
  double atol = 0.0;     // absolute tolerance of IFT vs FD, per component
  double fd_step = 0.0;  // 0: automatic (Ridders); > 0: one central difference, step fd_step·max(1, |θ_j|)
  double fd_safety = 4.0;             // multiplies the FD error estimate in the tolerance
  double unroll_tolerance = 1e-8;     // IFT vs unrolled Jets, normwise relative
  double identity_tolerance = 1e-10;  // ‖M X − B‖∞ / max(1, ‖B‖∞)
  // A model class with a vector–Jacobian product: its IFT gradient (the VJP route) vs the
  // same gradient by Jet passes, normwise relative in the max norm.
  double vjp_tolerance = 1e-10;
  // Every fixed point of the check is solved to min(this, --tolerance), every linear
  // system directly (no GMRES, no reuse), so that J's noise is round-off.
  double fixed_point_tolerance = 1e-14;
  // Test-only fault injection: when test_fault_component ≥ 0 the IFT gradient's
  // component (parameter) test_fault_component is multiplied by 1 + test_fault_relative
  // before every comparison, to prove that the checker catches a wrong gradient. No
  // command-line flag sets it.
  int test_fault_component = -1;
  double test_fault_relative = 0.0;
  // Throws InputError naming the field (as the command-line flag, for the ones it has).
  void Validate() const;
};

// One component (or one direction) of the IFT-vs-FD comparison.
struct GradientComponentCheck {
  int index = 0;  // parameter index, or direction index when directional
  double ift = 0.0, fd = 0.0, unrolled = 0.0;
  double abs_error = 0.0;  // |ift − fd|
  double rel_error = 0.0;  // abs_error / max(|ift|, |fd|), 0 when both are 0
  double fd_error = 0.0;   // the estimated error of fd (DerivativeEstimate::error)
  double tolerance = 0.0;  // atol + rtol·max(|ift|, |fd|) + safety·fd_error
  double fd_step = 0.0;    // the step of the accepted finite difference
  int fd_evaluations = 0;
  bool passed = false;
  // Outside its tolerance, but the FD estimate is uncertain to more than 10% of its value
  // (safety·fd_error ≥ 0.1·max(|ift|, |fd|)): not judged (passed is true), and warned.
  bool inconclusive = false;
  // A component outside its tolerance is re-judged one side at a time: J has a kink at θ
  // along this direction when its one-sided derivatives differ by more than their error
  // estimates (θ on a node of a piecewise-linear model, where the derivative does not
  // exist and an exact gradient is one of the sides). It then passes when the IFT matches
  // a side, which `fd` then holds; `side` says which (+1 forward, −1 backward, 0 none).
  bool kink = false;
  double forward = 0.0, backward = 0.0;
  int side = 0;
};

struct GradientCheckReport {
  Eigen::VectorXd theta;
  double value = 0.0;
  bool directional = false;           // compared ∇J·d along random directions, not ∇J
  Eigen::VectorXd ift, unrolled, fd;  // each ∇J, or ∇J·D when directional
  Eigen::MatrixXd directions;         // p × k when directional
  std::vector<GradientComponentCheck> components;
  int worst = 0;                // the component with the largest abs_error / tolerance
  bool fd_passed = false;       // every component within its tolerance
  double value_noise = 0.0;     // measured noise of J at θ (absolute)
  double gradient_floor = 0.0;  // value_noise / (largest FD step): below it a gradient is round-off
  // max_j tolerance_j / ‖fd‖∞: an error in any one component larger than resolution·‖fd‖∞
  // is caught (in the directional mode: an error in ∇J_j, each d_j being ±1).
  double resolution = 0.0;
  double rel_error_fd = 0.0;  // normwise, max_j |Δ_j| / ‖fd‖∞ (for comparison with older reports)
  double rel_error_unrolled = 0.0;
  double identity_residual = 0.0;
  // The model class has a VJP: the IFT gradient took that route, and was compared with the
  // Jet route's, ‖∇_vjp − ∇_jets‖∞ / ‖∇_jets‖∞ (0 when both are 0).
  bool vjp_route = false;
  double rel_error_vjp_jets = 0.0;
  TaylorTest taylor;
  GradientHealth health;
  GradientCheckOptions options;  // as used
  bool ok = false;
  std::vector<std::string> log;  // one line per failed check, naming both sides
  // One line per component the FD could not judge, and one if the IFT gradient is zero
  // (what that means here: experiments/method/zero_gradient_note.h).
  std::vector<std::string> warnings;
};

GradientCheckReport CheckGradient(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                                  const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                  const GradientCheckOptions& check = {});

}  // namespace rdfl
