#include <doctest/doctest.h>

#include <cmath>

#include "core/soft_bellman.h"
#include "domains/mountain_car/mountain_car_domain.h"
#include "solvers/policy_evaluation.h"
#include "test/test_util.h"

using namespace rdfl;
using rdfl::test::MessageOf;
using rdfl::test::RunRdfl;

namespace {

// One shared instance: building the 81×81 true MDP takes a moment.
const MountainCarDomain& Car() {
  static const MountainCarDomain car;
  return car;
}

void CheckStep(double x, double v, int a, double x_expected, double v_expected, bool terminated) {
  INFO("x = ", x, ", v = ", v, ", a = ", a);
  const MountainCarStepResult r = MountainCarStep({x, v}, a);
  CHECK(r.next.position == doctest::Approx(x_expected).epsilon(1e-14));
  CHECK(r.next.velocity == doctest::Approx(v_expected).epsilon(1e-14));
  CHECK(r.terminated == terminated);
}

// Q (n·3) on `grid` whose greedy action pumps energy: accelerate along the velocity.
Eigen::VectorXd BangBangQ(const Grid& grid) {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(grid.num_nodes() * 3);
  for (int s = 0; s < grid.num_nodes(); ++s) Q[s * 3 + (grid.Coordinates(s)[1] >= 0.0 ? 2 : 0)] = 1.0;
  return Q;
}

}  // namespace

TEST_CASE("mountain car: one physics step as Gymnasium computes it (hand-checked values)") {
  // v' = v + (a−1)·0.001 − cos(3x)·0.0025, clipped to ±0.07; x' = x + v'.
  CheckStep(-0.5, 0.0, 2, -0.49917684300416926, 0.0008231569958307428, false);
  CheckStep(-0.5, 0.0, 1, -0.5001768430041692, -0.00017684300416925727, false);
  CheckStep(-0.5, 0.0, 0, -0.5011768430041692, -0.0011768430041692573, false);
  CheckStep(0.3, -0.01, 0, 0.28744597507932335, -0.01255402492067666, false);
  CheckStep(-0.5, 0.0695, 2, -0.43, 0.07, false);                           // speed clip
  CheckStep(-1.19, -0.02, 0, -1.2, 0.0, false);                             // left wall stops the car
  CheckStep(0.49, 0.02, 1, 0.5097484356665327, 0.01974843566653267, true);  // goal
  CHECK(MountainCarTimeReward(1) == -1.0);
  CHECK(MountainCarThrottleReward(0) == -0.1);
  CHECK(MountainCarThrottleReward(1) == 0.0);
  CHECK(MountainCarThrottleReward(2) == -0.1);
  CHECK(MessageOf<InputError>([] { MountainCarStep({0.0, 0.0}, 3); }).find("action 3") != std::string::npos);
}

TEST_CASE("mountain car: the Q lift interpolates (rows sum to one, linear functions exact)") {
  const MountainCarDomain& car = Car();
  const QLift& L = *car.q_lift();
  CHECK(L.rows() == 81 * 81);
  CHECK(L.cols() == 15 * 15);
  const Grid& coarse = car.model_grid();
  const Grid& fine = car.true_grid();
  Eigen::VectorXd f_coarse(coarse.num_nodes());
  for (int s = 0; s < coarse.num_nodes(); ++s) {
    const auto c = coarse.Coordinates(s);
    f_coarse[s] = 3.0 + 2.0 * c[0] - 40.0 * c[1];
  }
  const Eigen::VectorXd f_fine = L * f_coarse;
  double worst_sum = 0.0, worst_linear = 0.0;
  for (int x = 0; x < fine.num_nodes(); ++x) {
    const auto c = fine.Coordinates(x);
    worst_sum = std::max(worst_sum, std::abs(L.row(x).sum() - 1.0));
    worst_linear = std::max(worst_linear, std::abs(f_fine[x] - (3.0 + 2.0 * c[0] - 40.0 * c[1])));
  }
  CHECK(worst_sum <= 1e-12);
  CHECK(worst_linear <= 1e-12);
  CHECK(L.coeffs().minCoeff() >= 0.0);
}

TEST_CASE("mountain car: model rows are stochastic, goal rows empty, stencils hold the true successor") {
  const MountainCarDomain& car = Car();
  const auto& model = dynamic_cast<const MountainCarModel&>(car.model());
  const auto& pat = *model.pattern();
  const Grid& grid = car.model_grid();
  int goal_nodes = 0;
  for (int s = 0; s < grid.num_nodes(); ++s) goal_nodes += IsMountainCarGoalNode(grid, s);
  CHECK(goal_nodes == 8);  // position 0.5, velocity 0 … 0.07
  CHECK(model.num_params() == (225 - 8) * 3 * 9);
  Eigen::VectorXd random = model.default_theta();
  for (int j = 0; j < random.size(); ++j) random[j] = std::sin(1.7 * j) * 7.0;
  for (const Eigen::VectorXd& theta : {model.default_theta(), random}) {
    const TransitionsD P = model.Evaluate(theta);
    ValidateTransitions(P, 3, "mountain car model");
    for (int row = 0; row < pat.rows; ++row) {
      double sum = 0.0;
      for (int e = pat.row_ptr[row]; e < pat.row_ptr[row + 1]; ++e) sum += P.values[e];
      const bool goal = IsMountainCarGoalNode(grid, row / 3);
      CHECK(sum == doctest::Approx(goal ? 0.0 : 1.0).epsilon(1e-14));
      if (goal) CHECK(car.problem().rewards.row(row).isZero());
    }
  }
  // Every corner the true successor interpolates onto is a stencil entry of its row.
  int checked = 0;
  for (int s = 0; s < grid.num_nodes(); ++s) {
    if (IsMountainCarGoalNode(grid, s)) continue;
    const auto x = grid.Coordinates(s);
    for (int a = 0; a < 3; ++a) {
      const MountainCarStepResult r = MountainCarStep({x[0], x[1]}, a);
      const double next[2] = {std::min(r.next.position, 0.5), r.next.velocity};
      grid.Interpolate(next, Grid::Outside::kClamp, [&](int node, double) {
        CHECK(pat.col[model.NearestEntry(s * 3 + a, node)] == node);
        ++checked;
      });
    }
  }
  CHECK(checked > 651);
}

TEST_CASE("mountain car: the true MDP terminates exactly at the goal, starts in [-0.6, -0.4]") {
  const MountainCarDomain& car = Car();
  const Problem& truth = car.true_problem();
  CHECK(truth.start.sum() == doctest::Approx(1.0));
  for (int x = 0; x < truth.num_states; ++x)
    if (truth.start[x] > 0.0) {
      const auto c = car.true_grid().Coordinates(x);
      CHECK(c[0] >= -0.6 - car.true_grid().axis(0).step);
      CHECK(c[0] <= -0.4 + car.true_grid().axis(0).step);
      CHECK(c[1] == doctest::Approx(0.0).epsilon(1e-12));
    }
  const TransitionsD& P = car.true_transitions();
  for (int x = 0; x < truth.num_states; ++x) {
    const auto c = car.true_grid().Coordinates(x);
    for (int a = 0; a < 3; ++a) {
      const int row = x * 3 + a;
      const bool ends =
          IsMountainCarGoalNode(car.true_grid(), x) || MountainCarStep({c[0], c[1]}, a).terminated;
      const double sum = P.view().row(row).sum();
      CHECK(sum == doctest::Approx(ends ? 0.0 : 1.0).epsilon(1e-12));
    }
  }
}

TEST_CASE("mountain car: MLE counts and fit are deterministic for a seed and differ across seeds") {
  const MountainCarDomain& car = Car();
  int folded = 0;
  const auto a = car.SampleCounts(1, 20000, &folded), b = car.SampleCounts(1, 20000),
             c = car.SampleCounts(2, 20000);
  CHECK(a == b);
  CHECK(a != c);
  double total = 0.0;
  for (double x : a) total += x;
  CHECK(total > 19000);          // only samples aggregated into goal nodes are skipped
  CHECK(folded < 0.01 * total);  // successors almost always land inside the stencil
  const Eigen::VectorXd theta = car.FitMle(1);
  CHECK(theta == car.FitMle(1));
  CHECK(theta != car.FitMle(2));
  car.model().CheckTheta(theta, "MLE");
}

TEST_CASE("mountain car: rollouts follow the simulator and agree with the fine true MDP") {
  const MountainCarDomain& car = Car();
  const Preference w = PreferenceFromScalar(0.95);
  // Energy pumping reaches the goal; every step pays −0.95 − 0.05·0.1 (it always accelerates).
  int steps = 0;
  const double J = car.Rollout(BangBangQ(car.model_grid()), car.model_grid(), w, {-0.5, 0.0}, &steps);
  CHECK(steps < 200);
  CHECK(J == doctest::Approx(-steps * (0.95 + 0.005)));
  // Coasting never gets out of the valley: truncated at 200 steps, no throttle cost.
  Eigen::VectorXd coast = Eigen::VectorXd::Zero(car.model_grid().num_nodes() * 3);
  for (int s = 0; s < car.model_grid().num_nodes(); ++s) coast[s * 3 + 1] = 1.0;
  CHECK(car.Rollout(coast, car.model_grid(), w, {-0.5, 0.0}, &steps) == doctest::Approx(-0.95 * 200));
  CHECK(steps == 200);
  // SimulatedReturn averages the rollouts over the seeded start states.
  double mean = 0.0;
  for (double x0 : car.eval_start_positions()) mean += car.Rollout(coast, car.model_grid(), w, {x0, 0.0});
  CHECK(*car.SimulatedReturn(coast, w, PolicyKind::kGreedy, 0.1, false) == doctest::Approx(mean / 50));
  CHECK_FALSE(car.SimulatedReturn(coast, w, PolicyKind::kSoft, 0.1, false).has_value());
  CHECK(MessageOf<InputError>([&] {
          car.SimulatedReturn(coast, w, PolicyKind::kGreedy, 0.1, true);
        }).find("true grid") != std::string::npos);

  // The fine MDP's discounted return of the bang-bang policy matches discounted
  // continuous rollouts from the same start distribution (within the grid's diffusion).
  const Grid& fine = car.true_grid();
  const Problem& truth = car.true_problem();
  const Eigen::VectorXd pi = BangBangQ(fine);  // one-hot: a deterministic policy
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  const double exact =
      evaluator.Evaluate(truth, car.true_transitions(), CombineRewards(truth.rewards, w), pi, false, "test")
          .J;
  double simulated = 0.0;
  constexpr int kStarts = 200;
  for (int i = 0; i < kStarts; ++i) {
    MountainCarState s{-0.6 + 0.2 * (i + 0.5) / kStarts, 0.0};
    double discount = 1.0;
    for (int t = 0; t < 1000; ++t) {
      const int a = s.velocity >= 0.0 ? 2 : 0;
      simulated += discount * (-0.95 - 0.005) / kStarts;
      discount *= truth.gamma;
      const MountainCarStepResult r = MountainCarStep(s, a);
      if (r.terminated) break;
      s = r.next;
    }
  }
  INFO("exact ", exact, " simulated ", simulated);
  CHECK(std::abs(exact - simulated) < 0.03 * std::abs(simulated));
}

TEST_CASE("mountain car: --domain-option keys are validated") {
  const auto r = RunRdfl("gradcheck --domain mountain-car --domain-option model_nodes=2");
  CHECK(r.status == 2);
  CHECK(r.err.find("model_nodes") != std::string::npos);
}
