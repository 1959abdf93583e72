#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/methods.h"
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
    if (m == Method::kMle) CHECK(*c.theta != *a.theta);  // other samples
    else CHECK(c.restart_objectives[1] != a.restart_objectives[1]);  // restart 0 is the default θ; 1 is seeded
  }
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
