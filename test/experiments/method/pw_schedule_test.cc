// --pw-schedule (experiments/method/pw_schedule.h, issue 33): the aggregated gradient is the
// full rule's when every block is refreshed and keeps each block's last gradient otherwise;
// training on it reaches the full schedule's optimum, scores on the full rule, runs with
// restarts and the constrained form, and gives the same bits for any thread count.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/pw_schedule.h"
#include "experiments/method/training.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

std::unique_ptr<DecisionDomain> Make(const std::string& name, std::unique_ptr<Domain>* holder) {
  RegisterBuiltinDomains();
  *holder = DomainRegistry::Global().Create(name);
  return ViewDecisionDomain(**holder);
}

Eigen::VectorXd UniformTheta(const DecisionDomain& d, std::mt19937_64& rng) {
  const Eigen::VectorXd lo = d.lower_bounds(), hi = d.upper_bounds();
  Eigen::VectorXd theta(d.num_params());
  for (int j = 0; j < theta.size(); ++j) theta[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
  return theta;
}

std::vector<PreferenceTerm> Terms(const DecisionDomain& d, int points) {
  const TrainSettings s = DefaultSettings(d, Method::kRdf);
  PwOptions pw = s.pw;
  pw.points = points;
  return RdfTerms(MakeQuadrature(pw, &s.w_train), s.w_train, 1.0);
}

void CheckClose(const ObjectiveValue& a, const ObjectiveValue& b) {
  // The same terms summed in another order, each block solved on its own chain of warm starts
  // (GMRES to 1e-13): equal to well below any tolerance training works at.
  CHECK(std::abs(a.value - b.value) <= 1e-9 * (1.0 + std::abs(b.value)));
  const double scale = 1.0 + b.gradient.cwiseAbs().maxCoeff();
  CHECK((a.gradient - b.gradient).cwiseAbs().maxCoeff() <= 1e-8 * scale);
}

TrainSettings Small(const DecisionDomain& d, PwSchedule schedule, std::uint64_t seed) {
  TrainSettings s = DefaultSettings(d, Method::kRdf);
  s.pw.points = 7;
  s.restarts = 2;
  s.adam.iterations = 40;
  s.seed = seed;
  s.pw_schedule = schedule;
  return s;
}

double FullRuleObjective(const DecisionDomain& d, const TrainSettings& s, const Eigen::VectorXd& theta,
                         double lambda) {
  return d.MakeObjective(RdfTerms(MakeQuadrature(s.pw, &s.w_train), s.w_train, lambda), s.objective)
      ->Evaluate(theta, false)
      .value;
}

// The constrained form (Eq 6, dual ascent) trains with the schedule of `s`: its λ path has
// one entry per dual step, a feasible result is scored on the full rule, and it costs
// fewer preference solves than the same run on the full schedule.
void CheckConstrainedFormRuns(const DecisionDomain& d, const TrainSettings& s) {
  TrainSettings constrained = s;
  constrained.restarts = 2;
  constrained.delta = 0.05;
  constrained.dual_steps = 3;
  const TrainResult c = Train(d, constrained);
  REQUIRE(c.theta);
  CHECK(c.constrained.lambdas.size() == 3);
  if (c.constrained.feasible) {
    REQUIRE(c.objective_full_rule);
    CHECK(*c.objective_full_rule ==
          doctest::Approx(FullRuleObjective(d, s, *c.theta, c.constrained.lambda)).epsilon(1e-12));
  }
  TrainSettings constrained_full = constrained;
  constrained_full.pw_schedule = PwSchedule::kFull;
  CHECK(c.preference_solves < Train(d, constrained_full).preference_solves);
}

// `one` trained on 1 and on 2 threads gives the same bits.
void CheckSameBitsForThreads(const DecisionDomain& d, const TrainSettings& one) {
  TrainSettings two = one;
  two.objective.threads = 2;
  const TrainResult a = Train(d, one), b = Train(d, two);
  CHECK(*a.theta == *b.theta);
  CHECK(a.objective == b.objective);
  CHECK(a.history == b.history);
  CHECK(a.restart_objectives == b.restart_objectives);
  CHECK(a.preference_solves == b.preference_solves);
}

}  // namespace

TEST_CASE("pw-schedule: the aggregated gradient equals the full rule's when every node is refreshed") {
  for (const std::string name : {"slippery-ring", "toy", "cancer"}) {
    INFO(name);
    std::unique_ptr<Domain> holder;
    const auto d = Make(name, &holder);
    const std::vector<PreferenceTerm> terms = Terms(*d, 7);
    auto full = d->MakeObjective(terms, {});
    AggregatedObjective blocked(*d, terms, {}, {2, 0.1});
    AggregatedObjective one_block(*d, terms, {}, {static_cast<int>(terms.size()), 0.1});
    CHECK(blocked.blocks() == 4);  // 7 nodes in blocks of 2; the training term is separate
    CHECK(one_block.blocks() == 1);
    std::mt19937_64 rng(11);
    for (int k = 0; k < 6; ++k) {
      const Eigen::VectorXd theta = UniformTheta(*d, rng);
      const ObjectiveValue reference = full->Evaluate(theta, true);
      CheckClose(blocked.Evaluate(theta, true), reference);
      // One block holding every node: each plain step refreshes every node.
      CheckClose(one_block.Evaluate(theta, false), reference);
    }
  }
}

TEST_CASE("pw-schedule: an aggregated step refreshes one block and keeps the others' last gradients") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  const std::vector<PreferenceTerm> terms = Terms(*d, 7);  // 7 nodes, then the training term
  std::vector<PreferenceTerm> nodes(terms.begin(), terms.end() - 1), train(terms.end() - 1, terms.end());
  REQUIRE(train.front().role == "train");
  auto block_objective = [&](int b) {
    const int lo = 2 * b, hi = std::min<int>(nodes.size(), lo + 2);
    return d->MakeObjective({nodes.begin() + lo, nodes.begin() + hi}, {});
  };
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    AggregatedObjective aggregated(*d, terms, {}, {2, 0.1});
    std::vector<Eigen::VectorXd> thetas;
    for (int k = 0; k < 6; ++k) thetas.push_back(UniformTheta(*d, rng));
    aggregated.Evaluate(thetas[0], true);  // every block at θ0; the turn moves on to block 1
    std::vector<int> at(4, 0);             // the θ index each block was last refreshed at
    ObjectiveValue last;
    for (int k = 1; k < 6; ++k) {
      last = aggregated.Evaluate(thetas[k], false);
      at[k % 4] = k;
    }
    ObjectiveValue expected = d->MakeObjective(train, {})->Evaluate(thetas[5], true);
    for (int b = 0; b < 4; ++b) {
      const ObjectiveValue v = block_objective(b)->Evaluate(thetas[at[b]], true);
      expected.value += v.value;
      expected.gradient += v.gradient;
    }
    CheckClose(last, expected);
    // and it is not the full rule at the last θ: the stale blocks are really kept
    const ObjectiveValue fresh = d->MakeObjective(terms, {})->Evaluate(thetas[5], true);
    CHECK(std::abs(last.value - fresh.value) > 1e-6 * (1.0 + std::abs(fresh.value)));
  }
}

TEST_CASE("pw-schedule: aggregated training reaches the full schedule's full-rule objective over seeds") {
  // A small domain whose training costs milliseconds (the toy's and cancer's runs are in
  // docs/performance.md). Both schedules start at the same θ with the same full-rule
  // objective; the aggregated one must end within 1% of the full schedule's gain over
  // that start (measured on seeds 1..6: within 0.1%, and above it on three of them).
  for (const std::string name : {"slippery-ring"}) {
    INFO(name);
    std::unique_ptr<Domain> holder;
    const auto d = Make(name, &holder);
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      INFO("seed " << seed);
      const TrainResult full = Train(*d, Small(*d, PwSchedule::kFull, seed));
      const TrainResult aggregated = Train(*d, Small(*d, PwSchedule::kAggregated, seed));
      REQUIRE(full.objective_full_rule);
      REQUIRE(aggregated.objective_full_rule);
      CHECK(aggregated.start_objective == doctest::Approx(full.start_objective).epsilon(1e-12));
      const double gain = full.objective - full.start_objective;
      REQUIRE(gain > 0.5);
      CHECK(*aggregated.objective_full_rule >= *full.objective_full_rule - 0.01 * gain);
      CHECK(*aggregated.improved);
      CHECK(aggregated.preference_solves < full.preference_solves);
    }
  }
}

TEST_CASE("pw-schedule: restarts and the result are scored on the full rule, the constrained form runs") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  TrainSettings s = Small(*d, PwSchedule::kAggregated, 3);
  s.restarts = 3;
  const TrainResult r = Train(*d, s);
  REQUIRE(r.restart_objectives.size() == 3);
  const double full_rule = FullRuleObjective(*d, s, *r.theta, s.lambda);
  CHECK(r.objective == doctest::Approx(full_rule).epsilon(1e-12));
  CHECK(*r.objective_full_rule == r.objective);
  // the returned θ is the restart with the best full-rule objective
  CHECK(r.objective ==
        doctest::Approx(*std::max_element(r.restart_objectives.begin(), r.restart_objectives.end()))
            .epsilon(1e-12));

  CheckConstrainedFormRuns(*d, s);
}

TEST_CASE("pw-schedule: aggregated training gives the same bits for 1 and 2 threads") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  const TrainSettings one = Small(*d, PwSchedule::kAggregated, 2);
  CheckSameBitsForThreads(*d, one);
}

TEST_CASE("pw-schedule: bad values are one-line errors naming the flag and the accepted values") {
  for (const std::string command : {"train --domain toy --method rdf", "compare --domain toy --methods rdf",
                                    "sweep --dry-run --domain toy --methods rdf"}) {
    INFO(command);
    const auto r = rdfl::test::RunRdfl(command + " --pw-schedule sometimes");
    rdfl::test::CheckOneLineInputError(
        r, "--pw-schedule: unknown schedule 'sometimes' (accepted: full, aggregated, multilevel)");
  }
  rdfl::test::CheckOneLineInputError(
      rdfl::test::RunRdfl("train --domain toy --method rdf --pw-schedule aggregated --pw-tolerance 0.01"),
      "--pw-schedule aggregated: cannot be combined with --pw-tolerance");
  rdfl::test::CheckOneLineInputError(
      rdfl::test::RunRdfl("train --domain toy --method rdf --pw-schedule aggregated --anneal-tau 0.1"),
      "--pw-schedule aggregated: cannot be combined with --anneal-tau");
  rdfl::test::CheckOneLineInputError(
      rdfl::test::RunRdfl("train --domain toy --method rdf --pw-schedule multilevel --pw-tolerance 0.01"),
      "--pw-schedule multilevel: cannot be combined with --pw-tolerance");
  CHECK(rdfl::test::MessageOf<InputError>([] { ParsePwSchedule("Full"); }).find("--pw-schedule") !=
        std::string::npos);
}

// --pw-schedule multilevel: the coarse rule, training to the full rule's optimum, the full
// rule as its own coarse rule, restarts, the constrained form and thread counts.

TEST_CASE("pw-schedule: the multilevel coarse rule merges contiguous nodes at their weighted centroid") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  const std::vector<PreferenceTerm> terms = Terms(*d, 7);
  REQUIRE(NodeCount(terms) == 7);
  double total = 0.0;
  for (const PreferenceTerm& t : terms) total += t.weight;
  for (int groups : {1, 2, 3, 6}) {
    INFO("groups " << groups);
    const std::vector<PreferenceTerm> coarse = CoarseTerms(terms, groups);
    CHECK(NodeCount(coarse) == groups);
    double coarse_total = 0.0;
    Preference first_moment = Preference::Zero(terms[0].w.size()), coarse_moment = first_moment;
    for (const PreferenceTerm& t : terms) first_moment += t.weight * t.w;
    for (const PreferenceTerm& t : coarse) {
      coarse_total += t.weight;
      coarse_moment += t.weight * t.w;
      CHECK(t.w.minCoeff() >= 0.0);
      CHECK(std::abs(t.w.sum() - 1.0) < 1e-12);
    }
    // The same mass and the same mean preference: the coarse rule integrates J_w exactly
    // where J_w is linear in w.
    CHECK(coarse_total == doctest::Approx(total).epsilon(1e-14));
    CHECK((coarse_moment - first_moment).cwiseAbs().maxCoeff() < 1e-13);
    // Group g is the centroid of the nodes [7g/G, 7(g+1)/G) in order.
    std::vector<PreferenceTerm> nodes;
    for (const PreferenceTerm& t : terms)
      if (t.role != "train") nodes.push_back(t);
    int k = 0;
    for (const PreferenceTerm& t : coarse) {
      if (t.role == "train") continue;
      const int begin = 7 * k / groups, end = 7 * (k + 1) / groups;
      double weight = 0.0;
      Preference w = Preference::Zero(t.w.size());
      for (int i = begin; i < end; ++i) {
        weight += nodes[i].weight;
        w += nodes[i].weight * nodes[i].w;
      }
      CHECK(t.weight == doctest::Approx(weight).epsilon(1e-14));
      CHECK((t.w - w / weight).cwiseAbs().maxCoeff() < 1e-14);
      ++k;
    }
  }
  // As many groups as nodes (or more): the terms themselves.
  for (int groups : {7, 20}) {
    const std::vector<PreferenceTerm> same = CoarseTerms(terms, groups);
    REQUIRE(same.size() == terms.size());
    for (std::size_t i = 0; i < terms.size(); ++i) {
      CHECK(same[i].w == terms[i].w);
      CHECK(same[i].weight == terms[i].weight);
      CHECK(same[i].role == terms[i].role);
    }
  }
  CHECK(rdfl::test::MessageOf<InputError>([] {
          MultilevelOptions o;
          o.coarse_nodes = 0;
          o.Validate();
        }).find("coarse_nodes") != std::string::npos);
}

TEST_CASE("pw-schedule: multilevel training reaches the full schedule's full-rule objective over seeds") {
  // As the aggregated case above: the same starts, and the multilevel run must end within 1%
  // of the full schedule's gain over its start, on fewer preference solves.
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    INFO("seed " << seed);
    const TrainResult full = Train(*d, Small(*d, PwSchedule::kFull, seed));
    const TrainResult multilevel = Train(*d, Small(*d, PwSchedule::kMultilevel, seed));
    REQUIRE(multilevel.objective_full_rule);
    const double gain = full.objective - full.start_objective;
    REQUIRE(gain > 0.5);
    CHECK(*multilevel.objective_full_rule >= *full.objective_full_rule - 0.01 * gain);
    CHECK(*multilevel.improved);
    CHECK(multilevel.preference_solves < full.preference_solves / 2);
  }
}

TEST_CASE("pw-schedule: multilevel whose coarse rule is the full rule is the full schedule's run") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  TrainSettings full = Small(*d, PwSchedule::kFull, 4), multilevel = full;
  multilevel.pw_schedule = PwSchedule::kMultilevel;
  multilevel.multilevel.coarse_nodes = full.pw.points;  // every node its own group
  const TrainResult a = Train(*d, full), b = Train(*d, multilevel);
  CHECK(*a.theta == *b.theta);
  CHECK(a.objective == b.objective);
  CHECK(a.history == b.history);
  CHECK(a.restart_objectives == b.restart_objectives);
  CHECK(a.preference_solves == b.preference_solves);
  CHECK(a.steps_run == b.steps_run);
}

TEST_CASE(
    "pw-schedule: multilevel restarts are scored on the full rule, the polish only improves, the "
    "constrained form runs") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  TrainSettings s = Small(*d, PwSchedule::kMultilevel, 3);
  s.restarts = 3;
  const TrainResult r = Train(*d, s);
  REQUIRE(r.restart_objectives.size() == 3);
  CHECK(r.objective == doctest::Approx(FullRuleObjective(*d, s, *r.theta, s.lambda)).epsilon(1e-12));
  CHECK(*r.objective_full_rule == r.objective);
  // Each restart's recorded objective is its θ on the full rule; the polish starts from the
  // best of them and keeps its best iterate, so the result is at least that good.
  CHECK(r.objective >= *std::max_element(r.restart_objectives.begin(), r.restart_objectives.end()) -
                           1e-12 * std::abs(r.objective));
  CHECK(r.steps_run == 3 * s.adam.iterations + s.multilevel.PolishSteps(s.adam.iterations));

  CheckConstrainedFormRuns(*d, s);
}

TEST_CASE("pw-schedule: multilevel training gives the same bits for 1 and 2 threads") {
  std::unique_ptr<Domain> holder;
  const auto d = Make("slippery-ring", &holder);
  TrainSettings one = Small(*d, PwSchedule::kMultilevel, 2);
  one.multilevel.coarse_nodes = 2;  // two P(w) groups and the training term: work for 2 chains
  CheckSameBitsForThreads(*d, one);
}
