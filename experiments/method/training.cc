#include "experiments/method/training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/rng.h"
#include "experiments/method/method_settings.h"

namespace rdfl {

namespace {
constexpr EnumName<Method> kMethodNames[] = {
    {Method::kMle, "mle"}, {Method::kDf, "df"}, {Method::kRdf, "rdf"}, {Method::kTrue, "true"}};
}  // namespace

Method ParseMethod(const std::string& text, const std::string& flag) {
  return ParseEnum(text, kMethodNames, flag, "method");
}

std::string ToString(Method method) { return EnumToString(method, kMethodNames); }

void TrainSettings::Validate() const {
  if (restarts < 1 || restarts > 10000)
    throw InputError(Cat("--restarts: must be in [1, 10000] (got ", restarts, ")"));
  ValidateLambda(lambda);
  if (delta && !(*delta >= 0.0 && std::isfinite(*delta)))
    throw InputError(Cat("--delta: must be a finite number >= 0 (got ", RoundTripText(*delta), ")"));
  if (delta && method != Method::kRdf) throw InputError("--delta: applies to --method rdf only");
  if (dual_steps < 1 || dual_steps > 1000)
    throw InputError(Cat("--dual-steps: must be in [1, 1000] (got ", dual_steps, ")"));
  if (pw_tolerance && !(*pw_tolerance > 0.0 && *pw_tolerance < 1.0))
    throw InputError(Cat("--pw-tolerance: must be in (0, 1) (got ", RoundTripText(*pw_tolerance), ")"));
  if (pw_tolerance && method != Method::kRdf)
    throw InputError("--pw-tolerance: applies to --method rdf only");
  if (pw_tolerance && !HasIntervalFamily(pw.spec))
    throw InputError(
        Cat("--pw-tolerance: P(w) ", Quoted(pw.spec, 60),
            " has fixed nodes (points:, simplex:, dirichlet:); the tolerance applies to uniform:, beta: "
            "and normal: intervals"));
  // adaptive places its nodes by J_w's error estimate, which only --pw-tolerance computes;
  // without it the rule would be a fixed composite Gauss–Kronrod grid, not adaptive.
  if (pw.rule == QuadratureRule::kAdaptive && method == Method::kRdf && !pw_tolerance)
    throw InputError(
        "--pw-rule adaptive: needs --pw-tolerance EPS for --method rdf (it bisects where the estimated "
        "error of the P(w) term is largest until it is <= EPS)");
  if (anneal_tau && !(*anneal_tau >= 1e-3 && *anneal_tau <= 1e3))
    throw InputError(Cat("--anneal-tau: must be in [0.001, 1000] (got ", RoundTripText(*anneal_tau), ")"));
  if (anneal_tau && method != Method::kDf && method != Method::kRdf)
    throw InputError("--anneal-tau: applies to --method df and rdf only");
  if (anneal_tau && pw_tolerance)
    throw InputError("--anneal-tau: cannot be combined with --pw-tolerance yet");
  if (anneal_stages < 2 || anneal_stages > 1000)
    throw InputError(Cat("--anneal-stages: must be in [2, 1000] (got ", anneal_stages, ")"));
  if (anneal_tau && adam.iterations < anneal_stages)
    throw InputError(Cat("--anneal-stages: ", anneal_stages,
                         " stages need at least as many --iterations (got ", adam.iterations, ")"));
  if (pw_reestimate_every < 1 || pw_reestimate_every > 1000000)
    throw InputError(Cat("--pw-reestimate-every: must be in [1, 1000000] (got ", pw_reestimate_every, ")"));
  if (pw_schedule != PwSchedule::kFull && pw_tolerance)
    throw InputError(Cat("--pw-schedule ", ToString(pw_schedule),
                         ": cannot be combined with --pw-tolerance yet (accepted: full)"));
  if (pw_schedule != PwSchedule::kFull && anneal_tau)
    throw InputError(Cat("--pw-schedule ", ToString(pw_schedule),
                         ": cannot be combined with --anneal-tau yet (accepted: full)"));
  aggregated.Validate();
  multilevel.Validate();
  adam.Validate();
  objective.Validate();
}

namespace {

Eigen::VectorXd RestartPoint(const DecisionDomain& model, std::uint64_t seed, int restart) {
  if (restart == 0) return model.SeededStart(seed);  // default θ, jittered by the seed
  Rng rng(DeriveSeed(seed, static_cast<std::uint64_t>(restart)));
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  Eigen::VectorXd theta(model.num_params());
  for (int j = 0; j < theta.size(); ++j) theta[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
  return theta;
}

}  // namespace

namespace {

// Where an optimisation's preference terms come from: a fixed list, or (--pw-tolerance)
// the quadrature chosen at the current θ, re-chosen every `every` evaluations.
struct TermSource {
  std::vector<PreferenceTerm> fixed;
  // `first`: the first choice of a restart (the final re-choice at the returned θ is not).
  std::function<std::vector<PreferenceTerm>(const Eigen::VectorXd& theta, bool first)> choose;
  int every = 0;
};

// The stage temperatures of --anneal-tau (empty without it).
std::vector<double> AnnealingTemperatures(const DecisionDomain& domain, const TrainSettings& settings) {
  if (!settings.anneal_tau) return {};
  const double tau0 = settings.objective.tau > 0.0 ? settings.objective.tau : domain.default_tau();
  std::vector<double> taus;
  for (int k = 0; k < settings.anneal_stages; ++k)
    taus.push_back(
        tau0 * std::pow(*settings.anneal_tau / tau0, static_cast<double>(k) / (settings.anneal_stages - 1)));
  taus.back() = *settings.anneal_tau;
  return taus;
}

Eigen::VectorXd ClampToBox(const Eigen::VectorXd& theta, const DecisionDomain& model) {
  return theta.cwiseMax(model.lower_bounds()).cwiseMin(model.upper_bounds());
}

// Maximises the objective of the terms from each restart point; returns the best. A stop
// request ends the restart at its next step and skips the restarts not yet started; the
// best θ so far is then scored as usual (on the full rule), unless a second request asks
// to skip that too (result->objective NaN).
void OptimiseTerms(const DecisionDomain& domain, const TermSource& source, const TrainSettings& settings,
                   const std::vector<Eigen::VectorXd>& starts, const StopToken& stop, TrainResult* result) {
  const DecisionDomain& model = domain;
  std::unique_ptr<TrainingObjective> objective;
  int evaluations = 0;
  // Rebuilding the objective drops its warm starts, so it is done only when the terms change.
  auto retarget = [&](const Eigen::VectorXd& theta, bool first) {
    objective = domain.MakeObjective(source.choose(theta, first), settings.objective);
    evaluations = 0;
  };
  if (!source.choose) objective = domain.MakeObjective(source.fixed, settings.objective);
  // --pw-schedule aggregated (RDF's terms): Adam steps on the aggregated gradient; `objective`
  // (the full rule) scores each restart's θ and the returned one.
  std::unique_ptr<AggregatedObjective> aggregated;
  if (settings.method == Method::kRdf && settings.pw_schedule == PwSchedule::kAggregated && !source.choose)
    aggregated =
        std::make_unique<AggregatedObjective>(domain, source.fixed, settings.objective, settings.aggregated);
  // --pw-schedule multilevel (RDF's terms): the restarts step on the coarse rule; the best
  // restart is polished on the full rule below (pw_schedule.h). No coarse rule when it
  // would be the full one.
  std::unique_ptr<TrainingObjective> coarse;
  if (settings.method == Method::kRdf && settings.pw_schedule == PwSchedule::kMultilevel && !source.choose &&
      NodeCount(source.fixed) > settings.multilevel.coarse_nodes)
    coarse =
        domain.MakeObjective(CoarseTerms(source.fixed, settings.multilevel.coarse_nodes), settings.objective);
  int restart_evaluations = 0;
  const int full_from = settings.adam.iterations - settings.aggregated.FullSteps(settings.adam.iterations);
  auto f = [&](const Eigen::VectorXd& theta) {
    if (aggregated) {
      // The restart's start and its last steps on the full rule (pw_schedule.h).
      const bool all = restart_evaluations == 0 || restart_evaluations > full_from;
      ++restart_evaluations;
      const ObjectiveValue v = aggregated->Evaluate(theta, all);
      result->preference_solves += v.profile.groups;
      return ValueAndGradient{v.value, v.gradient};
    }
    if (coarse) {
      const ObjectiveValue v = coarse->Evaluate(theta, true);
      result->preference_solves += v.profile.groups;
      return ValueAndGradient{v.value, v.gradient};
    }
    if (source.choose && (!objective || evaluations >= source.every)) retarget(theta, !objective);
    ++evaluations;
    const ObjectiveValue v = objective->Evaluate(theta, true);
    result->preference_solves += v.profile.groups;
    return ValueAndGradient{v.value, v.gradient};
  };
  // --anneal-tau: the restart runs in stages at τ_k = τ_0 (τ_end/τ_0)^(k/(S−1)), each
  // from the previous stage's θ with its own share of the iterations; its objective is
  // the last stage's (at τ_end), and so is the restarts' comparison.
  const std::vector<double> taus = AnnealingTemperatures(domain, settings);
  auto run_restart = [&](const Eigen::VectorXd& start, std::size_t r) {
    if (taus.empty())
      return MaximizeAdam(f, start, model.lower_bounds(), model.upper_bounds(), settings.adam,
                          Cat(ToString(settings.method), " restart ", r), stop);
    AdamResult merged;
    Eigen::VectorXd theta = start;
    const int stages = static_cast<int>(taus.size());
    int k = 0;
    for (; k < stages; ++k) {
      ObjectiveOptions o = settings.objective;
      o.tau = taus[k];
      objective = domain.MakeObjective(source.fixed, o);
      AdamOptions adam = settings.adam;
      adam.iterations = settings.adam.iterations / stages + (k < settings.adam.iterations % stages ? 1 : 0);
      const AdamResult run =
          MaximizeAdam(f, theta, model.lower_bounds(), model.upper_bounds(), adam,
                       Cat(ToString(settings.method), " restart ", r, " at tau ", taus[k]), stop);
      if (k == 0) {
        merged.start_gradient_norm = run.start_gradient_norm;
        merged.start_value = run.start_value;  // replaced below unless the scoring is skipped
      }
      merged.history.insert(merged.history.end(), run.history.begin(), run.history.end());
      merged.rollbacks += run.rollbacks;
      merged.evaluations += run.evaluations;
      merged.steps += run.steps;
      theta = run.theta;
      merged.theta = run.theta;
      merged.value = run.value;
      if (run.stopped) {  // the stages not reached are skipped
        merged.stopped = true;
        break;
      }
    }
    if (k < stages - 1 && !stop.SkipScoring()) {
      // Stopped before its last stage: scored at τ_end like every other restart.
      ObjectiveOptions o = settings.objective;
      o.tau = taus.back();
      objective = domain.MakeObjective(source.fixed, o);
      const ObjectiveValue v = objective->Evaluate(merged.theta, false);
      result->preference_solves += v.profile.groups;
      merged.value = v.value;
    }
    // "Improved" compares like with like: the start under the last stage's τ.
    if (!stop.SkipScoring()) merged.start_value = objective->Evaluate(ClampToBox(start, model), false).value;
    return merged;
  };
  double best = -std::numeric_limits<double>::infinity();
  result->restart_objectives.clear();
  for (std::size_t r = 0; r < starts.size(); ++r) {
    if (r > 0 && stop.StopRequested()) break;
    if (source.choose) objective.reset();  // each restart chooses at its own start
    restart_evaluations = 0;
    AdamResult run = run_restart(starts[r], r);
    ++result->restarts_run;
    result->steps_run += run.steps;
    if ((aggregated || coarse) &&
        !stop.SkipScoring()) {  // restarts compare on the full rule, not on stale blocks
      const ObjectiveValue full = objective->Evaluate(run.theta, false);
      result->preference_solves += full.profile.groups;
      run.value = full.value;
    }
    result->restart_objectives.push_back(run.value);
    result->rollbacks += run.rollbacks;
    if (run.value > best) {
      best = run.value;
      result->theta = run.theta;
      result->history = run.history;
      result->start_objective = run.start_value;
      result->start_gradient_norm = run.start_gradient_norm;
    }
    if (run.stopped) break;
  }
  if (coarse && result->theta && !stop.StopRequested()) {
    // The multilevel polish: the best restart on the full rule, at a smaller step.
    coarse.reset();
    AdamOptions polish = settings.adam;
    polish.iterations = settings.multilevel.PolishSteps(settings.adam.iterations);
    polish.learning_rate *= settings.multilevel.polish_learning_rate_scale;
    const AdamResult run = MaximizeAdam(f, *result->theta, model.lower_bounds(), model.upper_bounds(), polish,
                                        "rdf multilevel polish", stop);
    result->steps_run += run.steps;
    result->rollbacks += run.rollbacks;
    result->history.insert(result->history.end(), run.history.begin(), run.history.end());
    if (run.value > best) result->theta = run.theta;
  }
  if (stop.SkipScoring()) return;  // objective stays NaN, improved none
  // The final objective under the quadrature chosen at the returned θ.
  if (source.choose) retarget(*result->theta, false);
  const ObjectiveValue final_value = objective->Evaluate(*result->theta, true);
  result->preference_solves += final_value.profile.groups;
  result->objective = final_value.value;
  result->health = final_value.health;
  if (settings.adam.iterations > 0) {
    // "Improved" needs a strictly better objective than the start, by more than rounding:
    // a gradient that is identically zero (Jet code that casts to double) leaves θ where it began.
    const double slack = 1e-12 * std::max(1.0, std::abs(result->start_objective));
    result->improved =
        result->start_gradient_norm > 0.0 && result->objective > result->start_objective + slack;
  }
}

// The RDF terms for λ: on the quadrature of settings.pw, or (--pw-tolerance) on the one
// chosen at the current θ, each choice recorded in `result`.
TermSource RdfSource(const DecisionDomain& decision, const TrainSettings& settings,
                     const Quadrature& quadrature, double lambda, TrainResult* result) {
  TermSource source;
  if (!settings.pw_tolerance) {
    source.fixed = MakeTerms(ObjectiveKind::kRdf, settings.w_train, quadrature, lambda);
    return source;
  }
  source.every = settings.pw_reestimate_every;
  // The gradient's error is judged against its size at the first choice of the run (a
  // restart's start), not only against its current size, which vanishes at the optimum.
  auto scale = std::make_shared<double>(0.0);
  // The error estimate runs the tabular pipeline; Train refuses --pw-tolerance elsewhere.
  const Domain& domain = *decision.tabular();
  source.choose = [&domain, &settings, lambda, result, scale](const Eigen::VectorXd& theta, bool first) {
    if (first) *scale = 0.0;
    QuadratureChoice choice = ChooseQuadrature(domain, settings.pw, *settings.pw_tolerance, settings.w_train,
                                               theta, settings.objective, *scale);
    if (first) *scale = choice.gradient_norm;
    const Quadrature q = MakeQuadrature(choice.pw, &settings.w_train);
    result->training_quadrature = std::move(choice);
    ++result->quadrature_choices;
    return MakeTerms(ObjectiveKind::kRdf, settings.w_train, q, lambda);
  };
  return source;
}

std::vector<Eigen::VectorXd> RestartPoints(const DecisionDomain& model, const TrainSettings& settings) {
  std::vector<Eigen::VectorXd> starts;
  for (int r = 0; r < settings.restarts; ++r) starts.push_back(RestartPoint(model, settings.seed, r));
  return starts;
}

double SoftReturn(const DecisionDomain& domain, const Eigen::VectorXd& theta, const Preference& w,
                  const ObjectiveOptions& o) {
  return domain.MakeObjective(DfTerms(w), o)->Evaluate(theta, false).value;
}

// The constrained form (paper Eq 6): maximise Σ c_w J_w subject to
// J_wt(θ_DF) − J_wt(θ) ≤ δ, by dual ascent on λ. Each dual step re-optimises θ for the
// current λ (from the previous θ) and moves λ multiplicatively by the constraint's
// violation; the best feasible iterate is returned.
// A stop request ends the phase it lands in at its next step and skips the dual steps
// not yet started (during the DF phase: all of them, θ = θ_DF).
void TrainConstrained(const DecisionDomain& domain, const TrainSettings& settings,
                      const Quadrature& quadrature, const StopToken& stop, TrainResult* result) {
  TrainSettings df = settings;
  df.method = Method::kDf;
  TrainResult df_result;
  df_result.objective = std::numeric_limits<double>::quiet_NaN();
  OptimiseTerms(domain,
                TermSource{MakeTerms(ObjectiveKind::kDf, settings.w_train, quadrature, 0.0), nullptr, 0}, df,
                RestartPoints(domain, settings), stop, &df_result);
  result->preference_solves += df_result.preference_solves;
  result->steps_run += df_result.steps_run;
  result->restarts_run = df_result.restarts_run;
  // Whether anything was learned is judged on the DF phase: it is the run from the starts.
  result->improved = df_result.improved;
  result->start_objective = df_result.start_objective;
  result->start_gradient_norm = df_result.start_gradient_norm;
  const double J_df = df_result.objective;
  const double delta = *settings.delta;
  const double scale = std::max({delta, 1e-3 * std::abs(J_df), 1e-9});
  double lambda = std::max(settings.lambda, 1e-3);
  Eigen::VectorXd theta = *df_result.theta;
  ConstrainedSolution& c = result->constrained;
  c.J_df = J_df;
  c.delta = delta;
  double best_robust = -std::numeric_limits<double>::infinity();
  for (int step = 0; step < settings.dual_steps && !stop.StopRequested(); ++step) {
    TrainResult inner;
    OptimiseTerms(domain, RdfSource(domain, settings, quadrature, lambda, result), settings, {theta}, stop,
                  &inner);
    result->preference_solves += inner.preference_solves;
    result->steps_run += inner.steps_run;
    if (stop.SkipScoring()) break;  // its gap would be a scoring solve
    theta = *inner.theta;
    const double gap = J_df - SoftReturn(domain, theta, settings.w_train, settings.objective);
    const double robust = inner.objective - lambda * (J_df - gap);
    c.lambdas.push_back(lambda);
    c.gaps.push_back(gap);
    result->rollbacks += inner.rollbacks;
    if (gap <= delta && robust > best_robust) {
      best_robust = robust;
      result->theta = theta;
      result->objective = inner.objective;
      result->health = inner.health;
      result->history = inner.history;
      c.lambda = lambda;
      c.achieved_gap = gap;
      c.feasible = true;
    }
    lambda *= std::exp(std::clamp((gap - delta) / scale, -1.0, 1.0));
  }
  if (!c.feasible) {  // DF itself satisfies the constraint (gap 0): fall back to it, and say so
    result->theta = df_result.theta;
    result->objective = df_result.objective;
    result->health = df_result.health;
    c.lambda = std::numeric_limits<double>::infinity();
    c.achieved_gap = 0.0;
  }
}

// The RDF objective at the returned θ on the full rule of settings.pw: the training
// objective itself unless --pw-tolerance trained on another quadrature (then one more
// evaluation); none when the constrained form fell back to θ_DF.
std::optional<double> ObjectiveOnFullRule(const DecisionDomain& domain, const TrainSettings& settings,
                                          const Quadrature& quadrature, const TrainResult& result) {
  const double lambda = settings.delta ? result.constrained.lambda : settings.lambda;
  if (!std::isfinite(lambda)) return std::nullopt;
  if (!settings.pw_tolerance) return result.objective;
  return domain
      .MakeObjective(MakeTerms(ObjectiveKind::kRdf, settings.w_train, quadrature, lambda), settings.objective)
      ->Evaluate(*result.theta, false)
      .value;
}

// The returns of the trained θ (and RDF's objective on the full rule); false, leaving the
// rest undone, when a second stop request asks to skip the scoring. Each step is one
// deployed evaluation over the quadrature: the request is seen between them.
bool Score(const DecisionDomain& domain, const TrainSettings& settings, const Quadrature& quadrature,
           const StopToken& stop, TrainResult* result) {
  if (stop.SkipScoring()) return false;
  if (settings.method == Method::kRdf)
    result->objective_full_rule = ObjectiveOnFullRule(domain, settings, quadrature, *result);
  if (stop.SkipScoring()) return false;
  result->J_train = domain.DeployedReturn(result->theta, settings.w_train, settings.evaluation);
  if (stop.SkipScoring()) return false;
  result->test = EvaluateDeployed(domain, result->theta, quadrature, settings.evaluation);
  if (stop.SkipScoring()) return false;
  EvaluationOptions other = settings.evaluation;
  other.policy = other.policy == PolicyKind::kGreedy ? PolicyKind::kSoft : PolicyKind::kGreedy;
  result->J_train_other_policy = domain.DeployedReturn(result->theta, settings.w_train, other);
  if (stop.SkipScoring()) return false;
  result->test_other_policy = EvaluateDeployed(domain, result->theta, quadrature, other);
  return true;
}

// A result whose scoring was skipped: no number that was not computed for this θ.
void Unscored(TrainResult* result) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result->objective = result->J_train = result->J_train_other_policy = nan;
  result->test = result->test_other_policy = DeployedEvaluation{};
  result->test.J_avg = result->test_other_policy.J_avg = nan;
  result->objective_full_rule.reset();
  result->health = GradientHealth{};
  result->improved.reset();
}

}  // namespace

TrainSettings DefaultSettings(const Domain& domain, Method method) {
  return DefaultSettings(*ViewDecisionDomain(domain), method);
}

TrainSettings DefaultSettings(const DecisionDomain& domain, Method method) {
  const DomainDefaults d = domain.defaults();
  TrainSettings s;
  s.method = method;
  s.w_train = ParsePreference(d.w_train, domain.num_bases(), "domain default w_train");
  s.pw = {d.pw, d.pw_points, QuadratureRule::kTrapezoid, domain.num_bases()};
  s.lambda = d.lambda;
  s.restarts = d.restarts;
  s.adam.iterations = d.iterations;
  s.adam.learning_rate = d.learning_rate;
  return s;
}

std::string TrainingWarning(const TrainSettings& settings, const TrainResult& result) {
  if (!result.improved || *result.improved || result.interrupted) return "";
  return Cat("warning: ", ToString(settings.method), " did not improve on its start (training objective ",
             result.start_objective, " -> ", result.objective, ", gradient max-norm at the start ",
             result.start_gradient_norm, ")",
             result.start_gradient_norm == 0.0
                 ? "; a gradient of exactly 0 usually means the model's Jet code casts to double "
                   "(docs/writing-a-domain.md)"
                 : "; try another --learning-rate or more --iterations");
}

std::string InterruptionSummary(const TrainSettings& settings, const TrainResult& result) {
  const std::string kept = result.scored ? "scored as usual" : "not scored (a second signal)";
  if (settings.method == Method::kMle || settings.method == Method::kTrue)
    return Cat("after training (", ToString(settings.method), " has no steps to stop between); ", kept);
  const int dual_steps = settings.delta ? settings.dual_steps : 0;
  const long long planned = static_cast<long long>(settings.restarts + dual_steps) * settings.adam.iterations;
  return Cat("after ", result.steps_run, " of ", planned, " Adam steps (", result.restarts_run, " of ",
             settings.restarts, " restarts",
             settings.delta ? Cat(", ", result.constrained.lambdas.size(), " of ", dual_steps, " dual steps")
                            : std::string(),
             "); kept the best theta so far, ", kept);
}

TrainResult Train(const Domain& domain, const TrainSettings& settings, const StopToken& stop) {
  return Train(*ViewDecisionDomain(domain), settings, stop);
}

TrainResult Train(const DecisionDomain& domain, const TrainSettings& settings, const StopToken& stop) {
  settings.Validate();
  domain.CheckApplicable(settings.objective);
  if (settings.method == Method::kTrue && !domain.has_true_model())
    throw InputError(Cat("--method true: not applicable to this ", ToString(domain.family()),
                         " domain: its truth is a nonlinear simulator, which the linear planner "
                         "cannot plan in"));
  CheckSettingsApplyToFamily(domain, settings);
  const auto start = std::chrono::steady_clock::now();
  const Quadrature quadrature = MakeQuadrature(settings.pw, &settings.w_train);
  TrainResult result;
  result.objective = std::numeric_limits<double>::quiet_NaN();
  const DecisionDomain& model = domain;
  switch (settings.method) {
    case Method::kTrue:
      break;
    case Method::kMle:
      result.theta = domain.FitMle(settings.seed);
      model.CheckTheta(*result.theta, "MLE fit");
      break;
    case Method::kDf:
      OptimiseTerms(domain,
                    TermSource{MakeTerms(ObjectiveKind::kDf, settings.w_train, quadrature, 0.0), nullptr, 0},
                    settings, RestartPoints(model, settings), stop, &result);
      break;
    case Method::kRdf:
      if (settings.delta)
        TrainConstrained(domain, settings, quadrature, stop, &result);
      else
        OptimiseTerms(domain, RdfSource(domain, settings, quadrature, settings.lambda, &result), settings,
                      RestartPoints(model, settings), stop, &result);
      break;
  }
  result.scored = Score(domain, settings, quadrature, stop, &result);
  if (!result.scored) Unscored(&result);
  result.interrupted = stop.StopRequested();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rdfl
