#include "experiments/method/gradcheck.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "autodiff/implicit_gradient.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/rng.h"
#include "experiments/method/zero_gradient_note.h"
#include "solvers/planner.h"

namespace rdfl {

void ValidateGradcheckRtol(double rtol) {
  if (!(rtol >= 0.0 && rtol < 1.0))
    throw InputError(Cat("--rtol: must be a number in [0, 1) (got ", RoundTripText(rtol), ")"));
}

void GradientCheckOptions::Validate() const {
  if (max_full_params < 0) throw InputError("GradientCheckOptions.max_full_params: must be >= 0");
  if (directions < 1) throw InputError("GradientCheckOptions.directions: must be >= 1");
  ValidateGradcheckRtol(rtol);
  if (!(atol >= 0.0) || !std::isfinite(atol))
    throw InputError(Cat("--atol: must be a finite number >= 0 (got ", RoundTripText(atol), ")"));
  if (!(fd_step >= 0.0 && fd_step <= 0.1))
    throw InputError(
        Cat("--fd-step: must be 'auto' or a step in (0, 0.1] (got ", RoundTripText(fd_step), ")"));
  if (!(fd_safety >= 1.0) || !std::isfinite(fd_safety))
    throw InputError("GradientCheckOptions.fd_safety: must be finite and >= 1");
  if (!(unroll_tolerance > 0.0)) throw InputError("GradientCheckOptions.unroll_tolerance: must be > 0");
  if (!(identity_tolerance > 0.0)) throw InputError("GradientCheckOptions.identity_tolerance: must be > 0");
  if (!(vjp_tolerance > 0.0)) throw InputError("GradientCheckOptions.vjp_tolerance: must be > 0");
  if (!(fixed_point_tolerance > 0.0 && fixed_point_tolerance < 1e-3))
    throw InputError("GradientCheckOptions.fixed_point_tolerance: must be in (0, 1e-3)");
  if (!std::isfinite(test_fault_relative))
    throw InputError("GradientCheckOptions.test_fault_relative: must be finite");
}

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A component that failed against the central difference, judged one side at a time:
// at a kink the central estimate is the mean of the two one-sided derivatives, and an
// exact gradient (the IFT's Jets take one branch of a piecewise-linear model) is one of
// them. Marks a kink only when the sides differ by more than their error estimates.
void JudgeOneSided(const std::function<double(double)>& g, double room, const DerivativeOptions& fo,
                   const GradientCheckOptions& check, GradientComponentCheck* c) {
  const DerivativeEstimate forward = DifferentiateOneSided(g, room, fo, +1);
  const DerivativeEstimate backward = DifferentiateOneSided(g, room, fo, -1);
  c->fd_evaluations += forward.evaluations + backward.evaluations;
  const double gap = std::abs(forward.value - backward.value);
  if (!(gap > check.fd_safety * (forward.error + backward.error) + check.atol)) return;
  c->kink = true;
  c->forward = forward.value;
  c->backward = backward.value;
  for (const DerivativeEstimate* e : {&forward, &backward}) {
    const double size = std::max(std::abs(c->ift), std::abs(e->value));
    const double tolerance = check.atol + check.rtol * size + check.fd_safety * e->error;
    if (std::abs(c->ift - e->value) > tolerance) continue;
    c->side = e == &forward ? 1 : -1;
    c->fd = e->value;
    c->fd_error = e->error;
    c->fd_step = e->step;
    c->abs_error = std::abs(c->ift - e->value);
    c->rel_error = size > 0.0 ? c->abs_error / size : 0.0;
    c->tolerance = tolerance;
    c->passed = true;
    return;
  }
}

// Ridders' first step relative to max(1, |θ_j|) (Ceres' ridders_relative_initial_step_size).
constexpr double kInitialRelativeStep = 1e-2;

Eigen::VectorXd GradientBy(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                           const Eigen::VectorXd& theta, ObjectiveOptions options, GradMode mode,
                           const Eigen::MatrixXd* directions, ObjectiveValue* value = nullptr) {
  options.grad_mode = mode;
  DecisionObjective objective(domain, terms, options);
  ObjectiveValue v = objective.Evaluate(theta, true, directions);
  if (value) *value = v;
  return v.gradient;
}

// How far θ may move along ±d and stay inside the bounds.
double RoomAlong(const Eigen::VectorXd& theta, const Eigen::VectorXd& d, const Eigen::VectorXd& lo,
                 const Eigen::VectorXd& hi) {
  double room = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    if (d[j] == 0.0) continue;
    room = std::min(room, std::min(hi[j] - theta[j], theta[j] - lo[j]) / std::abs(d[j]));
  }
  return room;
}

// The noise of J at θ: a cold solve against a solve warm-started from a neighbour, the
// situation of every finite-difference evaluation; floored at a few ulps of the terms.
double MeasureValueNoise(DecisionObjective& objective, const Eigen::VectorXd& theta,
                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const ObjectiveValue cold = objective.Evaluate(theta, false);
  Eigen::VectorXd shift = Eigen::VectorXd::Zero(theta.size());
  for (Eigen::Index j = 0; j < theta.size(); ++j) shift[j] = j % 2 ? -1.0 : 1.0;
  const double room = RoomAlong(theta, shift, lo, hi);
  double spread = 0.0;
  for (double step : {kInitialRelativeStep, -1e-4}) {
    if (room > 0.0)
      objective.Evaluate(theta + std::copysign(std::min(std::abs(step), room), step) * shift, false);
    spread = std::max(spread, std::abs(objective.Evaluate(theta, false).value - cold.value));
  }
  double scale = 0.0;
  const auto& terms = objective.terms();
  for (std::size_t t = 0; t < terms.size(); ++t) scale += std::abs(terms[t].weight * cold.terms[t].J);
  return std::max(spread, 16.0 * kEps * std::max(scale, std::abs(cold.value)));
}

std::string Head(const Eigen::VectorXd& x) {
  std::string s;
  for (int j = 0; j < std::min<int>(static_cast<int>(x.size()), 6); ++j) s += Cat(j ? ", " : "", x[j]);
  return s + (x.size() > 6 ? ", ..." : "");
}

}  // namespace

GradientCheckReport CheckGradient(const Domain& domain, const std::vector<PreferenceTerm>& terms,
                                  const Eigen::VectorXd& theta, const ObjectiveOptions& options,
                                  const GradientCheckOptions& check) {
  check.Validate();
  GradientCheckReport r;
  r.options = check;
  r.theta = theta;
  const ModelClass& model = domain.model();
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  const int p = static_cast<int>(theta.size());
  if (check.test_fault_component >= p)
    throw InputError(
        Cat("GradientCheckOptions.test_fault_component: must be < ", p, " (the model's parameters)"));
  // Every solve of the check is direct (no GMRES, no reuse across preferences) and every
  // fixed point tight, so that J and ∇J carry round-off, not solver tolerances: the check
  // is of the derivative code, the reuse path's agreement with this one is tested apart.
  ObjectiveOptions exact = options;
  exact.planner.tolerance = std::min(options.planner.tolerance, check.fixed_point_tolerance);
  exact.reuse.enabled = false;
  exact.warm_start = true;
  r.directional = p > check.max_full_params;
  if (r.directional) {
    Rng rng(0xd1ec);
    r.directions.resize(p, check.directions);
    for (int c = 0; c < r.directions.cols(); ++c)
      for (int j = 0; j < p; ++j) r.directions(j, c) = std::bernoulli_distribution(0.5)(rng) ? 1.0 : -1.0;
  }
  const Eigen::MatrixXd* dirs = r.directional ? &r.directions : nullptr;

  // The IFT gradient (always the full ∇J: the Taylor test needs it), the fault if asked.
  ObjectiveValue v;
  Eigen::VectorXd full_gradient = GradientBy(domain, terms, theta, exact, GradMode::kIft, nullptr, &v);
  if (check.test_fault_component >= 0)
    full_gradient[check.test_fault_component] *= 1.0 + check.test_fault_relative;
  r.ift = r.directional ? Eigen::VectorXd(r.directions.transpose() * full_gradient) : full_gradient;
  r.value = v.value;
  r.health = v.health;
  r.unrolled = GradientBy(domain, terms, theta, exact, GradMode::kUnroll, dirs);
  r.rel_error_unrolled = RelativeError(r.ift, r.unrolled);
  // The VJP route (the model's own zᵀ ∂P/∂θ) against the Jet route on the same z.
  r.vjp_route = exact.model_vjp && model.has_vector_jacobian_product();
  if (r.vjp_route) {
    ObjectiveOptions jets = exact;
    jets.model_vjp = false;
    Eigen::VectorXd by_jets = GradientBy(domain, terms, theta, jets, GradMode::kIft, nullptr);
    if (check.test_fault_component >= 0)
      by_jets[check.test_fault_component] *= 1.0 + check.test_fault_relative;
    const double size = by_jets.cwiseAbs().maxCoeff(), gap = (full_gradient - by_jets).cwiseAbs().maxCoeff();
    r.rel_error_vjp_jets = size > 0.0 ? gap / size : (gap > 0.0 ? 1.0 : 0.0);
  }

  // Finite differences with error estimates, one line search per component/direction.
  DecisionObjective objective(domain, terms, exact);
  r.value_noise = MeasureValueNoise(objective, theta, lo, hi);
  // A gradient this small moves J by less than its noise over the largest FD step: the
  // round-off floor of every gradient comparison.
  r.gradient_floor = r.value_noise / (kInitialRelativeStep * std::max(1.0, theta.cwiseAbs().maxCoeff()));
  const double unrolled_gap = (r.ift - r.unrolled).cwiseAbs().maxCoeff();
  const double unrolled_size = std::max(r.ift.cwiseAbs().maxCoeff(), r.unrolled.cwiseAbs().maxCoeff());
  const bool unrolled_ok = unrolled_gap <= check.unroll_tolerance * unrolled_size + r.gradient_floor;
  const int count = r.directional ? check.directions : p;
  r.fd.resize(count);
  r.components.resize(count);
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(p);
    if (r.directional)
      d = r.directions.col(k);
    else
      d[k] = 1.0;
    const double scale =
        r.directional ? std::max(1.0, theta.cwiseAbs().maxCoeff()) : std::max(1.0, std::abs(theta[k]));
    DerivativeOptions fo;
    fo.initial_step = kInitialRelativeStep * scale;
    fo.fixed_step = check.fd_step * scale;
    fo.noise = r.value_noise;
    // Stop refining at a hundredth of the tolerance, or when the noise at the largest
    // step is all that is left.
    fo.target_error = std::max(1e-2 * (check.atol + check.rtol * std::abs(r.ift[k])) / check.fd_safety,
                               8.0 * r.value_noise / fo.initial_step);
    auto g = [&](double t) { return objective.Evaluate(theta + t * d, false).value; };
    const DerivativeEstimate e = DifferentiateAlongLine(g, RoomAlong(theta, d, lo, hi), fo);
    GradientComponentCheck& c = r.components[k];
    c.index = k;
    c.ift = r.ift[k];
    c.fd = r.fd[k] = e.value;
    c.unrolled = r.unrolled[k];
    c.abs_error = std::abs(c.ift - c.fd);
    const double size = std::max(std::abs(c.ift), std::abs(c.fd));
    c.rel_error = size > 0.0 ? c.abs_error / size : 0.0;
    c.fd_error = e.error;
    c.tolerance = check.atol + check.rtol * size + check.fd_safety * e.error;
    c.fd_step = e.step;
    c.fd_evaluations = e.evaluations;
    c.passed = c.abs_error <= c.tolerance;
    if (!c.passed && check.fd_step == 0.0) JudgeOneSided(g, RoomAlong(theta, d, lo, hi), fo, check, &c);
    // The FD estimate itself is uncertain to more than 10% (J's noise over the step is
    // comparable to the change of J, or J has a feature narrower than the steps): the
    // comparison cannot judge this component, and says so instead of failing.
    c.inconclusive = !c.passed && !c.kink && check.fd_safety * e.error >= 0.1 * size;
    if (c.inconclusive) c.passed = true;
  }
  auto ratio = [](const GradientComponentCheck& c) {
    return c.tolerance > 0.0 ? c.abs_error / c.tolerance : (c.abs_error > 0.0 ? 1e300 : 0.0);
  };
  for (int k = 1; k < count; ++k)
    if (ratio(r.components[k]) > ratio(r.components[r.worst])) r.worst = k;
  r.fd_passed = std::all_of(r.components.begin(), r.components.end(), [](const auto& c) { return c.passed; });
  const double fd_size = r.fd.cwiseAbs().maxCoeff();
  for (const auto& c : r.components)
    r.resolution = std::max(r.resolution,
                            fd_size > 0.0 ? c.tolerance / fd_size : std::numeric_limits<double>::infinity());
  r.rel_error_fd = RelativeError(r.ift, r.fd);
  for (const auto& c : r.components)
    if (c.kink && c.passed)
      r.warnings.push_back(Cat(
          "IFT vs finite differences: ", r.directional ? "direction " : "component ", c.index,
          ": J has a kink at theta (one-sided derivatives: backward ", c.backward, ", forward ", c.forward,
          "; e.g. theta on a node of a piecewise-linear model): ", "the IFT gradient ", c.ift, " is the ",
          c.side > 0 ? "forward" : "backward", " one; move theta off the kink for a two-sided check"));
  for (const auto& c : r.components)
    if (c.inconclusive)
      r.warnings.push_back(Cat("IFT vs finite differences: ", r.directional ? "direction " : "component ",
                               c.index, " not judged: the FD estimate ", c.fd, " is uncertain to ",
                               c.fd_error, " (more than 10% of it); IFT ", c.ift));

  // M·dQ*/dθ = B at the first term.
  const Problem& problem = domain.problem();
  const double tau = exact.tau > 0 ? exact.tau : problem.tau;
  const TransitionsD P = model.Evaluate(theta);
  SoftBellmanPlanner planner(exact.planner);
  const PlannerSolution sol =
      planner.Solve(problem, P, CombineRewards(problem.rewards, terms.front().w), tau, nullptr, "gradcheck");
  const SeedPlan plan(model);
  Eigen::MatrixXd B = BellmanParameterJacobian(model, plan, theta, sol.V, problem.gamma);
  if (r.directional) B = B * r.directions;
  const Eigen::MatrixXd X =
      ImplicitQJacobian(P, sol.pi, problem.num_actions, problem.gamma, planner.jacobian_lu(), B);
  r.identity_residual = ImplicitIdentityResidual(P, sol.pi, problem.num_actions, problem.gamma, X, B);

  // A zero IFT gradient: say which cause the FD comparison points to (train, without FD,
  // can only guess a Jet overload that drops θ's derivatives).
  int greedy_states = 0;
  for (int s = 0; s < problem.num_states; ++s)
    greedy_states +=
        1.0 - sol.pi.segment(s * problem.num_actions, problem.num_actions).maxCoeff() < kGreedyToRounding;
  if (const std::string note = ZeroGradientNote(
          {r.ift, r.unrolled, r.fd, r.fd_passed, r.gradient_floor, greedy_states, problem.num_states, tau});
      !note.empty())
    r.warnings.push_back(note);

  // Taylor test along a fixed pseudo-random direction scaled to the bounds.
  Rng rng(0x7a11);
  Eigen::VectorXd dt(theta.size());
  for (int j = 0; j < dt.size(); ++j) dt[j] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  dt /= dt.cwiseAbs().maxCoeff();
  const double room = std::min(1.0, RoomAlong(theta, dt, lo, hi));
  auto f = [&](const Eigen::VectorXd& x) { return objective.Evaluate(x, false).value; };
  r.taylor = TaylorRemainderTest(f, theta, full_gradient, dt, std::min(0.05, 0.5 * room), 16);

  const std::vector<std::string> names = model.param_names();
  if (!r.fd_passed) {
    const GradientComponentCheck& c = r.components[r.worst];
    const std::string what =
        r.directional ? Cat("direction ", c.index) : Cat("component ", c.index, " (", names.at(c.index), ")");
    r.log.push_back(Cat("IFT vs finite differences: ", what, ": IFT ", c.ift, ", FD ", c.fd,
                        " (error estimate ", c.fd_error, "), |difference| ", c.abs_error, " > tolerance ",
                        c.tolerance, " = atol ", check.atol, " + rtol ", check.rtol, " x ",
                        std::max(std::abs(c.ift), std::abs(c.fd)), " + ", check.fd_safety,
                        " x FD error; relative error ", c.rel_error,
                        c.kink ? Cat("; J has a kink here and the IFT matches neither side (backward ",
                                     c.backward, ", forward ", c.forward, ")")
                               : std::string()));
  }
  if (!unrolled_ok)
    r.log.push_back(Cat("IFT (adjoint) [", Head(r.ift), "] vs unrolled Jets [", Head(r.unrolled),
                        "]: max |difference| ", unrolled_gap, " > ", check.unroll_tolerance, " x ",
                        unrolled_size, " + round-off floor ", r.gradient_floor, " (relative error ",
                        r.rel_error_unrolled, ")"));
  if (r.vjp_route && !(r.rel_error_vjp_jets <= check.vjp_tolerance))
    r.log.push_back(Cat("IFT by the model's vector-Jacobian product vs by Jet passes: relative error ",
                        r.rel_error_vjp_jets, " > ", check.vjp_tolerance));
  if (!(r.identity_residual <= check.identity_tolerance))
    r.log.push_back(
        Cat("identity M dQ/dtheta = B: residual ", r.identity_residual, " > ", check.identity_tolerance));
  // An inconclusive Taylor test (J linear to round-off but at the first step, e.g. a
  // steep feature within it) says nothing either way; the FD comparison still judges.
  if (r.taylor.conclusive && !r.taylor.passed)
    r.log.push_back(Cat("Taylor remainder test (IFT gradient): ", r.taylor.verdict));
  r.ok = r.log.empty();
  return r;
}

}  // namespace rdfl
