// docs/examples/linear-point: its model class and problem, gradient-checked as an LQR
// domain would be (adjoint, forward Jets, central differences, Taylor remainder) at 20
// random θ and preferences. The example is one .cc, compiled here as part of this file.
#include <doctest/doctest.h>

#include <random>

#include "autodiff/finite_difference.h"
#include "core/plugin_loader.h"
#include "core/registry.h"
#include "docs/examples/linear-point/linear_point.cc"  // model and problem only (no plugin symbol)
#include "experiments/method/decision_domain.h"
#include "experiments/method/lqr_gradcheck.h"
#include "experiments/method/lqr_objective.h"
#include "experiments/method/training.h"
#include "test/test_paths.h"

using namespace rdfl;

TEST_CASE("linear-point example: adjoint, Jets and finite differences agree at 20 random theta") {
  const std::unique_ptr<LinearGaussianModelClass> model = linear_point::MakeLinearPointModel();
  const linear_point::LinearPointProblem problem = linear_point::MakeLinearPointProblem();
  LqrTask task;
  task.bases = problem.bases;
  task.planner.tau = problem.tau;
  task.planner.gamma = problem.gamma;
  task.planner.horizon = problem.horizon;
  task.deployment = {problem.truth, problem.initial, problem.gamma, PolicyKind::kSoft};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = model->lower_bounds(), hi = model->upper_bounds();
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    Eigen::VectorXd theta(2);
    for (int i = 0; i < 2; ++i) theta(i) = lo(i) + (0.1 + 0.8 * unit(rng)) * (hi(i) - lo(i));
    const std::vector<PreferenceTerm> terms = DfTerms(PreferenceFromScalar(unit(rng)));
    const ObjectiveValue adjoint = LqrObjective(*model, task, terms).Evaluate(theta, true);
    const ObjectiveValue jets =
        LqrObjective(*model, task, terms, LqrGradMode::kForwardJets).Evaluate(theta, true);
    const ObjectiveValue fd = LqrObjective(*model, task, terms, LqrGradMode::kFd).Evaluate(theta, true);
    CHECK(adjoint.value == doctest::Approx(jets.value).epsilon(1e-12));
    CHECK(RelativeError(adjoint.gradient, jets.gradient) <= 1e-9);
    CHECK(RelativeError(adjoint.gradient, fd.gradient) <= 1e-6);
    const LqrObjective value_only(*model, task, terms);
    const ScalarFunction f = [&](const Eigen::VectorXd& t) { return value_only.Evaluate(t, false).value; };
    const Eigen::VectorXd dir = Eigen::Vector2d(unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    const TaylorTest taylor = TaylorRemainderTest(f, theta, adjoint.gradient, dir, 0.05, 8);
    CHECK_MESSAGE(taylor.passed, taylor.verdict);
  }
}

// The same example as a plugin (linear_point_domain.cc, built as a module like a
// researcher's): loaded, gradient-checked every way at 20 random θ and preferences as a
// registered LQR domain, and trained.
TEST_CASE("linear-point plugin: loaded as an LQR domain, gradients agree at 20 random theta, RDF trains") {
  DomainRegistry registry;
  LoadPlugin(RDFL_PLUGIN_LINEAR_POINT, registry);
  REQUIRE(registry.Family("linear-point") == DomainFamily::kLqr);
  const auto lqr = registry.CreateLqr("linear-point");
  const auto d = ViewDecisionDomain(*lqr);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::VectorXd lo = d->lower_bounds(), hi = d->upper_bounds();
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd theta(2);
    for (int i = 0; i < 2; ++i) theta(i) = lo(i) + (0.1 + 0.8 * unit(rng)) * (hi(i) - lo(i));
    const Preference w = PreferenceFromScalar(unit(rng));
    std::vector<PreferenceTerm> terms = DfTerms(w);
    if (trial % 4 == 3) terms = RdfTerms(MakeQuadrature({d->defaults().pw, 3}, &w), w, 0.5);
    INFO("trial ", trial);
    const LqrGradientCheckReport r = CheckLqrGradient(*d, terms, theta, ObjectiveOptions{}, {});
    for (const auto& line : r.log) MESSAGE(line);
    CHECK(r.ok);
    CHECK(r.has_adjoint);  // a linear truth: the adjoint is checked too
  }
  TrainSettings s = DefaultSettings(*d, Method::kRdf);
  s.restarts = 1;
  s.adam.iterations = 20;
  const TrainResult result = Train(*d, s);
  CHECK(result.improved.value_or(false));
  const Eigen::VectorXd mle = d->FitMle(3);
  CHECK(mle.allFinite());
}
