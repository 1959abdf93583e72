#include "experiments/method/lqr_gradcheck.h"

#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "experiments/method/gradcheck.h"

namespace rdfl {

void LqrGradientCheckOptions::Validate() const {
  ValidateGradcheckRtol(rtol_fd);
  if (!(rtol_modes > 0.0 && rtol_modes < 1.0))
    throw InputError("LQR gradcheck: rtol_modes must be in (0, 1)");
  if (!(taylor_step > 0.0 && taylor_step <= 0.5))
    throw InputError("LQR gradcheck: taylor_step must be in (0, 0.5]");
}

LqrGradientCheckReport CheckLqrGradient(const DecisionDomain& domain,
                                        const std::vector<PreferenceTerm>& terms,
                                        const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                        const LqrGradientCheckOptions& check) {
  check.Validate();
  if (domain.family() != DomainFamily::kLqr)
    throw InputError("LQR gradcheck: the domain is not an LQR domain");
  domain.CheckTheta(theta, "--theta");
  LqrGradientCheckReport r;
  r.theta = theta;
  r.has_adjoint = domain.has_true_model();
  auto gradient = [&](GradMode mode, double* value, GradientHealth* health) {
    ObjectiveOptions o = options;
    o.grad_mode = mode;
    const ObjectiveValue v = domain.MakeObjective(terms, o)->Evaluate(theta, true);
    if (value) *value = v.value;
    if (health) *health = v.health;
    return v.gradient;
  };
  // ift is the adjoint with a linear truth and forward Jets with a simulator; unroll is Jets.
  r.jets = gradient(GradMode::kUnroll, &r.value, r.has_adjoint ? nullptr : &r.health);
  if (r.has_adjoint) r.adjoint = gradient(GradMode::kIft, nullptr, &r.health);
  r.fd = gradient(GradMode::kFd, nullptr, nullptr);
  const Eigen::VectorXd& exact = r.has_adjoint ? r.adjoint : r.jets;
  r.rel_error_fd = RelativeError(exact, r.fd);
  if (r.has_adjoint) r.rel_error_modes = RelativeError(r.adjoint, r.jets);
  // Taylor: |J(θ + h d) − J(θ) − h ∇J·d| must fall as h², along a seeded ±1 direction
  // scaled by the box (kept inside it by the first step's size).
  Rng rng(DeriveSeed(static_cast<std::uint64_t>(theta.size()), 0x7a1));
  const Eigen::VectorXd width = (domain.upper_bounds() - domain.lower_bounds()).cwiseMin(1e3);
  Eigen::VectorXd direction(theta.size());
  for (int j = 0; j < theta.size(); ++j) direction[j] = (rng() % 2 ? 1.0 : -1.0) * width[j];
  auto objective = domain.MakeObjective(terms, options);
  auto f = [&](const Eigen::VectorXd& x) {
    return objective->Evaluate(x.cwiseMax(domain.lower_bounds()).cwiseMin(domain.upper_bounds()), false)
        .value;
  };
  r.taylor = TaylorRemainderTest(f, theta, exact, direction, check.taylor_step * 0.5);
  if (r.rel_error_fd > check.rtol_fd)
    r.log.push_back(
        Cat("exact vs finite differences: relative error ", r.rel_error_fd, " > ", check.rtol_fd));
  if (r.rel_error_modes > check.rtol_modes)
    r.log.push_back(
        Cat("adjoint vs forward Jets: relative error ", r.rel_error_modes, " > ", check.rtol_modes));
  if (!r.taylor.passed) r.log.push_back(Cat("Taylor remainder: ", r.taylor.verdict));
  r.ok = r.log.empty();
  return r;
}

}  // namespace rdfl
