// The cooperative stop of training (core/stop_token.h): a request seen before step k + 1
// leaves exactly k steps, the best iterate of those is kept and scored as usual (or not
// scored after a second request), and the result says how far it got.
#include <doctest/doctest.h>

#include <cmath>

#include "core/adam.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/api/train_settings.h"
#include "experiments/io/json_io.h"
#include "experiments/method/objective.h"
#include "experiments/method/training.h"

using namespace rdfl;

namespace {

// Asks to stop (at `level`) from its (k + 1)-th poll on; Adam polls once before each step,
// Train once more before each restart after the first.
StopToken StopAtPoll(int k, StopToken::Level level, int* polls) {
  return StopToken([k, level, polls] { return ++*polls > k ? level : StopToken::kRun; });
}

TrainSettings Quick(Method m, int restarts, int iterations) {
  TrainSettings s;
  s.method = m;
  s.w_train = PreferenceFromScalar(0.7);
  s.pw = {"uniform:0.3:1", 3, QuadratureRule::kTrapezoid};
  s.restarts = restarts;
  s.adam.iterations = iterations;
  s.seed = 11;
  return s;
}

void CheckFinite(const Eigen::VectorXd& theta) {
  CHECK(theta.size() > 0);
  CHECK(theta.allFinite());
}

}  // namespace

TEST_CASE("adam: a stop request before step k+1 leaves exactly k steps and the best of them") {
  // A concave objective with a ridge, from several starts: Adam's path differs per start.
  auto f = [](const Eigen::VectorXd& x) {
    const double a = x[0] - 0.3, b = x[1] + 0.2 * x[0] * x[0];
    return ValueAndGradient{-a * a - 4 * b * b,
                            (Eigen::VectorXd(2) << -2 * a - 16 * b * 0.2 * x[0], -8 * b).finished()};
  };
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -2), hi = Eigen::VectorXd::Constant(2, 2);
  AdamOptions o;
  o.iterations = 30;
  o.learning_rate = 0.1;
  for (const Eigen::Vector2d& start : {Eigen::Vector2d(1.5, -1.0), Eigen::Vector2d(-1.9, 1.7)})
    for (int k : {0, 1, 2, 7, 29, 30}) {
      CAPTURE(k);
      int polls = 0;
      const AdamResult r = MaximizeAdam(f, start, lo, hi, o, "test", StopAtPoll(k, StopToken::kStop, &polls));
      CHECK(r.steps == k);
      CHECK(r.history.size() == static_cast<std::size_t>(k + 1));
      CHECK(r.stopped == (k < o.iterations));
      CHECK(polls == std::min(k + 1, o.iterations));
      // The same as a run planned with k iterations: nothing of the unfinished plan leaks in.
      AdamOptions shorter = o;
      shorter.iterations = k;
      const AdamResult planned = MaximizeAdam(f, start, lo, hi, shorter, "test");
      CHECK(r.theta == planned.theta);
      CHECK(r.value == planned.value);
      CHECK(r.value == *std::max_element(r.history.begin(), r.history.end()));
    }
}

TEST_CASE("train: stopped after step k of restart 0, it keeps those k steps' best theta, scored as usual") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  for (Method m : {Method::kDf, Method::kRdf})
    for (int k : {0, 3, 8}) {
      CAPTURE(ToString(m));
      CAPTURE(k);
      int polls = 0;
      const TrainResult r = Train(*d, Quick(m, 3, 9), StopAtPoll(k, StopToken::kStop, &polls));
      CHECK(r.interrupted);
      CHECK(r.scored);
      CHECK(r.steps_run == k);
      CHECK(r.restarts_run == 1);
      CHECK(r.restart_objectives.size() == 1);
      CheckFinite(*r.theta);
      // Equal to a run planned as one restart of k steps, scored the same way.
      const TrainResult planned = Train(*d, Quick(m, 1, k));
      CHECK(!planned.interrupted);
      CHECK(planned.steps_run == k);
      CHECK(*r.theta == *planned.theta);
      CHECK(r.objective == doctest::Approx(planned.objective).epsilon(1e-12));
      CHECK(r.J_train == doctest::Approx(planned.J_train).epsilon(1e-12));
      CHECK(r.test.J_avg == doctest::Approx(planned.test.J_avg).epsilon(1e-12));
      REQUIRE(r.objective_full_rule.has_value() == (m == Method::kRdf));
      CHECK(TrainingWarning(Quick(m, 3, 9), r).empty());  // no "did not improve" for a stopped run
    }
}

TEST_CASE("train: a stop between restarts or inside a later one counts the steps of every restart run") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  const int iterations = 6;
  // Polls: restart 0's steps 1..6, the boundary before restart 1, restart 1's steps.
  struct Case {
    int k, restarts_run, steps_run;
  };
  for (const Case c : {Case{iterations, 1, iterations}, Case{iterations + 1 + 4, 2, iterations + 4}}) {
    CAPTURE(c.k);
    int polls = 0;
    const TrainResult r =
        Train(*d, Quick(Method::kDf, 3, iterations), StopAtPoll(c.k, StopToken::kStop, &polls));
    CHECK(r.interrupted);
    CHECK(r.restarts_run == c.restarts_run);
    CHECK(r.steps_run == c.steps_run);
    CHECK(r.restart_objectives.size() == static_cast<std::size_t>(c.restarts_run));
    // The best restart's objective is the returned one.
    CHECK(r.objective ==
          doctest::Approx(*std::max_element(r.restart_objectives.begin(), r.restart_objectives.end())));
    CheckFinite(*r.theta);
  }
  // Without a request every step runs and nothing says interrupted.
  const TrainResult whole = Train(*d, Quick(Method::kDf, 3, iterations));
  CHECK(!whole.interrupted);
  CHECK(whole.steps_run == 3 * iterations);
  CHECK(whole.restarts_run == 3);
}

TEST_CASE("train: a second stop request skips the scoring, and the JSON says so without a number") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  int polls = 0;
  const TrainSettings s = Quick(Method::kRdf, 2, 9);
  const TrainResult r = Train(*d, s, StopAtPoll(4, StopToken::kStopUnscored, &polls));
  CHECK(r.interrupted);
  CHECK(!r.scored);
  CHECK(r.steps_run == 4);
  CheckFinite(*r.theta);
  CHECK(std::isnan(r.J_train));
  CHECK(std::isnan(r.objective));
  CHECK(!r.objective_full_rule);
  const nlohmann::json j = cli::TrainResultJson(*d, "slippery-ring", {}, s, r);
  CHECK(j["interrupted"] == true);
  CHECK(j["scored"] == false);
  CHECK(j["steps_run"] == 4);
  CHECK(j["restarts_run"] == 1);
  CHECK(j["J_train"].is_null());
  CHECK(j["J_avg"].is_null());
  CHECK(j["deployed"].is_null());
  CHECK(j["theta"].size() == static_cast<std::size_t>(r.theta->size()));
  CHECK_NOTHROW(RequireFinite(j, "train"));  // no NaN leaves rdfl, even unscored
}

TEST_CASE("train: a stop in the constrained form's DF phase skips the dual steps, θ is DF's so far") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  TrainSettings s = Quick(Method::kRdf, 2, 8);
  s.delta = 0.01;
  s.dual_steps = 3;
  int polls = 0;
  const TrainResult r = Train(*d, s, StopAtPoll(5, StopToken::kStop, &polls));
  CHECK(r.interrupted);
  CHECK(r.scored);
  CHECK(r.steps_run == 5);
  CHECK(r.restarts_run == 1);
  CHECK(r.constrained.lambdas.empty());
  CheckFinite(*r.theta);
  CHECK(std::isfinite(r.J_train));
  CHECK(
      InterruptionSummary(s, r) ==
      "after 5 of 40 Adam steps (1 of 2 restarts, 0 of 3 dual steps); kept the best theta so far, scored as "
      "usual");
}

TEST_CASE("train: stopped in an early --anneal-tau stage, the restart is scored at the final tau") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  TrainSettings s = Quick(Method::kDf, 2, 12);
  s.anneal_tau = 0.02;
  s.anneal_stages = 3;  // 4 steps each
  int polls = 0;
  const TrainResult r = Train(*d, s, StopAtPoll(6, StopToken::kStop, &polls));  // in stage 2
  CHECK(r.steps_run == 6);
  REQUIRE(r.restart_objectives.size() == 1);
  ObjectiveOptions at_end = s.objective;
  at_end.tau = *s.anneal_tau;
  const double J_end = DecisionObjective(*d, DfTerms(s.w_train), at_end).Evaluate(*r.theta, false).value;
  CHECK(r.restart_objectives[0] == doctest::Approx(J_end).epsilon(1e-12));
  CHECK(r.objective == doctest::Approx(J_end).epsilon(1e-12));
}
