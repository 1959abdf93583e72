// Google Benchmark kernels of the soft-LQR family (docs/performance.md, "Soft LQR"):
// one RDF gradient (|W| = 21 quadrature points + the λ term) at state dimension 8,
// control dimension 2, horizon 50, one thread, by the adjoint and by forward Jets, for
// model classes of p parameters (p affine directions; p = 88 is every entry of A, B, c),
// to find the p where the adjoint wins. Run: build/rdfl_lqr_benchmarks
#include <benchmark/benchmark.h>

#include <random>

#include "autodiff/lqr_gradient.h"
#include "core/affine_linear_gaussian_model.h"
#include "core/pw_spec.h"
#include "experiments/method/lqr_objective.h"

namespace {

using namespace rdfl;

constexpr int kStates = 8, kControls = 2, kHorizon = 50, kPoints = 21;

Eigen::MatrixXd Random(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = scale * normal(rng);
  return M;
}

LinearGaussian<double> Nominal(std::mt19937_64& rng) {
  LinearGaussian<double> s;
  s.A = 0.8 * Eigen::MatrixXd::Identity(kStates, kStates) + Random(kStates, kStates, rng, 0.1);
  s.B = Random(kStates, kControls, rng, 0.5);
  s.c = Random(kStates, 1, rng, 0.1);
  s.Sigma = 0.01 * Eigen::MatrixXd::Identity(kStates, kStates);
  return s;
}

// p = 88: θ = every entry; otherwise p random directions around the nominal system.
AffineLinearGaussianModel Model(int p) {
  std::mt19937_64 rng(1);
  const LinearGaussian<double> nominal = Nominal(rng);
  if (p == kStates * kStates + kStates * kControls + kStates)
    return AffineLinearGaussianModel::AllEntries(nominal);
  std::vector<AffineDirection> directions;
  for (int i = 0; i < p; ++i)
    directions.push_back({Random(kStates, kStates, rng, 0.01), Random(kStates, kControls, rng, 0.01),
                          Random(kStates, 1, rng, 0.01)});
  return AffineLinearGaussianModel(nominal, std::move(directions), Eigen::VectorXd::Zero(p));
}

LqrTask Task(int horizon) {
  std::mt19937_64 rng(1);
  LqrTask task;
  const int N = kStates + kControls;
  for (double target : {1.0, -0.5}) {
    Eigen::VectorXd diag = Eigen::VectorXd::Constant(N, target > 0 ? 0.2 : 1.5);  // control weights
    diag.head(kStates).setConstant(target > 0 ? 1.0 : 0.3);
    Eigen::VectorXd z = Eigen::VectorXd::Zero(N);
    z.head(kStates).setConstant(target);
    task.bases.push_back({diag.asDiagonal(), diag.asDiagonal() * z, -0.5 * z.dot(diag.asDiagonal() * z)});
  }
  task.planner.tau = 0.3;
  task.planner.gamma = 0.97;
  task.planner.horizon = horizon;
  LinearGaussian<double> truth = Nominal(rng);
  truth.A += Random(kStates, kStates, rng, 0.03);
  truth.B += Random(kStates, kControls, rng, 0.05);
  task.deployment = {
      truth,
      {Eigen::VectorXd::Constant(kStates, 0.2), 0.04 * Eigen::MatrixXd::Identity(kStates, kStates)},
      0.97,
      PolicyKind::kSoft};
  return task;
}

// range(0) = p, range(1) = 1 for the adjoint, 0 for forward Jets; range(2) = horizon (0: DARE).
void RdfGradient(benchmark::State& state) {
  const int p = static_cast<int>(state.range(0));
  const LqrGradMode mode = state.range(1) ? LqrGradMode::kAdjoint : LqrGradMode::kForwardJets;
  const AffineLinearGaussianModel model = Model(p);
  const auto terms = RdfTerms(MakeQuadrature({"uniform:0.5:1", kPoints}), PreferenceFromScalar(0.75), 1.0);
  const LqrObjective objective(model, Task(static_cast<int>(state.range(2))), terms, mode);
  const Eigen::VectorXd theta = model.default_theta();
  int passes = 0;
  for (auto _ : state) {
    const ObjectiveValue v = objective.Evaluate(theta, true);
    passes = v.health.jet_passes;
    benchmark::DoNotOptimize(v.gradient);
  }
  state.counters["terms"] = static_cast<double>(terms.size());
  state.counters["params"] = p;
  state.counters["jet_passes"] = passes;
}

void Args(benchmark::internal::Benchmark* b) {
  for (int adjoint : {1, 0})
    for (int p : {1, 4, 8, 16, 24, 32, 88}) b->Args({p, adjoint, kHorizon});
  b->Args({88, 1, 0});  // the discounted DARE by the IFT
  b->Unit(benchmark::kMillisecond);
}

// The pieces of one term's adjoint gradient (p = 88, H = 50): plan, deploy with the
// gain adjoint, reverse sweep.
struct OneTerm {
  AffineLinearGaussianModel model = Model(kStates * kStates + kStates * kControls + kStates);
  LqrTask task = Task(kHorizon);
  LinearGaussian<double> system = model.Evaluate(model.default_theta());
  QuadraticReward reward = CombineQuadraticRewards(task.bases, PreferenceFromScalar(0.75));
};

void Plan(benchmark::State& state) {
  const OneTerm one;
  for (auto _ : state)
    benchmark::DoNotOptimize(PlanSoftLqr<double>(one.system, one.reward, one.task.planner, "b"));
  state.SetLabel("one term");
}

void DeployWithGainAdjoint(benchmark::State& state) {
  const OneTerm one;
  const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(one.system, one.reward, one.task.planner, "b");
  GainAdjoint gains;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        ExactReturnWithGainAdjoint(policy, one.reward, one.task.deployment, "b", &gains));
}

void ReverseSweep(benchmark::State& state) {
  const OneTerm one;
  const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(one.system, one.reward, one.task.planner, "b");
  GainAdjoint gains;
  ExactReturnWithGainAdjoint(policy, one.reward, one.task.deployment, "b", &gains);
  for (auto _ : state) {
    LinearGaussianAdjoint bar = LinearGaussianAdjoint::Zero(kStates, kControls);
    benchmark::DoNotOptimize(PolicyAdjoint(one.system, policy, one.task.planner, gains, &bar));
  }
}

}  // namespace

BENCHMARK(Plan)->Unit(benchmark::kMicrosecond);
BENCHMARK(DeployWithGainAdjoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReverseSweep)->Unit(benchmark::kMicrosecond);
BENCHMARK(RdfGradient)->Apply(Args);
BENCHMARK_MAIN();
