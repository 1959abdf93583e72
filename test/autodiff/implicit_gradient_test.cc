// The implicit gradient's pieces (autodiff/implicit_gradient.h), on the navigation
// domain's model at its default θ: the one adjoint solve gives the same y through every
// SystemSolver kind, the forward and adjoint modes agree (gᵀ M⁻¹ B = (M⁻ᵀ g)ᵀ B), the
// contraction Σ_e z_e ∂P_e/∂θ equals Bᵀ y, and its two-call form is bit-identical.
#include "autodiff/implicit_gradient.h"

#include <doctest/doctest.h>

#include <random>

#include "core/registry.h"
#include "domains/builtin.h"
#include "solvers/planner.h"
#include "solvers/state_system.h"
#include "solvers/system_solver.h"

using namespace rdfl;

namespace {

struct Fixture {
  std::unique_ptr<Domain> d;
  Eigen::VectorXd theta;
  TransitionsD P;
  PlannerSolution sol;
  Eigen::VectorXd g;  // a stand-in for ∂J/∂Q*
  Fixture() {
    RegisterBuiltinDomains();
    DomainConfig config;
    config.Set("size", "6");
    d = DomainRegistry::Global().Create("navigation", config);
    theta = d->model().default_theta();
    P = d->model().Evaluate(theta);
    const Problem& pr = d->problem();
    SoftBellmanPlanner planner(PlannerOptions{});
    sol = planner.Solve(pr, P, CombineRewards(pr.rewards, Eigen::VectorXd::Constant(pr.num_bases(), 0.5)),
                        pr.tau, nullptr, "test");
    std::mt19937 rng(7);
    std::normal_distribution<double> n01;
    g = Eigen::VectorXd::NullaryExpr(sol.Q.size(), [&] { return n01(rng); });
  }
  const Problem& problem() const { return d->problem(); }
};

// y through a fresh solver of the given kind, after planning with it (the pipeline's order).
Eigen::VectorXd AdjointWith(const Fixture& f, SystemSolver solver) {
  const Problem& pr = f.problem();
  StateSystem system(f.P.pattern, pr.num_actions);
  CsrMatrix jacobian;
  const PlannerSolution sol =
      Plan(pr, f.P, system, CombineRewards(pr.rewards, Eigen::VectorXd::Constant(pr.num_bases(), 0.5)),
           pr.tau, nullptr, PlannerOptions{}, GmresOptions{}, solver, &jacobian, "test");
  std::vector<double> u(pr.num_states, 0.0);
  return AdjointSolve(f.P, sol.pi, pr.num_actions, pr.gamma, jacobian, f.g, GmresOptions{}, solver, &u,
                      "test")
      .y;
}

}  // namespace

TEST_CASE("implicit gradient: the adjoint solve gives Mᵀ y = g through every SystemSolver kind") {
  const Fixture f;
  const Problem& pr = f.problem();
  const Eigen::VectorXd direct = AdjointWith(f, SystemSolver::Direct(LuBackend::kUmfpack));
  const Eigen::VectorXd Mty =
      direct - pr.gamma * ApplyPolicyTranspose(f.sol.pi, pr.num_actions, MultiplyTranspose(f.P, direct));
  CHECK((Mty - f.g).cwiseAbs().maxCoeff() < 1e-11 * f.g.cwiseAbs().maxCoeff());
  for (Preconditioning kind : {Preconditioning::kIlu0, Preconditioning::kNearbyLu}) {
    INFO(ToString(kind));
    const Eigen::VectorXd y =
        AdjointWith(f, SystemSolver::Iterative(LuBackend::kUmfpack, 10, kind, {1e-13, 300, 60}));
    CHECK((y - direct).cwiseAbs().maxCoeff() < 1e-10 * direct.cwiseAbs().maxCoeff());
  }
}

TEST_CASE(
    "implicit gradient: forward mode M⁻¹B satisfies M·X = B and agrees with the adjoint, Bᵀ y = "
    "contraction") {
  const Fixture f;
  const Problem& pr = f.problem();
  const ModelClass& model = f.d->model();
  const SeedPlan plan(model);
  const Eigen::MatrixXd B = BellmanParameterJacobian(model, plan, f.theta, f.sol.V, pr.gamma);
  SoftBellmanPlanner planner(PlannerOptions{});
  const PlannerSolution sol =
      planner.Solve(pr, f.P, CombineRewards(pr.rewards, Eigen::VectorXd::Constant(pr.num_bases(), 0.5)),
                    pr.tau, nullptr, "test");
  const Eigen::MatrixXd X =
      ImplicitQJacobian(f.P, sol.pi, pr.num_actions, pr.gamma, planner.jacobian_lu(), B);
  CHECK(ImplicitIdentityResidual(f.P, sol.pi, pr.num_actions, pr.gamma, X, B) < 1e-12);
  const Eigen::VectorXd y = AdjointWith(f, SystemSolver::Direct(LuBackend::kUmfpack));
  const Eigen::VectorXd forward = X.transpose() * f.g, adjoint = B.transpose() * y;
  CHECK((forward - adjoint).cwiseAbs().maxCoeff() < 1e-10 * std::max(1.0, forward.cwiseAbs().maxCoeff()));
  // Bᵀ y = γ Σ_e y[row e] V[col e] ∂P_e/∂θ, by the contraction of z, in one call or two.
  std::vector<double> z;
  AccumulateAdjointOuter(*model.pattern(), y, f.sol.V, pr.gamma, &z);
  const Eigen::VectorXd contracted = ContractTransitionDerivative(model, plan, f.theta, z);
  CHECK((contracted - adjoint).cwiseAbs().maxCoeff() < 1e-10 * std::max(1.0, adjoint.cwiseAbs().maxCoeff()));
  const Eigen::VectorXd halves =
      ContractTransitionDerivative(model, plan, EvaluateTransitionJets(model, plan, f.theta), z);
  CHECK(halves == contracted);
}

TEST_CASE("implicit gradient: z accumulates weight · y[row] · V[col] entry by entry") {
  const Fixture f;
  const SparsityPattern& pat = *f.P.pattern;
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(pat.rows, -1.0, 2.0);
  std::vector<double> z;
  AccumulateAdjointOuter(pat, y, f.sol.V, 0.5, &z);
  AccumulateAdjointOuter(pat, y, f.sol.V, 0.25, &z);
  REQUIRE(static_cast<int>(z.size()) == pat.nnz());
  double worst = 0.0;
  for (int i = 0; i < pat.rows; ++i)
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e)
      worst = std::max(worst, std::abs(z[e] - 0.75 * y[i] * f.sol.V[pat.col[e]]));
  CHECK(worst < 1e-12 * std::max(1.0, f.sol.V.cwiseAbs().maxCoeff()));
}
