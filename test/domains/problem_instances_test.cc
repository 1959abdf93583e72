// The benchmark domains' per-seed families of true dynamics (issue 32, "Replication over
// problem instances"; docs/domains/<name>.md, "Problem instances per seed"): seed 0 is the
// documented instance, seeds > 0 draw other true MDPs that differ from it and from each
// other, stay valid (every row sums to one or is declared terminating) and keep the model
// class's gradients right (gradcheck on a few seeds). The CCS of a drawn instance is
// checked against closed forms from its drawn parameters here, and against an independent
// planner in test/solvers/exact_front_test.cc.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/model_validation.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/deep_sea_treasure/deep_sea_treasure_domain.h"
#include "domains/four_room/four_room_domain.h"
#include "domains/fruit_tree/fruit_tree_domain.h"
#include "domains/fruit_tree/fruit_tree_leaves.h"
#include "domains/resource_gathering/resource_gathering_domain.h"
#include "experiments/method/gradcheck.h"
#include "solvers/exact_front.h"
#include "test/fixtures/domain_preferences.h"
#include "test/fixtures/gradient_report.h"

using namespace rdfl;

namespace {

const std::vector<std::string> kBenchmarks = {"deep-sea-treasure", "resource-gathering", "fruit-tree",
                                              "four-room"};

std::unique_ptr<Domain> Make(const std::string& name, std::uint64_t seed,
                             std::vector<std::string> options = {}) {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.seed = seed;
  if (name == "fruit-tree" && options.empty()) options = {"depth=5"};  // 31 states: quick
  for (const auto& kv : options) config.Set(kv);
  return DomainRegistry::Global().Create(name, config);
}

// Every entry in [0, 1]; every row sums to one, or to less where the row is declared
// terminating (checked here, not only by the registry's validation on Create).
void CheckRowsValid(const Domain& d) {
  const TransitionsD& P = d.true_transitions();
  const Problem& truth = d.true_problem();
  for (int row = 0; row < P.rows(); ++row) {
    double sum = 0.0;
    for (int e = P.pattern->row_ptr[row]; e < P.pattern->row_ptr[row + 1]; ++e) {
      CHECK(P.values[e] >= 0.0);
      CHECK(P.values[e] <= 1.0);
      sum += P.values[e];
    }
    INFO("row ", row, " sums to ", sum);
    CHECK(sum <= 1.0 + 1e-12);
    if (!truth.termination.Allows(row)) CHECK(std::abs(sum - 1.0) <= 1e-12);
  }
}

}  // namespace

TEST_CASE("benchmark domains: seed 0 is the documented instance") {
  // deep-sea-treasure and fruit-tree at seed 0: deterministic moves, Vamplew's and
  // MO-Gymnasium's; resource-gathering: both enemies attack with probability 0.1.
  for (const char* name : {"deep-sea-treasure", "fruit-tree"}) {
    INFO(name);
    const auto d = Make(name, 0);
    for (double v : d->true_transitions().values) CHECK((v == 0.0 || v == 1.0));
  }
  CHECK(DeepSeaTreasureDynamics::ForSeed(0).current == 0.0);
  for (double p : ResourceGatheringDynamics::ForSeed(0).attack) CHECK(p == 0.1);
  for (double p : FruitTreeDynamics::ForSeed(0, 15).fall) CHECK(p == 0.0);
  // The default-constructed domain (no seed) is seed 0's.
  for (const auto& name : kBenchmarks) {
    INFO(name);
    RegisterBuiltinDomains();
    DomainConfig config;
    if (name == "fruit-tree") config.Set("depth=5");
    const auto unseeded = DomainRegistry::Global().Create(name, config);
    CHECK(unseeded->true_transitions().values == Make(name, 0)->true_transitions().values);
  }
}

TEST_CASE("benchmark domains: seeds > 0 draw other true MDPs that stay valid, in the documented ranges") {
  for (const auto& name : kBenchmarks) {
    INFO(name);
    const auto zero = Make(name, 0);
    CheckRowsValid(*zero);
    std::vector<std::vector<double>> seen = {zero->true_transitions().values};
    for (std::uint64_t seed : {1, 2, 3, 17, 2023}) {
      INFO("seed ", seed);
      const auto d = Make(name, seed);
      CheckRowsValid(*d);
      CHECK_NOTHROW(ValidateModelClass(d->model(), d->problem(), name + " model"));
      // The model's pattern is the truth's: the expected-count MLE sees every true transition.
      CHECK(d->model().pattern().get() == d->true_transitions().pattern.get());
      for (const auto& other : seen) CHECK(d->true_transitions().values != other);
      seen.push_back(d->true_transitions().values);
      const Eigen::VectorXd mle = d->FitMle(seed);
      CHECK(mle.allFinite());
      CHECK((mle.array() >= d->model().lower_bounds().array()).all());
      CHECK((mle.array() <= d->model().upper_bounds().array()).all());
    }
  }
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const double c = DeepSeaTreasureDynamics::ForSeed(seed).current;
    CHECK((c >= 0.1 && c <= 0.3));
    for (double p : ResourceGatheringDynamics::ForSeed(seed).attack) CHECK((p >= 0.05 && p <= 0.15));
    for (double p : FruitTreeDynamics::ForSeed(seed, 31).fall) CHECK((p >= 0.0 && p <= 0.2));
    const FourRoomDynamics f = FourRoomDynamics::ForSeed(seed);
    CHECK((f.success >= 0.6 && f.success <= 0.8 && f.wind >= 0.05 && f.wind <= 0.2));
  }
}

TEST_CASE("benchmark domains: DF and RDF gradients agree every way on drawn instances" *
          doctest::test_suite("statistical")) {
  for (const auto& name : kBenchmarks)
    for (std::uint64_t seed : {1, 7}) {
      const auto d = Make(name, seed);
      const Eigen::VectorXd theta = d->model().default_theta();
      const Preference w = ParsePreference(d->defaults().w_train, d->problem().num_bases(), "w");
      INFO("domain ", name, " seed ", seed, " (DF)");
      test::CheckCleanGradientReport(CheckGradient(*d, DfTerms(w), theta, ObjectiveOptions{}));
      INFO("domain ", name, " seed ", seed, " (RDF)");
      test::CheckCleanGradientReport(
          CheckGradient(*d, test::DefaultRdfTerms(*d, 3), theta, ObjectiveOptions{}));
    }
}

TEST_CASE("deep-sea-treasure: a drawn current's CCS at gamma = 1 is the closed form") {
  // Undiscounted, the far entry is treasure 124 by the fastest route: the 9 moves right
  // along the surface (no current there), then down column 9, where the move from sea row r
  // takes 1/(1 − current·r/9) attempts on average, and the last move, onto the treasure,
  // never fails. The near entry is treasure 1, one move down from the start.
  for (std::uint64_t seed : {0, 1, 2, 3, 4}) {
    INFO("seed ", seed);
    const auto d = Make("deep-sea-treasure", seed, {"gamma=1"});
    const DeepSeaTreasureDynamics dyn = DeepSeaTreasureDynamics::ForSeed(seed);
    double moves = 9.0 + 1.0;
    for (int r = 0; r <= 8; ++r) moves += 1.0 / (1.0 - dyn.FailureAt(r));
    const ExactFront front = ComputeExactFront(d->true_problem(), d->true_transitions());
    REQUIRE(front.ccs.entries.size() >= 2);
    bool near = false, far = false;
    for (const auto& e : front.ccs.entries) {
      near = near || (std::abs(e.value[0] - 1.0) <= 1e-9 && std::abs(e.value[1] + 1.0) <= 1e-9);
      far = far || (std::abs(e.value[0] - 124.0) <= 1e-9 && std::abs(e.value[1] + moves) <= 1e-9);
    }
    CHECK(near);
    CHECK(far);
    if (seed > 0) CHECK(moves > 19.0 + 0.1);  // the current costs time
  }
}

TEST_CASE(
    "resource-gathering: a drawn instance's CCS holds the safe tours and risky ones priced by its draws") {
  // The three tours that pass no enemy do not depend on the attack probabilities: the gem
  // (10 moves, γ^9), gold (12 moves, γ^11) and both (18 moves, γ^17). A tour that lands on
  // enemy 1 a times and enemy 2 b times brings its load home with probability
  // (1 − p1)^a (1 − p2)^b, p1 and p2 the instance's attack probabilities, after j moves.
  const double gamma = 0.96;
  for (std::uint64_t seed : {0, 1, 2, 3, 4, 5}) {
    INFO("seed ", seed);
    const auto d = Make("resource-gathering", seed);
    const auto attack = ResourceGatheringDynamics::ForSeed(seed).attack;
    const ExactFront front = ComputeExactFront(d->true_problem(), d->true_transitions());
    const auto has = [&](double killed, double gold, double gem) {
      for (const auto& e : front.ccs.entries)
        if (std::abs(e.value[0] - killed) <= 1e-12 && std::abs(e.value[1] - gold) <= 1e-12 &&
            std::abs(e.value[2] - gem) <= 1e-12)
          return true;
      return false;
    };
    CHECK(has(0, 0, std::pow(gamma, 9)));
    CHECK(has(0, std::pow(gamma, 11), 0));
    CHECK(has(0, std::pow(gamma, 17), std::pow(gamma, 17)));
    // x = (1 − p1)^a (1 − p2)^b γ^j for some a, b ≤ 4 (not both 0) and integer j ≥ 0.
    const auto priced = [&](double x) {
      for (int a = 0; a <= 4; ++a)
        for (int b = 0; b <= 4; ++b) {
          if (a + b == 0) continue;
          const double k =
              std::log(x / (std::pow(1.0 - attack[0], a) * std::pow(1.0 - attack[1], b))) / std::log(gamma);
          if (k > -1e-9 && std::abs(k - std::round(k)) <= 1e-9) return true;
        }
      return false;
    };
    int risky = 0;
    for (const auto& e : front.ccs.entries) {
      if (e.value[0] == 0.0) continue;
      ++risky;
      INFO("entry (", e.value[0], ", ", e.value[1], ", ", e.value[2], ")");
      CHECK(e.value[0] < 0.0);
      CHECK((e.value[1] > 0.0 || e.value[2] > 0.0));
      for (int k : {1, 2})
        if (e.value[k] != 0.0) CHECK(priced(e.value[k]));
    }
    CHECK(risky >= 1);
  }
}

TEST_CASE("fruit-tree: a drawn instance's CCS entries are leaves paid with their path's survival") {
  // Depth 5, γ = 1: leaf i is node 31 + i of the heap (children of v: 2v + 1, 2v + 2); the
  // agent reaches it with probability Π (1 − fall_v) over the forks v above the last inner
  // row on its path, and every deterministic policy reaches one leaf.
  for (std::uint64_t seed : {0, 1, 2, 3}) {
    INFO("seed ", seed);
    const auto d = Make("fruit-tree", seed);
    const FruitTreeDynamics dyn = FruitTreeDynamics::ForSeed(seed, 15);
    std::vector<Eigen::VectorXd> paid;
    for (int i = 0; i < 32; ++i) {
      double survive = 1.0;
      for (int node = (31 + i - 1) / 2; node > 0; node = (node - 1) / 2) {
        const int fork = (node - 1) / 2;  // the move from `fork` onto `node`
        if (fork < 15) survive *= 1.0 - dyn.fall[fork];
      }
      Eigen::VectorXd v(6);
      for (int k = 0; k < 6; ++k) v[k] = survive * fruit_tree::kLeaves5[i][k];
      paid.push_back(v);
    }
    const ExactFront front = ComputeExactFront(d->true_problem(), d->true_transitions());
    REQUIRE(!front.ccs.entries.empty());
    for (const auto& e : front.ccs.entries) {
      bool found = false;
      for (const auto& v : paid) found = found || (e.value - v).cwiseAbs().maxCoeff() <= 1e-12;
      CHECK(found);
    }
    if (seed == 0) CHECK(front.ccs.entries.size() == 32);  // every leaf (docs/domains/fruit-tree.md)
  }
}
