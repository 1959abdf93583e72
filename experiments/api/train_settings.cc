#include "experiments/api/train_settings.h"

#include "core/error.h"
#include "core/parse.h"
#include "experiments/io/version.h"
#include "experiments/method/method_settings.h"
#include "experiments/method/regret_json.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

void TrainFlags::Add(po::options_description& desc, bool pw_repeatable) {
  solver.Add(desc);
  pw.Add(desc, "P(w) of the test-time preferences (default: the domain's); grammar in docs/cli.md",
         pw_repeatable);
  desc.add_options()("w-train", po::value(&w_train), "training preference w (default: the domain's)")(
      "lambda", po::value(&lambda),
      Cat("RDF weight λ in [0, ", kMaxLambda,
          "] of the training return (paper Eq 7); compare and sweep take a list (compare keeps the λ with "
          "the best "
          "J(avg))")
          .c_str())("delta", po::value(&delta),
                    "RDF in constrained form (paper Eq 6): allowed loss δ of J(w_train) against DF; λ is "
                    "then found by dual ascent starting from --lambda")(
      "dual-steps", po::value(&dual_steps)->default_value(dual_steps), "dual-ascent steps on λ for --delta")(
      "pw-tolerance", po::value(&pw_tolerance),
      "RDF: train on the fewest --pw-rule points per interval (adaptive: pieces, bisected where the error "
      "is largest) whose estimated relative error of the P(w) term "
      "and its gradient is <= this, in (0, 1) (re-chosen every --pw-reestimate-every evaluations; "
      "docs/performance.md)")("pw-reestimate-every",
                              po::value(&pw_reestimate_every)->default_value(pw_reestimate_every),
                              "gradient evaluations between two choices of --pw-tolerance's points")(
      "pw-schedule", po::value(&pw_schedule)->default_value(pw_schedule),
      "RDF: how Adam's steps integrate P(w): full (every node every step) | aggregated (one block of "
      "nodes refreshed per step, the others' last gradients kept; the start and last 10% of steps on the "
      "full rule); restarts and the result are scored on the full rule (docs/cli.md)")(
      "anneal-tau", po::value(&anneal_tau),
      "DF/RDF: train through --anneal-stages temperatures from --tau down (geometrically) to this one, in "
      "[0.001, 1000], towards the greedy policy the reported returns deploy")(
      "anneal-stages", po::value(&anneal_stages)->default_value(anneal_stages),
      "stages of --anneal-tau, in [2, 1000]; the iterations are split evenly")(
      "restarts", po::value(&restarts), "optimiser restarts (default: the domain's)")(
      "iterations", po::value(&iterations), "Adam iterations per restart (default: the domain's)")(
      "learning-rate", po::value(&learning_rate),
      Cat("Adam step size in θ units, in (0, ", kMaxLearningRate, "] (default: the domain's)").c_str())(
      "grad-mode", po::value(&grad_mode)->default_value(grad_mode), "gradient: ift | unroll | fd")(
      "policy", po::value(&policy)->default_value(policy),
      "deployed policy for reported returns: greedy | soft");
}

TrainSettings TrainFlags::Resolve(const Domain& domain, Method method) const {
  return Resolve(*ViewDecisionDomain(domain), method);
}

TrainSettings TrainFlags::Resolve(const DecisionDomain& domain, Method method) const {
  const DomainDefaults d = domain.defaults();
  const int K = domain.num_bases();
  TrainSettings s;
  s.method = method;
  s.w_train = ParsePreference(w_train.empty() ? d.w_train : w_train, K, "--w-train");
  s.pw = pw.Resolve(d, K, &s.w_train);
  if (lambda.find(',') != std::string::npos)
    throw InputError(Cat("--lambda: this command takes one λ (got ", Quoted(lambda),
                         "); `rdfl compare` and `rdfl sweep` take a list"));
  s.lambda = lambda.empty() ? d.lambda : ParseLambda(lambda, "--lambda");
  s.seed = solver.Seed();
  if (!delta.empty()) s.delta = ParseDouble(delta, "--delta");
  s.dual_steps = ParsePositiveInt(dual_steps, "--dual-steps", 1, 1000);
  if (!pw_tolerance.empty()) s.pw_tolerance = ParseDouble(pw_tolerance, "--pw-tolerance");
  s.pw_reestimate_every = ParsePositiveInt(pw_reestimate_every, "--pw-reestimate-every", 1, 1000000);
  if (!anneal_tau.empty()) s.anneal_tau = ParseDouble(anneal_tau, "--anneal-tau");
  s.anneal_stages = ParsePositiveInt(anneal_stages, "--anneal-stages", 2, 1000);
  s.pw_schedule = ParsePwSchedule(pw_schedule);
  s.restarts = restarts.empty() ? d.restarts : ParsePositiveInt(restarts, "--restarts", 1, 10000);
  s.adam.iterations =
      iterations.empty() ? d.iterations : ParsePositiveInt(iterations, "--iterations", 0, 1000000);
  s.adam.learning_rate =
      learning_rate.empty() ? d.learning_rate : ParseDouble(learning_rate, "--learning-rate");
  if (!(s.adam.learning_rate > 0.0 && s.adam.learning_rate <= kMaxLearningRate))
    throw InputError(
        Cat("--learning-rate: must be in (0, ", kMaxLearningRate, "] (got ", Quoted(learning_rate), ")"));
  s.objective = solver.Objective(grad_mode);
  s.evaluation.policy = ParsePolicyKind(policy);
  s.evaluation.tau = s.objective.tau;
  s.evaluation.planner = s.objective.planner;
  s.Validate();
  domain.CheckApplicable(s.objective);
  CheckSettingsApplyToFamily(domain, s);
  return s;
}

nlohmann::json TrainResultJson(const Domain& domain, const std::string& domain_name,
                               const std::vector<std::string>& domain_options, const TrainSettings& s,
                               const TrainResult& r) {
  return TrainResultJson(*ViewDecisionDomain(domain), domain_name, domain_options, s, r);
}

nlohmann::json TrainResultJson(const DecisionDomain& domain, const std::string& domain_name,
                               const std::vector<std::string>& domain_options, const TrainSettings& s,
                               const TrainResult& r) {
  nlohmann::json j;
  Stamp(j);
  j["domain"] = domain_name;
  j["domain_options"] = domain_options;
  j["basis_names"] = domain.basis_names();
  j["method"] = ToString(s.method);
  j["theta"] = r.theta ? ToJson(*r.theta) : nlohmann::json(nullptr);
  j["param_names"] = domain.param_names();
  j["objective"] = std::isfinite(r.objective) ? nlohmann::json(r.objective) : nlohmann::json(nullptr);
  j["J_train"] = r.J_train;
  j["J_avg"] = r.test.J_avg;
  j["per_w"] = ToJson(r.test)["per_w"];
  j["deployed"] = DeployedByPolicyJson(s, r);
  // Regret is scoring too: a run whose scoring was skipped (a second Ctrl-C) has none.
  if (r.scored)
    if (auto regret = RegretJson(domain, r.theta, s.pw, s.w_train, s.evaluation)) j["regret"] = *regret;
  j["restart_objectives"] = r.restart_objectives;
  j["history"] = r.history;
  j["health"] = ToJson(r.health);
  j["improved"] = r.improved ? nlohmann::json(*r.improved) : nlohmann::json(nullptr);
  j["start_objective"] = r.improved ? nlohmann::json(r.start_objective) : nlohmann::json(nullptr);
  j["start_gradient_norm"] = r.improved ? nlohmann::json(r.start_gradient_norm) : nlohmann::json(nullptr);
  j["rollbacks"] = r.rollbacks;
  j["seconds"] = r.seconds;
  j["pw_schedule"] = ToString(s.pw_schedule);
  j["preference_solves"] = r.preference_solves;
  j["objective_full_rule"] = r.objective_full_rule && std::isfinite(*r.objective_full_rule)
                                 ? nlohmann::json(*r.objective_full_rule)
                                 : nlohmann::json(nullptr);
  const double tau = s.objective.tau > 0 ? s.objective.tau : domain.default_tau();
  j["settings"] = {{"w_train", PreferenceJson(s.w_train)},
                   {"pw", s.pw.spec},
                   {"pw_points", s.pw.points},
                   {"pw_rule", ToString(s.pw.rule)},
                   {"lambda", s.method == Method::kRdf ? nlohmann::json(s.lambda) : nlohmann::json(nullptr)},
                   {"seed", std::to_string(s.seed)},  // a string: 64-bit seeds exceed a double's 2^53
                   {"restarts", s.restarts},
                   {"iterations", s.adam.iterations},
                   {"learning_rate", s.adam.learning_rate},
                   {"grad_mode", ToString(s.objective.grad_mode)},
                   {"tau", tau},
                   {"gamma", domain.gamma()},
                   {"family", ToString(domain.family())},
                   {"planner", ToString(s.objective.planner.method)},
                   {"lu", ToString(s.objective.planner.lu)},
                   {"tolerance", s.objective.planner.tolerance},
                   {"threads", s.objective.threads},
                   {"policy", ToString(s.evaluation.policy)}};
  if (s.anneal_tau) {
    j["settings"]["anneal_tau"] = *s.anneal_tau;
    j["settings"]["anneal_stages"] = s.anneal_stages;
  }
  if (s.pw_tolerance) {
    j["settings"]["pw_tolerance"] = *s.pw_tolerance;
    j["settings"]["pw_reestimate_every"] = s.pw_reestimate_every;
    if (r.training_quadrature) {
      const QuadratureChoice& q = *r.training_quadrature;
      j["training_quadrature"] = {{"rule", ToString(q.pw.rule)},
                                  {"points", q.pw.points},
                                  {"nodes", q.nodes},
                                  {"estimated_rel_error_value", q.estimate.value},
                                  {"estimated_rel_error_gradient", q.estimate.gradient},
                                  {"ladder", q.ladder},
                                  {"solves", q.solves},
                                  {"seconds", q.seconds},
                                  {"choices", r.quadrature_choices}};
      if (q.pw.rule == QuadratureRule::kAdaptive) j["training_quadrature"]["pieces"] = q.pw.pieces;
    }
  }
  if (s.delta) {
    const auto& c = r.constrained;
    j["settings"]["delta"] = *s.delta;
    j["settings"]["dual_steps"] = s.dual_steps;
    j["constrained"] = {
        {"feasible", c.feasible},
        {"lambda", std::isfinite(c.lambda) ? nlohmann::json(c.lambda) : nlohmann::json("inf")},
        {"achieved_gap", c.achieved_gap},
        {"J_df", c.J_df},
        {"lambda_path", c.lambdas},
        {"gap_path", c.gaps}};
  }
  // A stop request (Ctrl-C, core/stop_token.h): how far training got; a run whose scoring
  // was skipped has no return, objective or health to report.
  j["interrupted"] = r.interrupted;
  j["scored"] = r.scored;
  j["steps_run"] = r.steps_run;
  j["restarts_run"] = r.restarts_run;
  if (!r.scored)
    for (const char* key : {"objective", "J_train", "J_avg", "per_w", "deployed", "health", "regret"})
      j[key] = nullptr;
  return j;
}

}  // namespace rdfl::cli
