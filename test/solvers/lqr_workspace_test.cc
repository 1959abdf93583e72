// The soft-LQR double sweeps run on stack workspaces up to n + m = kSmallDim and on
// dynamic ones above (solvers/small_matrix.h). Both paths must give the adjoint gradient
// that forward Jets give; soft_lqr_test.cc covers small systems, this the large path and
// the boundary.
#include <doctest/doctest.h>

#include <random>

#include "autodiff/finite_difference.h"
#include "core/affine_linear_gaussian_model.h"
#include "experiments/method/lqr_objective.h"
#include "solvers/small_matrix.h"

using namespace rdfl;

namespace {

Eigen::MatrixXd Normal(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = scale * normal(rng);
  return M;
}

void CheckAdjointMatchesJets(int n, int m, int horizon) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(100 * n + m));
  const int N = n + m;
  LinearGaussian<double> nominal{0.8 * Eigen::MatrixXd::Identity(n, n) + Normal(n, n, rng, 0.05),
                                 Normal(n, m, rng, 0.4), Normal(n, 1, rng, 0.1),
                                 0.01 * Eigen::MatrixXd::Identity(n, n)};
  std::vector<AffineDirection> directions;
  for (int i = 0; i < 3; ++i)
    directions.push_back({Normal(n, n, rng, 0.02), Normal(n, m, rng, 0.02), Normal(n, 1, rng, 0.02)});
  const AffineLinearGaussianModel model(nominal, directions, Eigen::VectorXd::Zero(3));
  LqrTask task;
  for (double target : {1.0, -0.5}) {
    Eigen::VectorXd diag = Eigen::VectorXd::Constant(N, target > 0 ? 0.3 : 1.2);
    diag.head(n).setConstant(target > 0 ? 1.0 : 0.4);
    const Eigen::VectorXd z = Eigen::VectorXd::Constant(N, target);
    task.bases.push_back({diag.asDiagonal(), diag.asDiagonal() * z, -0.5 * z.dot(diag.asDiagonal() * z)});
  }
  task.planner.tau = 0.2;
  task.planner.gamma = 0.95;
  task.planner.horizon = horizon;
  LinearGaussian<double> truth = nominal;
  truth.A += Normal(n, n, rng, 0.03);
  task.deployment = {truth,
                     {Eigen::VectorXd::Constant(n, 0.2), 0.04 * Eigen::MatrixXd::Identity(n, n)},
                     0.95,
                     PolicyKind::kSoft};
  const std::vector<PreferenceTerm> terms = DfTerms(PreferenceFromScalar(0.7));
  const Eigen::VectorXd theta = Normal(3, 1, rng, 0.3);
  const ObjectiveValue adjoint =
      LqrObjective(model, task, terms, LqrGradMode::kAdjoint).Evaluate(theta, true);
  const ObjectiveValue jets =
      LqrObjective(model, task, terms, LqrGradMode::kForwardJets).Evaluate(theta, true);
  CHECK(adjoint.value == doctest::Approx(jets.value).epsilon(1e-12));
  CHECK(RelativeError(adjoint.gradient, jets.gradient) <= 1e-9);
}

}  // namespace

TEST_CASE("soft LQR workspaces: the adjoint equals forward Jets on both sides of kSmallDim") {
  for (int horizon : {5, 0}) {
    CAPTURE(horizon);
    CheckAdjointMatchesJets(kSmallDim - 2, 2, horizon);  // n + m = kSmallDim: stack workspaces
    CheckAdjointMatchesJets(kSmallDim - 3, 4, horizon);  // n + m = kSmallDim + 1: dynamic
    CheckAdjointMatchesJets(kSmallDim + 4, 3, horizon);  // well above
  }
}
