#include "experiments/objective.h"

#include <cmath>

#include "autodiff/finite_difference.h"
#include "autodiff/implicit_gradient.h"
#include "autodiff/unrolled_gradient.h"
#include "core/error.h"
#include "core/soft_bellman.h"
#include "experiments/parallel.h"
#include "solvers/policy_evaluation.h"
#include "solvers/state_system.h"

namespace rdfl {

GradMode ParseGradMode(const std::string& text) {
  if (text == "ift") return GradMode::kIft;
  if (text == "unroll") return GradMode::kUnroll;
  if (text == "fd") return GradMode::kFd;
  throw InputError(Cat("--grad-mode: unknown mode '", text, "' (accepted: ift, unroll, fd)"));
}

std::string ToString(GradMode mode) {
  switch (mode) {
    case GradMode::kIft: return "ift";
    case GradMode::kUnroll: return "unroll";
    case GradMode::kFd: return "fd";
  }
  return "?";
}

void ObjectiveOptions::Validate() const {
  if (tau < 0.0 || !std::isfinite(tau)) throw InputError(Cat("--tau: must be > 0 (got ", tau, ")"));
  if (threads < 1 || threads > 1024) throw InputError(Cat("--threads: must be in [1, 1024] (got ", threads, ")"));
  planner.Validate();
}

std::vector<PreferenceTerm> DfTerms(const Preference& w_train) { return {{w_train, 1.0, "train"}}; }

std::vector<PreferenceTerm> RdfTerms(const Quadrature& q, const Preference& w_train, double lambda) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw InputError(Cat("--lambda: must be a finite number >= 0 (got ", lambda, ")"));
  std::vector<PreferenceTerm> terms;
  for (std::size_t i = 0; i < q.points.size(); ++i) terms.push_back({q.points[i], q.weights[i], "test"});
  if (lambda > 0.0) terms.push_back({w_train, lambda, "train"});
  return terms;
}

struct DecisionObjective::Workspace {
  explicit Workspace(const PlannerOptions& o) : planner(o), evaluator(o.lu) {}
  SoftBellmanPlanner planner;
  PolicyEvaluator evaluator;
};

struct DecisionObjective::TermOutput {
  TermValue value;
  Eigen::VectorXd V, y;         // planner values and adjoint (ift)
  Eigen::VectorXd grad;         // this term's gradient (unroll)
  double adjoint_residual = 0.0;
  double rcond = 1.0;
};

DecisionObjective::DecisionObjective(const Domain& domain, std::vector<PreferenceTerm> terms,
                                     ObjectiveOptions options)
    : domain_(domain), terms_(std::move(terms)), options_(options),
      tau_(options.tau > 0.0 ? options.tau : domain.problem().tau), plan_(domain.model()) {
  options_.Validate();
  if (terms_.empty()) throw InputError("objective: no preference terms (check --pw and --lambda)");
  for (const auto& t : terms_)
    if (t.w.size() != domain.problem().num_bases())
      throw InputError(Cat("objective: preference ", FormatPreference(t.w), " has ", t.w.size(),
                           " weights; the domain has ", domain.problem().num_bases(), " reward bases"));
  for (int k = 0; k < options_.threads; ++k) workspaces_.push_back(std::make_unique<Workspace>(options_.planner));
  warm_V_.resize(terms_.size());
}

DecisionObjective::~DecisionObjective() = default;

void DecisionObjective::SolveTerm(int t, const TransitionsD& P, const Eigen::VectorXd& theta, bool with_gradient,
                                  const Eigen::MatrixXd* directions, Workspace& ws, TermOutput* out) {
  const Problem& problem = domain_.problem();
  const int m = problem.num_actions;
  const std::string where = Cat("objective term ", t, " (w = ", FormatPreference(terms_[t].w), ")");
  const Eigen::VectorXd R = CombineRewards(problem.rewards, terms_[t].w);
  const Eigen::VectorXd* warm = options_.warm_start && warm_V_[t].size() ? &warm_V_[t] : nullptr;
  const PlannerSolution sol = ws.planner.Solve(problem, P, R, tau_, warm, where);
  if (options_.warm_start) warm_V_[t] = sol.V;
  const bool need_gradient = with_gradient && options_.grad_mode != GradMode::kFd;
  // Deploy in the true MDP: the planner's Q read at the true states (identity unless the
  // domain's true MDP is finer), then the soft policy, evaluated exactly in P*.
  const Problem& truth = domain_.true_problem();
  const QLift* lift = domain_.q_lift();
  const Eigen::VectorXd R_true = lift ? CombineRewards(truth.rewards, terms_[t].w) : R;
  Eigen::VectorXd V_true, pi_true;
  if (lift) SoftPolicy(LiftQ(lift, sol.Q, m), m, tau_, &V_true, &pi_true);
  const Eigen::VectorXd& pi = lift ? pi_true : sol.pi;
  const PolicyEvaluation eval =
      ws.evaluator.Evaluate(truth, domain_.true_transitions(), R_true, pi, need_gradient, where);
  out->value.J = eval.J;
  out->value.planner = sol.health;
  out->rcond = std::min(sol.health.rcond < 0 ? 1.0 : sol.health.rcond, eval.rcond < 0 ? 1.0 : eval.rcond);
  if (!need_gradient) return;
  const Eigen::VectorXd g = PullBackQGradient(lift, ReturnGradientWrtQ(eval, pi, m, tau_), m);
  if (options_.grad_mode == GradMode::kIft) {
    out->y = AdjointSolve(P, sol.pi, m, problem.gamma, ws.planner.jacobian_lu(), g);
    out->V = sol.V;
    // Mᵀy = y − γ Πᵀ Pᵀ y must reproduce g.
    const Eigen::VectorXd Mty =
        out->y - problem.gamma * ApplyPolicyTranspose(sol.pi, m, MultiplyTranspose(P, out->y));
    out->adjoint_residual = (Mty - g).cwiseAbs().maxCoeff() / std::max(1.0, g.cwiseAbs().maxCoeff());
    if (!(out->adjoint_residual <= 1e-8))
      throw NumericalError(Cat(where, ": adjoint solve is inaccurate (relative residual ", out->adjoint_residual, ")"));
  } else {
    const UnrolledJacobian J = UnrolledQJacobian(domain_.model(), theta, problem, R, tau_, sol.Q, {}, directions);
    if (!J.converged)
      throw NumericalError(Cat(where, ": unrolled Jets did not converge in ", J.iterations, " iterations"));
    out->grad = J.dQ.transpose() * g;
  }
}

ObjectiveValue DecisionObjective::Evaluate(const Eigen::VectorXd& theta, bool with_gradient,
                                          const Eigen::MatrixXd* directions) {
  if (directions && directions->rows() != domain_.model().num_params())
    throw InputError(Cat("objective: directions must have ", domain_.model().num_params(), " rows"));
  const ModelClass& model = domain_.model();
  model.CheckTheta(theta, "theta");
  const TransitionsD P = model.Evaluate(theta);
  ValidateTransitions(P, domain_.problem().num_actions, Cat("model transitions at theta"));
  const int count = static_cast<int>(terms_.size());
  std::vector<TermOutput> outs(count);
  ParallelFor(count, options_.threads,
              [&](int t, int worker) {
                SolveTerm(t, P, theta, with_gradient, directions, *workspaces_[worker], &outs[t]);
              });
  ObjectiveValue result;
  for (int t = 0; t < count; ++t) {
    result.value += terms_[t].weight * outs[t].value.J;
    result.terms.push_back(outs[t].value);
    auto& h = result.health;
    h.max_planner_iterations = std::max(h.max_planner_iterations, outs[t].value.planner.iterations);
    h.max_planner_residual = std::max(h.max_planner_residual, outs[t].value.planner.residual);
    h.min_rcond = std::min(h.min_rcond, outs[t].rcond);
    h.max_adjoint_residual = std::max(h.max_adjoint_residual, outs[t].adjoint_residual);
  }
  if (!std::isfinite(result.value)) throw NumericalError("objective: the value is NaN or Inf");
  if (!with_gradient) return result;
  const double gamma = domain_.problem().gamma;
  switch (options_.grad_mode) {
    case GradMode::kIft: {
      std::vector<double> z;
      for (int t = 0; t < count; ++t)
        AccumulateAdjointOuter(*P.pattern, outs[t].y, outs[t].V, gamma * terms_[t].weight, &z);
      result.gradient = ContractTransitionDerivative(model, plan_, theta, z);
      if (directions) result.gradient = directions->transpose() * result.gradient;
      result.health.jet_passes = plan_.num_passes();
      break;
    }
    case GradMode::kUnroll: {
      result.gradient = Eigen::VectorXd::Zero(directions ? directions->cols() : model.num_params());
      for (int t = 0; t < count; ++t) result.gradient += terms_[t].weight * outs[t].grad;
      break;
    }
    case GradMode::kFd: {
      auto f = [&](const Eigen::VectorXd& x) { return Evaluate(x, false).value; };
      result.gradient = directions
                            ? DirectionalDifferences(f, theta, *directions, model.lower_bounds(), model.upper_bounds())
                            : CentralDifferences(f, theta, model.lower_bounds(), model.upper_bounds());
      break;
    }
  }
  if (!result.gradient.allFinite()) throw NumericalError("objective: the gradient is NaN or Inf");
  return result;
}

}  // namespace rdfl
