#include <doctest/doctest.h>

#include <cmath>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/training.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {
TrainSettings Quick(Method m) {
  TrainSettings s;
  s.method = m;
  s.w_train = PreferenceFromScalar(0.7);
  s.pw = {"uniform:0.3:1", 5, QuadratureRule::kTrapezoid};
  s.restarts = 2;
  s.adam.iterations = 15;
  s.seed = 7;
  return s;
}
}  // namespace

TEST_CASE("training is deterministic for a seed, restarts and MLE samples follow the seed") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  for (Method m : {Method::kDf, Method::kRdf, Method::kMle}) {
    INFO(ToString(m));
    const TrainResult a = Train(*d, Quick(m)), b = Train(*d, Quick(m));
    CHECK(*a.theta == *b.theta);
    CHECK(a.test.J_avg == b.test.J_avg);
    TrainSettings other = Quick(m);
    other.seed = 8;
    const TrainResult c = Train(*d, other);
    if (m == Method::kMle)
      CHECK(*c.theta != *a.theta);  // other samples
    else {  // restart 0 is the seed-jittered default θ, restart 1 uniform in the box: both follow the seed
      CHECK(c.restart_objectives[0] != a.restart_objectives[0]);
      CHECK(c.restart_objectives[1] != a.restart_objectives[1]);
    }
  }
}

TEST_CASE("restart 0 (the seeded start): default θ jittered within 5% of the box width, clipped, per seed") {
  RegisterBuiltinDomains();
  for (const char* name : {"slippery-ring", "toy", "cancer", "mountain-car"}) {
    INFO(name);
    auto d = DomainRegistry::Global().Create(name);
    const ModelClass& model = d->model();
    const Eigen::VectorXd def = model.default_theta(), lo = model.lower_bounds(), hi = model.upper_bounds();
    const Eigen::VectorXd a = SeededStart(model, 7), b = SeededStart(model, 8);
    CHECK(a == SeededStart(model, 7));
    CHECK(a != b);
    CHECK(a != def);
    for (int j = 0; j < a.size(); ++j) {
      CHECK(a[j] >= lo[j]);
      CHECK(a[j] <= hi[j]);
      CHECK(std::abs(a[j] - def[j]) <= kStartJitter * (hi[j] - lo[j]) + 1e-12);
    }
  }
}

TEST_CASE("restart 0 of DF and the counts MLE start from the seeded start, not the bare default θ") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  TrainSettings s = Quick(Method::kDf);
  s.restarts = 1;
  const TrainResult r = Train(*d, s);
  DecisionObjective objective(*d, DfTerms(s.w_train), s.objective);
  CHECK(r.history.front() ==
        doctest::Approx(objective.Evaluate(SeededStart(d->model(), s.seed), false).value).epsilon(1e-12));
  CHECK(r.history.front() !=
        doctest::Approx(objective.Evaluate(d->model().default_theta(), false).value).epsilon(1e-9));
  // The counts MLE follows the seed through its start too (aggregated-ring: exact counts, no sampling).
  auto agg = DomainRegistry::Global().Create("aggregated-ring");
  CHECK(agg->FitMle(7) != agg->FitMle(8));
}

TEST_CASE("DF and RDF improve their own objectives over the starting point") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  for (Method m : {Method::kDf, Method::kRdf}) {
    INFO(ToString(m));
    TrainSettings s = Quick(m);
    s.restarts = 1;
    const TrainResult r = Train(*d, s);
    REQUIRE(r.history.size() == 16);
    CHECK(r.objective > r.history.front() + 1e-3);
  }
}

TEST_CASE("the constrained form (paper Eq 6) keeps the training-return loss within delta") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  TrainSettings s = Quick(Method::kRdf);
  s.restarts = 1;
  s.delta = 0.05;
  s.dual_steps = 4;
  const TrainResult r = Train(*d, s);
  const ConstrainedSolution& c = r.constrained;
  CHECK(c.lambdas.size() == 4);
  CHECK(c.feasible);
  CHECK(c.achieved_gap <= 0.05);
  CHECK_THROWS_AS(([&] {
                    TrainSettings bad = Quick(Method::kDf);
                    bad.delta = 0.1;
                    Train(*d, bad);
                  }()),
                  InputError);
}

TEST_CASE("--anneal-tau trains through the schedule and reports the last stage's objective") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  for (Method m : {Method::kDf, Method::kRdf}) {
    INFO(ToString(m));
    TrainSettings s = Quick(m);
    s.restarts = 1;
    s.adam.iterations = 16;
    s.anneal_tau = 0.05;  // from the domain's 0.2 through 0.2, 0.126, 0.079, 0.05
    s.anneal_stages = 4;
    const TrainResult r = Train(*d, s);
    // Each stage's Adam run records its start and its 4 iterates.
    CHECK(r.history.size() == 4 * 5);
    // The reported objective is the soft return at τ_end: evaluate it independently.
    ObjectiveOptions o;
    o.tau = 0.05;
    const auto terms = m == Method::kDf ? DfTerms(s.w_train)
                                        : RdfTerms(MakeQuadrature(s.pw, &s.w_train), s.w_train, s.lambda);
    CHECK(r.objective ==
          doctest::Approx(DecisionObjective(*d, terms, o).Evaluate(*r.theta, false).value).epsilon(1e-10));
    REQUIRE(r.improved.has_value());
    CHECK(*r.improved);
    // The start objective is at τ_end too (like with like): below the trained one.
    CHECK(r.start_objective < r.objective);
  }
  TrainSettings s = Quick(Method::kMle);
  s.anneal_tau = 0.05;
  CHECK(test::MessageOf<InputError>([&] { Train(*d, s); }) ==
        "--anneal-tau: applies to --method df and rdf only");
  s = Quick(Method::kDf);
  for (double bad : {0.0, 1e-4, 2e3, std::nan("")}) {
    s.anneal_tau = bad;
    CHECK(test::MessageOf<InputError>([&] {
            Train(*d, s);
          }).rfind("--anneal-tau: must be in [0.001, 1000]", 0) == 0);
  }
  s.anneal_tau = 0.05;
  s.adam.iterations = 3;
  CHECK(test::MessageOf<InputError>([&] { Train(*d, s); }).rfind("--anneal-stages: 4 stages need", 0) == 0);
}
