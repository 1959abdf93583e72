// Google Benchmark kernels: one DF and one RDF gradient on each built-in domain at its
// default θ, and the pieces they are made of. Run: build/rdfl_benchmarks
#include <benchmark/benchmark.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/objective.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"

namespace {

using namespace rdfl;

std::unique_ptr<Domain> Make(const std::string& name) {
  RegisterBuiltinDomains();
  return DomainRegistry::Global().Create(name);
}

std::vector<PreferenceTerm> Terms(const Domain& d, bool rdf) {
  const DomainDefaults defaults = d.defaults();
  const Preference w = ParsePreference(defaults.w_train, d.problem().num_bases(), "w");
  if (!rdf) return DfTerms(w);
  return RdfTerms(MakeQuadrature({defaults.pw, defaults.pw_points, QuadratureRule::kTrapezoid}), w, 1.0);
}

// warm = false: every evaluation starts the planners from V = 0 (a new θ far away);
// warm = true: from the previous solution (an optimiser's small steps).
void Gradient(benchmark::State& state, const std::string& domain, bool rdf, bool warm) {
  auto d = Make(domain);
  ObjectiveOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.warm_start = warm;
  DecisionObjective objective(*d, Terms(*d, rdf), options);
  const Eigen::VectorXd theta = d->model().default_theta();
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(theta, true).gradient);
  state.counters["terms"] = static_cast<double>(objective.terms().size());
  state.counters["state_actions"] = d->problem().num_rows();
}

void PlannerSolve(benchmark::State& state, const std::string& domain) {
  auto d = Make(domain);
  SoftBellmanPlanner planner(PlannerOptions{});
  const TransitionsD P = d->model().Evaluate(d->model().default_theta());
  const Eigen::VectorXd R = CombineRewards(d->problem().rewards, PreferenceFromScalar(0.8));
  int iterations = 0;
  for (auto _ : state) iterations = planner.Solve(d->problem(), P, R, d->problem().tau, nullptr, "bench").health.iterations;
  state.counters["newton_iterations"] = iterations;
}

void EvaluatePolicy(benchmark::State& state, const std::string& domain) {
  auto d = Make(domain);
  SoftBellmanPlanner planner(PlannerOptions{});
  const Eigen::VectorXd R = CombineRewards(d->true_problem().rewards, PreferenceFromScalar(0.8));
  const auto sol = planner.Solve(d->true_problem(), d->true_transitions(), R, d->problem().tau, nullptr, "bench");
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  for (auto _ : state)
    benchmark::DoNotOptimize(evaluator.Evaluate(d->true_problem(), d->true_transitions(), R, sol.pi, true, "bench").J);
}

}  // namespace

BENCHMARK_CAPTURE(Gradient, toy_df_cold, std::string("toy"), false, false)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_rdf_cold, std::string("toy"), true, false)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_df_warm, std::string("toy"), false, true)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_rdf_warm, std::string("toy"), true, true)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, ring_rdf_warm, std::string("slippery-ring"), true, true)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PlannerSolve, toy, std::string("toy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(EvaluatePolicy, toy, std::string("toy"))->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
