// The exact hypervolume (experiments/method/mo_metrics.h) on n mutually non-dominated
// points of the positive unit sphere in K objectives, the hard case for WFG (no point's
// limit set empties), at the sizes of the benchmark domains' CCSs (fruit-tree: K = 6,
// 32–128 entries). docs/performance.md, "Hypervolume":
//   build/rdfl_hypervolume_benchmarks --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "experiments/method/mo_metrics.h"

namespace {

std::vector<Eigen::VectorXd> SpherePoints(int K, int n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01;
  std::vector<Eigen::VectorXd> points;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd p(K);
    for (int k = 0; k < K; ++k) p[k] = std::abs(n01(rng));
    points.push_back(p.normalized());
  }
  return points;
}

void Hypervolume(benchmark::State& state) {
  const int K = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  const std::vector<Eigen::VectorXd> points = SpherePoints(K, n);
  const Eigen::VectorXd reference = Eigen::VectorXd::Zero(K);
  for (auto _ : state) benchmark::DoNotOptimize(rdfl::Hypervolume(points, reference));
}

}  // namespace

BENCHMARK(Hypervolume)->ArgsProduct({{2, 3, 4, 6}, {32, 128}})->Args({6, 256})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
