#include <doctest/doctest.h>

#include "core/soft_bellman.h"
#include "domains/toy/toy_domain.h"
#include "experiments/method/deployment.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"

using namespace rdfl;

TEST_CASE("toy: reward bases as domains.md §1 fixes them") {
  CHECK(ToySquareWave(0.0) == 5.0);
  CHECK(ToySquareWave(2.49) == 5.0);
  CHECK(ToySquareWave(2.5) == -1.0);
  CHECK(ToySquareWave(5.0) == 5.0);
  CHECK(ToySquareWave(9.0) == -1.0);
  CHECK(ToyQuadratic(0.0) == -1.0);
  CHECK(ToyQuadratic(13.0) == doctest::Approx(199.0));
  CHECK(ToyQuadratic(13.5) == -201.0);
}

TEST_CASE("toy: the model at c = θ*_1 reproduces the true s1 moves, and rows are (sub)stochastic") {
  const ToyDomain toy;
  const TransitionsD P = toy.model().Evaluate(Eigen::VectorXd::Constant(1, 1.5));
  ValidateTransitions(P, 2, "toy model");
  const TransitionsD& T = toy.true_transitions();
  const auto& pm = *P.pattern;
  const auto& pt = *T.pattern;
  int compared = 0;
  for (int s = 0; s < toy.problem().num_states; ++s) {
    const int row = s * 2;  // action 0 moves s1 by 1.5 in both
    if (pt.row_ptr[row + 1] - pt.row_ptr[row] != 1) continue;
    double mass = 0.0;
    for (int e = pm.row_ptr[row]; e < pm.row_ptr[row + 1]; ++e)
      if (pm.col[e] == pt.col[pt.row_ptr[row]]) mass += P.values[e];
    CHECK(mass == doctest::Approx(1.0));
    ++compared;
  }
  CHECK(compared > 1000);
}

TEST_CASE("toy: the continuous simulator agrees with exact evaluation on the grid") {
  // Every true state is a grid node (h = 0.5 divides 1.5 and 5), so the greedy policy's
  // simulated return must equal its exact tabular return.
  const ToyDomain toy;
  SoftBellmanPlanner planner(PlannerOptions{});
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  for (double c : {1.2, 2.3, 3.6}) {
    for (double w : {1.0, 0.75, 0.5}) {
      const Preference pw = PreferenceFromScalar(w);
      const Eigen::VectorXd R = CombineRewards(toy.problem().rewards, pw);
      const auto sol = planner.Solve(toy.problem(), toy.model().Evaluate(Eigen::VectorXd::Constant(1, c)), R,
                                     toy.problem().tau, nullptr, "toy");
      const double simulated = *toy.SimulatedReturn(sol.Q, pw, PolicyKind::kGreedy, toy.problem().tau, false);
      const double exact =
          evaluator.Evaluate(toy.problem(), toy.true_transitions(), R, GreedyPolicy(sol.Q, 2), false, "toy")
              .J;
      INFO("c = ", c, ", w = ", w);
      CHECK(simulated == doctest::Approx(exact).epsilon(1e-12));
    }
  }
}

TEST_CASE("toy: MLE from sampled transitions is the mean step, about (1.5 + 5) / 2") {
  const ToyDomain toy;
  const double c = toy.FitMle(1)[0];
  CHECK(c == doctest::Approx(3.25).epsilon(0.05));
  CHECK(toy.FitMle(1)[0] == c);  // deterministic for a seed
  CHECK(toy.FitMle(2)[0] != c);
}

TEST_CASE("toy: planning with the true dynamics collects the optimal return at w = 1") {
  const ToyDomain toy;
  EvaluationOptions o;
  const double J_true = DeployedReturn(toy, std::nullopt, PreferenceFromScalar(1.0), o);
  // No misspecified model's plan should beat planning with the true dynamics.
  CHECK(J_true > 0.0);
  for (double c : {1.0, 2.0, 3.0, 4.5})
    CHECK(DeployedReturn(toy, Eigen::VectorXd::Constant(1, c), PreferenceFromScalar(1.0), o) <=
          J_true + 1e-9);
}
