#pragma once
// The four methods compared in the paper: MLE, DF, RDF and True (plan with the true
// dynamics), trained and then evaluated by their deployed returns.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/adam.h"
#include "core/domain.h"
#include "core/pw_spec.h"
#include "core/stop_token.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/deployment.h"
#include "experiments/method/objective.h"
#include "experiments/method/pw_schedule.h"
#include "experiments/method/quadrature_error.h"

namespace rdfl {

enum class Method { kMle, kDf, kRdf, kTrue };
// "mle" | "df" | "rdf" | "true"; InputError naming `flag` and the accepted names otherwise.
Method ParseMethod(const std::string& text, const std::string& flag = "--method");
std::string ToString(Method method);

struct TrainSettings {
  Method method = Method::kRdf;
  Preference w_train;
  PwOptions pw;
  double lambda = 1.0;
  std::uint64_t seed = 0;
  // Restart 0 starts at SeededStart (the default θ jittered by ±5% of the box, from the seed),
  // the others uniformly in the bounds.
  int restarts = 4;
  AdamOptions adam;
  ObjectiveOptions objective;
  EvaluationOptions evaluation;
  // The constrained form (paper Eq 6) instead of a fixed λ: maximise the P(w) term
  // subject to J_wt(θ_DF) − J_wt(θ) ≤ delta, by `dual_steps` steps of dual ascent on λ
  // (starting from `lambda`). RDF only.
  std::optional<double> delta;
  int dual_steps = 6;
  // RDF: instead of pw.points, train on the fewest points per interval whose estimated
  // relative error of the P(w) term and its gradient is ≤ pw_tolerance (experiments/
  // quadrature_error.h), chosen at each restart's start and again every
  // pw_reestimate_every gradient evaluations (and once at θ_DF under delta). The reported
  // test returns stay on pw's own grid, so results remain comparable. With pw.rule
  // adaptive (which RDF needs this for) the choice is of pieces, not points.
  std::optional<double> pw_tolerance;
  int pw_reestimate_every = 20;
  // DF/RDF: train through a τ schedule that ends at anneal_tau (towards the greedy limit
  // the headline returns deploy): anneal_stages stages at geometrically spaced τ from the
  // objective's τ, the Adam iterations split evenly; the objective reported (and compared
  // across restarts) is the last stage's. Deployed soft returns stay at the objective's τ.
  std::optional<double> anneal_tau;
  int anneal_stages = 4;
  // RDF: how Adam's steps integrate P(w) (experiments/method/pw_schedule.h); the restarts
  // and the returned θ are scored on the full rule whatever the schedule.
  PwSchedule pw_schedule = PwSchedule::kFull;
  AggregatedOptions aggregated;
  MultilevelOptions multilevel;
  void Validate() const;
};

struct ConstrainedSolution {
  double delta = 0.0;
  double J_df = 0.0;          // the DF solution's training objective (soft policy)
  double lambda = 0.0;        // λ of the returned θ (inf: no RDF iterate was feasible, θ = θ_DF)
  double achieved_gap = 0.0;  // J_df − J_wt(θ), soft policy
  bool feasible = false;
  std::vector<double> lambdas, gaps;  // the dual ascent's path
};

struct TrainResult {
  std::optional<Eigen::VectorXd> theta;  // none for True
  double objective = 0.0;                // the training objective at theta (soft policy), NaN for MLE/True
  double J_train = 0.0;                  // deployed return at w_train (settings.evaluation.policy)
  DeployedEvaluation test;               // deployed returns over P(w)'s quadrature, J_avg
  // The same returns under the other deployed policy (soft when the headline is greedy,
  // and vice versa): training optimises the soft policy's return, reports often use the
  // greedy one, and a user must see both (docs/cli.md, "Conventions").
  double J_train_other_policy = 0.0;
  DeployedEvaluation test_other_policy;
  std::vector<double> restart_objectives;
  std::vector<double> history;  // objective per Adam iteration of the best restart
  GradientHealth health;        // of the final gradient evaluation
  // Did the optimiser learn anything (DF and RDF with iterations > 0; none otherwise)?
  // start_objective and start_gradient_norm are those of the restart that gave θ.
  std::optional<bool> improved;
  double start_objective = 0.0;
  double start_gradient_norm = 0.0;
  int rollbacks = 0;
  double seconds = 0.0;
  ConstrainedSolution constrained;  // filled when settings.delta is set
  // With pw_tolerance: the last choice (at the returned θ's run) and how many were made.
  std::optional<QuadratureChoice> training_quadrature;
  int quadrature_choices = 0;
  // Preferences solved by the training objectives (every gradient evaluation, restart
  // scoring and final evaluation; not the deployed evaluation, nor --pw-tolerance's error
  // estimates, which training_quadrature counts).
  long long preference_solves = 0;
  // RDF: the objective at θ on the full rule of settings.pw (at the returned θ's λ); none
  // for the other methods and for an infeasible constrained run (θ = θ_DF).
  std::optional<double> objective_full_rule;
  // A stop request (StopToken: Ctrl-C) was seen during this call. Training then ended at
  // the next boundary (Adam step, restart, dual step): theta is the best iterate of the
  // steps taken, scored as usual, unless `scored` is false (a second request: the returns,
  // objectives and health are then NaN / empty). A request seen only during the scoring
  // leaves the training whole (steps_run and restarts_run say how much ran).
  bool interrupted = false;
  bool scored = true;
  int steps_run = 0;     // Adam steps taken, over every restart, stage and dual step
  int restarts_run = 0;  // restarts started (of the DF phase under delta)
};

// The one training code path, for every planner family (experiments/method/decision_domain.h);
// the Domain overload views a tabular domain. `stop` is polled between Adam steps and
// between restarts (core/stop_token.h; MLE's fit and the scoring run to their end).
TrainResult Train(const DecisionDomain& domain, const TrainSettings& settings,
                  const StopToken& stop = StopToken());
TrainResult Train(const Domain& domain, const TrainSettings& settings, const StopToken& stop = StopToken());

// One line for stderr when training learned nothing (result.improved is false), naming the
// method and what to check; empty otherwise (and for an interrupted run, which may simply
// not have taken a step).
std::string TrainingWarning(const TrainSettings& settings, const TrainResult& result);

// What an interrupted run kept, for the one line a command prints: "after 37 of 400 Adam
// steps (1 of 4 restarts); kept the best theta so far, scored as usual".
std::string InterruptionSummary(const TrainSettings& settings, const TrainResult& result);

// Settings from the domain's defaults (w_train, P(w), λ, Adam, restarts) and the engine's.
TrainSettings DefaultSettings(const DecisionDomain& domain, Method method);
TrainSettings DefaultSettings(const Domain& domain, Method method);

}  // namespace rdfl
