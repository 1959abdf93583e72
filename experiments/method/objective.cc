#include "experiments/method/objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "autodiff/finite_difference.h"
#include "autodiff/implicit_gradient.h"
#include "autodiff/model_vjp.h"
#include "autodiff/unrolled_gradient.h"
#include "core/error.h"
#include "core/soft_bellman.h"
#include "core/stopwatch.h"
#include "experiments/method/parallel.h"
#include "solvers/condition_estimate.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/state_system.h"

namespace rdfl {

namespace {

// Two preferences closer than this are one fixed point (e.g. w_train on the P(w) grid).
constexpr double kSamePreference = 1e-12;

bool SamePreference(const Preference& a, const Preference& b) {
  return a.size() == b.size() && (a - b).cwiseAbs().maxCoeff() <= kSamePreference;
}

bool LexicographicLess(const Preference& a, const Preference& b) {
  for (Eigen::Index k = 0; k < std::min(a.size(), b.size()); ++k)
    if (a[k] != b[k]) return a[k] < b[k];
  return a.size() < b.size();
}

// The groups of terms solved as one fixed point, and the order they are solved in.
// Reuse: equal preferences merged, in lexicographic order of w (so a chain walks w in
// small steps and each preference's neighbour is a good start); plain: one group per
// term in term order.
std::vector<std::vector<int>> GroupTerms(const std::vector<PreferenceTerm>& terms, bool merge_equal) {
  std::vector<int> order(terms.size());
  std::iota(order.begin(), order.end(), 0);
  if (merge_equal)
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return LexicographicLess(terms[a].w, terms[b].w); });
  std::vector<std::vector<int>> groups;
  for (int t : order) {
    if (groups.empty() || !merge_equal || !SamePreference(terms[groups.back().front()].w, terms[t].w))
      groups.emplace_back();
    groups.back().push_back(t);
  }
  return groups;
}

// 0 … count−1 cut into `pieces` contiguous runs, the first count % pieces one longer.
std::vector<std::vector<int>> ContiguousPieces(int count, int pieces) {
  std::vector<std::vector<int>> out;
  pieces = std::min(pieces, count);
  for (int c = 0, next = 0; c < pieces; ++c) {
    const int size = count / pieces + (c < count % pieces ? 1 : 0);
    out.emplace_back();
    for (int k = 0; k < size; ++k) out.back().push_back(next++);
  }
  return out;
}

// Jets of P_θ kept for all passes at once: nnz · passes Jets. Above 1 GiB the passes run
// one at a time after the solves instead (the same numbers, less overlap).
constexpr double kMaxJetStorageBytes = 1024.0 * 1024.0 * 1024.0;
double JetStorageBytes(const ModelClass& model, const SeedPlan& plan) {
  return static_cast<double>(model.pattern()->nnz()) * plan.num_passes() * sizeof(Jet);
}

// The secant predictor along the chain: x1 + α (x1 − x2), or x1 without a second point.
// Starting from it, the error of a neighbour's solution drops from O(Δw) to O(Δw²).
template <class V>
V Extrapolate(const V& x1, const V* x2, double alpha) {
  if (!x2 || x2->size() != x1.size()) return x1;
  V out(x1.size());
  for (std::size_t i = 0; i < static_cast<std::size_t>(x1.size()); ++i)
    out[i] = x1[i] + alpha * (x1[i] - (*x2)[i]);
  return out;
}

}  // namespace

void ObjectiveProfile::Add(const ObjectiveProfile& o) {
  build_seconds += o.build_seconds;
  plan_seconds += o.plan_seconds;
  evaluation_seconds += o.evaluation_seconds;
  adjoint_seconds += o.adjoint_seconds;
  jet_seconds += o.jet_seconds;
  groups += o.groups;
  newton_iterations += o.newton_iterations;
  solves.Add(o.solves);
}

// The rounding that the conditioning amplifies: 100 ε, for the few dozen operations behind
// each entry of P_θ, ∂P/∂θ, V* and Q^π (measured: the real error reached 26 ε κ o at
// γ = 0.9, τ = 1e3, test health_bound; docs/math.md, "How accurate is a gradient").
constexpr double kRoundingUnits = 100.0;
// κ as an amplifier, capped: κ∞ = (1 + γ)/(1 − γ) is the constant mode's (A⁻¹1 = 1/(1 − γ)),
// which moves every Q alike and so not π; the modes that move π are amplified by the
// chain's mixing, at most κ. Measured (test health_bound, 12 000 cases): with the cap at
// 1000 the estimate still bounds every real error, without it it overstates them by up to
// 1e4 at 1 − γ = 1e-4, τ = 1, and refuses gradients that are good to 1e-7.
constexpr double kMaxConditionFactor = 1000.0;

double ConditioningTerm(const GradientHealth& h) {
  const double eps = std::numeric_limits<double>::epsilon();
  return (kRoundingUnits * eps + h.max_planner_residual) * std::min(h.max_condition, kMaxConditionFactor) *
         std::max(h.max_value_offset, h.max_value_over_tau);
}

double GradientHealth::EstimatedRelativeError() const {
  const double eps = std::numeric_limits<double>::epsilon();
  const double estimate = max_adjoint_relative_residual +
                          eps * std::max(max_adjoint_cancellation, max_value_offset) +
                          ConditioningTerm(*this) + saturation;
  return std::isfinite(estimate) ? std::min(estimate, 1.0) : 1.0;
}

namespace {

// The sums of GradientHealth::saturation over the states of one evaluation: the weight of
// state s in the gradient, w_s = ρ(s) (1 − max_a π) max_a |Q^π − V^π|, and the part of it
// that rounding decides: counted min(1, ε / (1 − max_a π) + u_ρ(s)), where 1 − max_a π is
// below rounding (a saturated softmax) or ρ(s) is (u_ρ = 100 ε κ* ‖ρ‖∞ / |ρ(s)|: a state
// that only the rounding of the visitation solve reaches, whose w_s is noise; issue 31, the
// Eigen LU's ρ at an unreachable state carried a 1e39 relative error past the check).
void SaturationWeights(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int m, double condition_true,
                       double* saturated, double* total) {
  const double eps = std::numeric_limits<double>::epsilon();
  const double rho_noise = kRoundingUnits * eps * condition_true * eval.rho.cwiseAbs().maxCoeff();
  *saturated = *total = 0.0;
  for (Eigen::Index s = 0; s < eval.V.size(); ++s) {
    Eigen::Index best = s * m;
    for (Eigen::Index a = s * m; a < (s + 1) * m; ++a)
      if (pi[a] > pi[best]) best = a;
    double rest = 0.0, advantage = 0.0;  // 1 − max π as the sum of the others (no rounding of 1 − π)
    for (Eigen::Index a = s * m; a < (s + 1) * m; ++a) {
      if (a != best) rest += pi[a];
      advantage = std::max(advantage, std::abs(eval.Qpi[a] - eval.V[s]));
    }
    const double rho = std::abs(eval.rho[s]);
    const double w = rho * rest * advantage;
    if (!(w > 0.0)) continue;
    *total += w;
    *saturated += w * std::min(1.0, eps / rest + rho_noise / rho);
  }
}

// ‖Q^π‖∞ / max_{s,a} |A^π(s,a)| over the visited states, at most 1/ε: the advantages that
// ∂J/∂Q carries are differences of Q^π values, each rounded to ε‖Q^π‖ (issue 31: at τ = 1e3
// the values are a common offset τ log m / (1 − γ) thousands of times the advantages).
double AdvantageOffset(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int m) {
  const double eps = std::numeric_limits<double>::epsilon();
  double norm = 0.0, advantage = 0.0;
  for (Eigen::Index s = 0; s < eval.V.size(); ++s) {
    if (!(std::abs(eval.rho[s]) > 0.0)) continue;
    for (Eigen::Index a = s * m; a < (s + 1) * m; ++a) {
      double adv = 0.0;
      for (Eigen::Index b = s * m; b < (s + 1) * m; ++b) adv += pi[b] * (eval.Qpi[a] - eval.Qpi[b]);
      norm = std::max(norm, std::abs(eval.Qpi[a]));
      advantage = std::max(advantage, std::abs(adv));
    }
  }
  // No advantage at all (one action, or a flat Q^π): g is exactly 0, and nothing cancels.
  if (!(advantage > 0.0)) return 1.0;
  return norm > 0.0 ? std::max(1.0, norm / std::max(advantage, eps * norm)) : 1.0;
}

// ‖V‖∞ / (max V − min V), at most 1/ε: see GradientHealth::max_value_offset.
double ValueOffset(const Eigen::VectorXd& V) {
  if (V.size() == 0) return 1.0;
  const double norm = V.cwiseAbs().maxCoeff(), spread = V.maxCoeff() - V.minCoeff();
  const double eps = std::numeric_limits<double>::epsilon();
  return norm > 0.0 ? std::max(1.0, norm / std::max(spread, eps * norm)) : 1.0;
}

// gᵀ dQ*/dθ (or gᵀ dQ*/dθ · D) by unrolled Jets.
Eigen::VectorXd UnrolledTermGradient(const ModelClass& model, const Eigen::VectorXd& theta,
                                     const Problem& problem, const Eigen::VectorXd& R, double tau,
                                     const Eigen::VectorXd& Q, const Eigen::VectorXd& g,
                                     const Eigen::MatrixXd* directions, const std::string& where) {
  const UnrolledJacobian J = UnrolledQJacobian(model, theta, problem, R, tau, Q, {}, directions);
  if (!J.converged)
    throw NumericalError(Cat(where, ": unrolled Jets did not converge in ", J.iterations, " iterations"));
  return J.dQ.transpose() * g;
}

}  // namespace

// What one group's solve produced: its value and health, the adjoint pieces of the IFT
// gradient, and (reuse path) what the next preference along the chain starts from.
struct DecisionObjective::GroupOutput {
  TermValue value;
  Eigen::VectorXd V, y;  // planner values and adjoint (ift)
  Eigen::VectorXd grad;  // this group's gradient (unroll)
  double adjoint_residual = 0.0;
  // ‖Mᵀy − g‖∞, ‖g‖∞ and the cancelling terms' size (see PrecisionCheck in Evaluate).
  double adjoint_error = 0.0, adjoint_rhs_norm = 0.0, adjoint_terms = 0.0;
  std::string where;
  double rcond = 1.0;
  // κ∞ of the planner's A = I − γΠP_θ and of the evaluation's A* (solvers/condition_estimate.h).
  double condition_model = 1.0, condition_true = 1.0;
  // GradientHealth::saturation's sums over this group's states: Σ w_s min(1, ε/(1 − max π))
  // and Σ w_s, w_s = ρ(s) (1 − max_a π(a|s)) max_a |A(s,a)|.
  double saturated_weight = 0.0, gradient_weight = 0.0;
  double advantage_offset = 1.0;  // AdvantageOffset: ‖Q^π‖∞ / max |A^π|
  PolicyEvaluation eval;
  std::vector<double> u;  // A⁻ᵀ Pᵀ g of the adjoint solve
  ObjectiveProfile profile;
};

// What a group ended with at the previous θ: the warm start of the next evaluation.
struct DecisionObjective::Memory {
  Eigen::VectorXd V;
  PolicyEvaluation eval;  // iterative solvers only (a direct solver ignores guesses)
  std::vector<double> u;
};

// The solvers a sequence of groups runs on: a worker thread's (plain path, direct) or
// a chain's (reuse path, iterative, its reference factorisations carried along the chain
// and from one θ to the next).
struct DecisionObjective::Lane {
  // `share_workspace`: the model's and the true MDP's systems have the same size, so
  // the two solvers (which this lane's one thread runs in turn) can share GMRES storage.
  Lane(SystemSolver planner, SystemSolver evaluation, bool share_workspace)
      : planner_solver(std::move(planner)), evaluation_solver(std::move(evaluation)) {
    if (share_workspace) evaluation_solver.ShareGmresWorkspaceWith(planner_solver);
  }
  SystemSolver planner_solver, evaluation_solver;
  CsrMatrix jacobian;  // A = I − γ Π P_θ at the last fixed point (the adjoint's matrix)
};

namespace {

// ILU(0) only for discounted systems (γ < 1): its iteration count is bounded through γ,
// while with γ = 1 (the toy's episodic chain) A can be ill-conditioned enough that a
// 1e-13 residual is not a 1e-8 gradient; those systems keep the nearby LU.
SystemSolver ChainSolver(LuBackend lu, const ReuseOptions& reuse, double gamma) {
  const Preconditioning kind = gamma < 1.0 ? reuse.preconditioning : Preconditioning::kNearbyLu;
  return SystemSolver::Iterative(lu, reuse.refresh_after, kind, reuse.ilu_krylov);
}

}  // namespace

DecisionObjective::DecisionObjective(const Domain& domain, std::vector<PreferenceTerm> terms,
                                     ObjectiveOptions options)
    : domain_(domain),
      terms_(std::move(terms)),
      options_(options),
      tau_(options.tau > 0.0 ? options.tau : domain.problem().tau),
      plan_(domain.model()) {
  options_.Validate();
  if (terms_.empty()) throw InputError("objective: no preference terms (check --pw and --lambda)");
  for (const auto& t : terms_)
    if (t.w.size() != domain.problem().num_bases())
      throw InputError(Cat("objective: preference ", FormatPreference(t.w), " has ", t.w.size(),
                           " weights; the domain has ", domain.problem().num_bases(), " reward bases"));
  const bool reuse = UsesReuse();
  group_terms_ = GroupTerms(terms_, reuse);
  group_of_term_.assign(terms_.size(), -1);
  for (std::size_t g = 0; g < group_terms_.size(); ++g)
    for (int t : group_terms_[g]) group_of_term_[t] = static_cast<int>(g);
  previous_.resize(group_terms_.size());
  const LuBackend lu = options_.planner.lu;
  if (reuse) {
    chain_groups_ = ContiguousPieces(static_cast<int>(group_terms_.size()), options_.reuse.chains);
    for (std::size_t c = 0; c < chain_groups_.size(); ++c)
      lanes_.push_back(
          std::make_unique<Lane>(ChainSolver(lu, options_.reuse, domain.problem().gamma),
                                 ChainSolver(lu, options_.reuse, domain.true_problem().gamma),
                                 domain.problem().num_states == domain.true_problem().num_states));
  } else {
    for (int k = 0; k < options_.threads; ++k)
      lanes_.push_back(std::make_unique<Lane>(SystemSolver::Direct(lu), SystemSolver::Direct(lu), false));
  }
}

DecisionObjective::~DecisionObjective() = default;

bool DecisionObjective::UsesReuse() const {
  return options_.reuse.enabled && options_.planner.method == PlannerMethod::kNewton;
}

void DecisionObjective::SolveGroup(int group, const TransitionsD& P, const Eigen::VectorXd& theta,
                                   bool with_gradient, const Eigen::MatrixXd* directions, Lane& lane,
                                   const Neighbours& near, GroupOutput* out) {
  const Problem& problem = domain_.problem();
  const int m = problem.num_actions;
  const int t = group_terms_[group].front();
  const Preference& w = terms_[t].w;
  const std::string where = Cat("objective term ", t, " (w = ", FormatPreference(w), ")");
  const GmresOptions& krylov = options_.reuse.krylov;  // ignored by direct solvers
  const Memory* previous = options_.warm_start && previous_[group].V.size() ? &previous_[group] : nullptr;
  const GroupOutput *neighbour = near.first, *second = near.second;

  // The warm start: the same preference at the previous θ if there is one (θ moves by an
  // optimiser step, so that fixed point is the nearest), else the secant prediction from
  // the neighbouring preferences at this θ (math.md: V* is smooth in w), else cold.
  const Eigen::VectorXd R = CombineRewards(problem.rewards, w);
  Eigen::VectorXd predicted;
  if (!previous && neighbour)
    predicted = Extrapolate(neighbour->V, second ? &second->V : nullptr, near.alpha);
  const Eigen::VectorXd* warm = previous ? &previous->V : neighbour ? &predicted : nullptr;
  Stopwatch watch;
  const PlannerSolution sol = Plan(problem, P, *model_system_, R, tau_, warm, options_.planner, krylov,
                                   lane.planner_solver, &lane.jacobian, where);
  out->profile.plan_seconds += watch.Seconds();
  out->profile.groups = 1;
  out->profile.newton_iterations = sol.health.iterations;
  out->profile.solves.Add(sol.solves);
  out->V = sol.V;
  const bool need_gradient = with_gradient && options_.grad_mode != GradMode::kFd;

  // Deploy in the true MDP: the planner's Q read at the true states through the lift
  // (identity unless the domain's true MDP is finer), then the soft policy of the lifted
  // Q, evaluated exactly in P*. The lift is linear, so its gradient pulls back by Lᵀ below.
  const Problem& truth = domain_.true_problem();
  const QLift* lift = domain_.q_lift();
  const Eigen::VectorXd R_true = lift ? CombineRewards(truth.rewards, w) : R;
  Eigen::VectorXd pi_true;
  if (lift) SoftPolicy(LiftQ(lift, sol.Q, m), m, tau_, nullptr, &pi_true);
  const Eigen::VectorXd& pi = lift ? pi_true : sol.pi;
  PolicyEvaluation predicted_eval;
  if (!previous && neighbour) {
    predicted_eval.V = Extrapolate(neighbour->eval.V, second ? &second->eval.V : nullptr, near.alpha);
    predicted_eval.rho = Extrapolate(neighbour->eval.rho, second ? &second->eval.rho : nullptr, near.alpha);
  }
  const PolicyEvaluation* guess = previous ? &previous->eval : neighbour ? &predicted_eval : nullptr;
  watch.Restart();
  out->eval = EvaluatePolicy(truth, domain_.true_transitions(), *true_system_, R_true, pi, need_gradient,
                             krylov, lane.evaluation_solver, guess, where);
  out->profile.evaluation_seconds += watch.Seconds();
  out->profile.solves.Add(out->eval.solves);
  out->value.J = out->eval.J;
  out->value.planner = sol.health;
  // The rcond rule: the smaller estimate of the two factorised systems. −1 means the
  // solver built no LU (ILU(0)-preconditioned GMRES throughout): no estimate is not
  // evidence of ill-conditioning, and GMRES's true-residual test vouched for the solves.
  out->rcond =
      std::min(sol.health.rcond < 0 ? 1.0 : sol.health.rcond, out->eval.rcond < 0 ? 1.0 : out->eval.rcond);
  if (need_gradient) {
    watch.Restart();
    const Eigen::VectorXd g = PullBackQGradient(lift, ReturnGradientWrtQ(out->eval, pi, m, tau_), m);
    out->advantage_offset = AdvantageOffset(out->eval, pi, truth.num_actions);
    if (options_.grad_mode == GradMode::kIft) {
      out->u = previous && !previous->u.empty() ? previous->u
               : neighbour && !neighbour->u.empty()
                   ? Extrapolate(neighbour->u, second ? &second->u : nullptr, near.alpha)
                   : std::vector<double>(problem.num_states, 0.0);
      SoftBellmanAdjoint adjoint = AdjointSolve(P, sol.pi, m, problem.gamma, lane.jacobian, g, krylov,
                                                lane.planner_solver, &out->u, where);
      out->profile.solves.Add(adjoint.solve.Counts());
      out->y = std::move(adjoint.y);
      out->adjoint_residual = adjoint.residual;
      out->adjoint_error = adjoint.error;
      out->adjoint_rhs_norm = adjoint.rhs_norm;
      out->adjoint_terms = adjoint.cancelling_terms;
      out->where = where;
    } else {
      out->grad = UnrolledTermGradient(domain_.model(), theta, problem, R, tau_, sol.Q, g, directions, where);
    }
    // The conditioning of the two systems this gradient went through (issue 31): γ < 1
    // costs nothing (the bound (1 + γ)/(1 − γ)); γ = 1 runs Hager's estimator on the
    // lane's own solvers, whose last matrices these are.
    out->condition_model = problem.gamma < 1.0
                               ? (1.0 + problem.gamma) / (1.0 - problem.gamma)
                               : ConditionInf(lane.jacobian, problem.gamma, lane.planner_solver, krylov,
                                              Cat(where, ": model system"), &out->profile.solves);
    if (truth.gamma < 1.0) {
      out->condition_true = (1.0 + truth.gamma) / (1.0 - truth.gamma);
    } else {
      CsrMatrix A_true;
      true_system_->Assemble(domain_.true_transitions(), pi, truth.gamma, &A_true);
      out->condition_true = ConditionInf(A_true, truth.gamma, lane.evaluation_solver, krylov,
                                         Cat(where, ": true system"), &out->profile.solves);
    }
    SaturationWeights(out->eval, pi, truth.num_actions, out->condition_true, &out->saturated_weight,
                      &out->gradient_weight);
    out->profile.adjoint_seconds += watch.Seconds();
  }
  // The fill is a level, not a count: the lanes' current factorisations.
  out->profile.solves.lu_nnz = std::max({out->profile.solves.lu_nnz, lane.planner_solver.stats().lu_nnz,
                                         lane.evaluation_solver.stats().lu_nnz});
  // Q^π (n·m) served only g above; neighbours and warm starts use V^π and ρ (n), so it is
  // not kept: two n·m vectors per preference less at the peak (docs/performance.md, "Peak memory").
  out->eval.Qpi = Eigen::VectorXd();
  if (options_.warm_start) {
    if (lane.planner_solver.iterative())
      previous_[group] = {out->V, out->eval, out->u};
    else
      previous_[group] = {out->V, {}, {}};
  }
}

void DecisionObjective::SolveChain(int c, const TransitionsD& P, const Eigen::VectorXd& theta,
                                   bool with_gradient, const Eigen::MatrixXd* directions,
                                   std::vector<GroupOutput>* outs) {
  Lane& lane = *lanes_[c];
  if (!options_.warm_start) {
    // A cold evaluation: nothing from an earlier θ (the symbolic analyses are kept).
    lane.planner_solver.Forget();
    lane.evaluation_solver.Forget();
  }
  Neighbours near;
  int neighbour_group = -1, second_group = -1;
  for (int g : chain_groups_[c]) {
    // α from the preferences: (w − w1)·(w1 − w2) / ‖w1 − w2‖² (1 on an even grid).
    near.alpha = 0.0;
    if (near.second) {
      const Preference& w = terms_[group_terms_[g].front()].w;
      const Preference& w1 = terms_[group_terms_[neighbour_group].front()].w;
      const Preference& w2 = terms_[group_terms_[second_group].front()].w;
      near.alpha = (w - w1).dot(w1 - w2) / (w1 - w2).squaredNorm();
    }
    SolveGroup(g, P, theta, with_gradient, directions, lane, near, &(*outs)[g]);
    near.second = near.first;
    second_group = neighbour_group;
    near.first = &(*outs)[g];
    neighbour_group = g;
  }
}

// The adjoints' precision judged against the objective's gradient, not each term's own:
// the IFT gradient is Σ_g c_g Bᵀ y_g, so an adjoint error e_g = ‖Mᵀy_g − g_g‖∞ matters as
// c_g e_g against the largest right-hand side c_g ‖g_g‖∞ of the objective. A term whose
// soft policy is saturated (small τ: ‖g‖∞ ≈ 1e-169 at w = 0.5 on the toy at τ = 0.1)
// contributes nothing to the gradient, and its relative precision does not matter; when
// every term is tiny (huge τ: ‖g‖ = O(1/τ) everywhere) the scale is tiny too, and the
// check still catches the 46 % error of the toy at τ = 1e170.
void DecisionObjective::CheckAdjointPrecision(const std::vector<GroupOutput>& outs, GradientHealth* h) const {
  std::vector<double> weight(outs.size(), 0.0);
  for (std::size_t t = 0; t < terms_.size(); ++t) weight[group_of_term_[t]] += std::abs(terms_[t].weight);
  double scale = 0.0;
  for (std::size_t k = 0; k < outs.size(); ++k)
    if (outs[k].y.size()) scale = std::max(scale, weight[k] * outs[k].adjoint_rhs_norm);
  if (!(scale > 0.0)) return;  // every right-hand side is 0: the gradient is exactly 0
  const double domain_tau = domain_.problem().tau;
  const std::string advice = tau_ > domain_tau ? "try a smaller --tau"
                             : tau_ < domain_tau
                                 ? Cat("try a larger --tau (at τ = ", tau_,
                                       " the soft policy is nearly greedy and its gradient underflows)")
                                 : "try another --tau";
  for (std::size_t k = 0; k < outs.size(); ++k) {
    const GroupOutput& o = outs[k];
    if (!o.y.size()) continue;
    const double relative = weight[k] * o.adjoint_error / scale;
    h->max_adjoint_relative_residual = std::max(h->max_adjoint_relative_residual, relative);
    h->max_adjoint_cancellation =
        std::max(h->max_adjoint_cancellation, std::max(1.0, weight[k] * o.adjoint_terms / scale));
    if (!(relative <= GradientHealth::kMaxRelativeError))
      throw NumericalError(Cat(o.where, ": adjoint solve lost its precision (residual ", relative,
                               " relative to the objective's largest adjoint right-hand side, of size ",
                               scale, "); ", advice));
  }
}

// What makes a gradient's estimated error exceed kMaxRelativeError, in words (issue 31: a
// 6x error had passed with precision_ok true; now the record says why it is not ok).
void DecisionObjective::ExplainPrecision(GradientHealth* h) const {
  h->precision_cause.clear();
  if (h->PrecisionOk()) return;
  const double conditioning = ConditioningTerm(*h);
  if (h->saturation >= conditioning && h->saturation > 0)
    h->precision_cause =
        Cat("the soft policy is saturated at τ = ", tau_, " (", h->saturation,
            " of the gradient's weight is in states where 1 − max π is below rounding); try a larger --tau");
  else
    h->precision_cause = Cat(
        h->condition_where, " has condition number ", h->max_condition, " and the values are ",
        std::max(h->max_value_offset, h->max_value_over_tau),
        " times their spread (or τ); γ closer to 1 or a larger τ amplify rounding beyond double precision");
}

ObjectiveValue DecisionObjective::Evaluate(const Eigen::VectorXd& theta, bool with_gradient,
                                           const Eigen::MatrixXd* directions) {
  const Stopwatch wall;
  if (directions && directions->rows() != domain_.model().num_params())
    throw InputError(Cat("objective: directions must have ", domain_.model().num_params(), " rows"));
  const ModelClass& model = domain_.model();
  model.CheckTheta(theta, "theta");
  ObjectiveValue result;
  Stopwatch watch;
  const TransitionsD P = model.Evaluate(theta);
  ValidateTransitions(P, domain_.problem().num_actions, Cat("model transitions at theta"));
  CheckTermination(P, domain_.problem().termination, domain_.problem().num_actions,
                   "model transitions at theta");
  result.profile.build_seconds = watch.Seconds();
  const int count = static_cast<int>(terms_.size());
  // One output per group (the plain path: one group per term).
  std::vector<GroupOutput> outs(group_terms_.size());
  if (!model_system_ || &model_system_->transition_pattern() != P.pattern.get())
    model_system_ = std::make_unique<StateSystem>(P.pattern, domain_.problem().num_actions);
  const TransitionsD& P_true = domain_.true_transitions();
  if (!true_system_ || &true_system_->transition_pattern() != P_true.pattern.get())
    true_system_ = std::make_unique<StateSystem>(P_true.pattern, domain_.true_problem().num_actions);
  TransitionJets jets;  // filled ahead by a worker (reuse path, more than one thread)
  double jets_seconds = 0.0;
  if (UsesReuse()) {
    // With more than one thread the Jet passes of P_θ (which do not depend on the
    // preferences) are one more task after the chains: the worker whose chain ends first
    // runs them while the others finish, instead of all waiting for them afterwards.
    const int num_chains = static_cast<int>(chain_groups_.size());
    const bool jets_ahead = with_gradient && options_.grad_mode == GradMode::kIft && options_.threads > 1 &&
                            !UsesModelVjp(model, options_.model_vjp) &&
                            JetStorageBytes(model, plan_) <= kMaxJetStorageBytes;
    ParallelForDynamic(num_chains + (jets_ahead ? 1 : 0), options_.threads, [&](int c, int) {
      if (c < num_chains)
        SolveChain(c, P, theta, with_gradient, directions, &outs);
      else {
        const Stopwatch jet_watch;
        jets = EvaluateTransitionJets(model, plan_, theta);
        jets_seconds = jet_watch.Seconds();
      }
    });
  } else {
    // Direct solves do not depend on what a solver solved before, so groups go to the
    // threads statically and each thread's lane serves whichever groups it gets.
    ParallelFor(static_cast<int>(outs.size()), options_.threads, [&](int g, int worker) {
      SolveGroup(g, P, theta, with_gradient, directions, *lanes_[worker], Neighbours{}, &outs[g]);
    });
  }
  for (int t = 0; t < count; ++t) {
    const GroupOutput& o = outs[group_of_term_[t]];
    result.value += terms_[t].weight * o.value.J;
    result.terms.push_back(o.value);
    auto& h = result.health;
    h.max_planner_iterations = std::max(h.max_planner_iterations, o.value.planner.iterations);
    h.max_planner_residual = std::max(h.max_planner_residual, o.value.planner.residual);
    h.min_rcond = std::min(h.min_rcond, o.rcond);
    h.max_adjoint_residual = std::max(h.max_adjoint_residual, o.adjoint_residual);
    // The value offset amplifies rounding in the IFT contraction only: counted where an adjoint was solved.
    // (A term whose adjoint right-hand side is exactly 0 contributes an exact 0.)
    if (o.y.size() && o.adjoint_rhs_norm > 0.0)
      h.max_value_offset = std::max({h.max_value_offset, ValueOffset(o.V), o.advantage_offset});
    if (o.V.size()) h.max_value_over_tau = std::max(h.max_value_over_tau, o.V.cwiseAbs().maxCoeff() / tau_);
    if (o.condition_model > h.max_condition) {
      h.max_condition = o.condition_model;
      h.condition_where = Cat(o.where, ": the planner's A = I − γΠP_θ (γ = ", domain_.problem().gamma, ")");
    }
    if (o.condition_true > h.max_condition) {
      h.max_condition = o.condition_true;
      h.condition_where =
          Cat(o.where, ": the evaluation's A* = I − γΠP* (γ = ", domain_.true_problem().gamma, ")");
    }
  }
  for (const GroupOutput& o : outs) result.profile.Add(o.profile);
  if (with_gradient) {
    // Saturation over the whole objective: each group's sums weighted by its terms' weights.
    std::vector<double> group_weight(outs.size(), 0.0);
    for (int t = 0; t < count; ++t) group_weight[group_of_term_[t]] += std::abs(terms_[t].weight);
    double saturated = 0.0, total = 0.0;
    for (std::size_t k = 0; k < outs.size(); ++k) {
      saturated += group_weight[k] * outs[k].saturated_weight;
      total += group_weight[k] * outs[k].gradient_weight;
    }
    result.health.saturation = total > 0.0 ? saturated / total : 0.0;
  }
  if (with_gradient && options_.grad_mode == GradMode::kIft) CheckAdjointPrecision(outs, &result.health);
  if (!std::isfinite(result.value)) throw NumericalError("objective: the value is NaN or Inf");
  if (with_gradient) {
    const double gamma = domain_.problem().gamma;
    // The weight of each group: the sum over its terms.
    std::vector<double> weight(outs.size(), 0.0);
    for (int t = 0; t < count; ++t) weight[group_of_term_[t]] += terms_[t].weight;
    switch (options_.grad_mode) {
      case GradMode::kIft: {
        watch.Restart();
        std::vector<double> z;
        for (std::size_t k = 0; k < outs.size(); ++k)
          AccumulateAdjointOuter(*P.pattern, outs[k].y, outs[k].V, gamma * weight[k], &z);
        // The adjoints and values have served z: freed before the Jet passes below
        // allocate nnz Jets, so the two do not add up at the peak.
        std::vector<GroupOutput>().swap(outs);
        int passes = plan_.num_passes();
        result.gradient = jets.empty() ? TransitionVjp(model, plan_, theta, z, options_.model_vjp, &passes)
                                       : ContractTransitionDerivative(model, plan_, jets, z);
        if (directions) result.gradient = directions->transpose() * result.gradient;
        result.transition_gradient = std::move(z);
        result.health.jet_passes = passes;
        result.profile.jet_seconds = watch.Seconds() + jets_seconds;
        break;
      }
      case GradMode::kUnroll: {
        result.gradient = Eigen::VectorXd::Zero(directions ? directions->cols() : model.num_params());
        for (std::size_t k = 0; k < outs.size(); ++k) result.gradient += weight[k] * outs[k].grad;
        break;
      }
      case GradMode::kFd: {
        auto f = [&](const Eigen::VectorXd& x) { return Evaluate(x, false).value; };
        result.gradient =
            directions
                ? DirectionalDifferences(f, theta, *directions, model.lower_bounds(), model.upper_bounds())
                : CentralDifferences(f, theta, model.lower_bounds(), model.upper_bounds());
        break;
      }
    }
    if (!result.gradient.allFinite()) throw NumericalError("objective: the gradient is NaN or Inf");
    ExplainPrecision(&result.health);
  }
  result.profile.wall_seconds = wall.Seconds();
  return result;
}

}  // namespace rdfl
