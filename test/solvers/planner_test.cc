#include <doctest/doctest.h>

#include "core/registry.h"
#include "core/soft_bellman.h"
#include "domains/builtin.h"
#include "solvers/planner.h"
#include "test/fixtures/domain_preferences.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

std::unique_ptr<Domain> Make(const std::string& name) {
  RegisterBuiltinDomains();
  return DomainRegistry::Global().Create(name);
}

PlannerSolution SolveWith(const Domain& d, const Eigen::VectorXd& theta, double w, PlannerOptions o) {
  SoftBellmanPlanner planner(o);
  const Eigen::VectorXd R = CombineRewards(d.problem().rewards, test::PreferenceFor(d, w));
  return planner.Solve(d.problem(), d.model().Evaluate(theta), R, d.problem().tau, nullptr, "test");
}

// A two-state, one-action chain that never terminates: with γ = 1 there is no fixed point.
struct Loop {
  Problem problem;
  TransitionsD P;
  Loop() {
    problem.num_states = 2;
    problem.num_actions = 1;
    problem.rewards = Eigen::MatrixXd::Ones(2, 1);
    problem.basis_names = {"r"};
    problem.start = Eigen::Vector2d(1.0, 0.0);
    problem.gamma = 1.0;
    P = TransitionsFromTriplets(2, 2, {{0, 1, 1.0}, {1, 0, 1.0}});
  }
};

}  // namespace

TEST_CASE("soft value iteration and Newton reach the same fixed point on every domain") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    auto d = DomainRegistry::Global().Create(info.name);
    INFO("domain ", info.name);
    PlannerOptions newton, vi;
    vi.method = PlannerMethod::kValueIteration;
    const auto a = SolveWith(*d, d->model().default_theta(), 0.6, newton);
    const auto b = SolveWith(*d, d->model().default_theta(), 0.6, vi);
    const double scale = std::max(1.0, a.V.cwiseAbs().maxCoeff());
    CHECK((a.V - b.V).cwiseAbs().maxCoeff() / scale < 1e-10);
    CHECK(a.health.residual <= 1e-12);
    CHECK(b.health.residual <= 1e-12);
    CHECK(a.health.iterations < 30);
    // The fixed point: Q = R + γ P V and V = τ log Σ exp(Q/τ).
    Eigen::VectorXd V, pi;
    SoftPolicy(a.Q, d->problem().num_actions, d->problem().tau, &V, &pi);
    CHECK((V - a.V).cwiseAbs().maxCoeff() / scale < 1e-11);
  }
}

TEST_CASE("UMFPACK, KLU and Eigen's SparseLU give the same Newton solution") {
  auto d = Make("toy");
  PlannerOptions o;
  const auto ref = SolveWith(*d, d->model().default_theta(), 0.8, o);
  for (LuBackend b : {LuBackend::kKlu, LuBackend::kEigen}) {
    o.lu = b;
    const auto s = SolveWith(*d, d->model().default_theta(), 0.8, o);
    INFO(ToString(b));
    CHECK((s.V - ref.V).cwiseAbs().maxCoeff() < 1e-9 * std::max(1.0, ref.V.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("gamma = 1 without certain termination is a clear error, never a hang") {
  Loop loop;
  const Eigen::VectorXd R = loop.problem.rewards.col(0);
  PlannerOptions newton;
  SoftBellmanPlanner p1(newton);
  const std::string m1 =
      test::MessageOf<NumericalError>([&] { p1.Solve(loop.problem, loop.P, R, 1.0, nullptr, "loop"); });
  CHECK(m1.find("singular") != std::string::npos);
  CHECK(m1.find("gamma < 1 or a finite horizon") != std::string::npos);
  CHECK(m1.find("loop") == 0);
  for (LuBackend b : {LuBackend::kKlu, LuBackend::kEigen}) {
    PlannerOptions o;
    o.lu = b;
    SoftBellmanPlanner p(o);
    CHECK(test::MessageOf<NumericalError>([&] { p.Solve(loop.problem, loop.P, R, 1.0, nullptr, "loop"); }) !=
          "<no exception thrown>");
  }
  PlannerOptions vi;
  vi.method = PlannerMethod::kValueIteration;
  vi.max_value_iterations = 2000;
  SoftBellmanPlanner p2(vi);
  const std::string m2 =
      test::MessageOf<NumericalError>([&] { p2.Solve(loop.problem, loop.P, R, 1.0, nullptr, "loop"); });
  CHECK(m2.find("did not converge in 2000 iterations") != std::string::npos);
}

TEST_CASE("NaN in rewards or transitions is caught and located") {
  Loop loop;
  loop.problem.gamma = 0.9;
  Eigen::VectorXd R = loop.problem.rewards.col(0);
  R[1] = std::numeric_limits<double>::quiet_NaN();
  SoftBellmanPlanner planner(PlannerOptions{});
  CHECK(test::MessageOf<NumericalError>([&] {
          planner.Solve(loop.problem, loop.P, R, 1.0, nullptr, "nan test");
        }).find("NaN") != std::string::npos);
  TransitionsD P = loop.P;
  P.values[1] = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = test::MessageOf<NumericalError>([&] { ValidateTransitions(P, 1, "model"); });
  CHECK(msg.find("s=1, a=0") != std::string::npos);
  P.values[1] = 0.7;
  P.values[0] = 0.6;
  TransitionsD Q2 = TransitionsFromTriplets(2, 2, {{0, 0, 0.6}, {0, 1, 0.6}, {1, 0, 1.0}});
  CHECK(test::MessageOf<NumericalError>([&] { ValidateTransitions(Q2, 1, "model"); }).find("sums to 1.2") !=
        std::string::npos);
  loop.problem.rewards(0, 0) = std::numeric_limits<double>::infinity();
  CHECK(test::MessageOf<InputError>([&] { loop.problem.Validate(); }).find("NaN or Inf") !=
        std::string::npos);
}

TEST_CASE("Newton from a warm start needs few iterations") {
  auto d = Make("toy");
  SoftBellmanPlanner planner(PlannerOptions{});
  const auto P = d->model().Evaluate(d->model().default_theta());
  const Eigen::VectorXd R = CombineRewards(d->problem().rewards, PreferenceFromScalar(0.7));
  const auto cold = planner.Solve(d->problem(), P, R, d->problem().tau, nullptr, "cold");
  const auto warm = planner.Solve(d->problem(), P, R, d->problem().tau, &cold.V, "warm");
  CHECK(warm.health.iterations <= 1);
  CHECK(planner.jacobian_lu().stats().symbolic_factorizations == 1);
}
