// Google Benchmark kernels: one DF and one RDF gradient on each built-in domain at its
// default θ, and the pieces they are made of. Run: build/rdfl_benchmarks
#include <benchmark/benchmark.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/objective.h"
#include "solvers/gmres.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/state_system.h"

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
  for (auto _ : state)
    iterations = planner.Solve(d->problem(), P, R, d->problem().tau, nullptr, "bench").health.iterations;
  state.counters["newton_iterations"] = iterations;
}

void EvaluatePolicy(benchmark::State& state, const std::string& domain) {
  auto d = Make(domain);
  SoftBellmanPlanner planner(PlannerOptions{});
  const Eigen::VectorXd R = CombineRewards(d->true_problem().rewards, PreferenceFromScalar(0.8));
  const auto sol =
      planner.Solve(d->true_problem(), d->true_transitions(), R, d->problem().tau, nullptr, "bench");
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        evaluator.Evaluate(d->true_problem(), d->true_transitions(), R, sol.pi, true, "bench").J);
}

std::unique_ptr<Domain> Navigation(int size) {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size", std::to_string(size));
  return DomainRegistry::Global().Create("navigation", config);
}

// One cold RDF (|W| = range(1)) or DF (range(1) = 0) gradient on navigation N = range(0),
// with the reuse optimisations on (range(2) = 1) or off (0).
void NavigationGradient(benchmark::State& state) {
  auto d = Navigation(static_cast<int>(state.range(0)));
  const int points = static_cast<int>(state.range(1));
  const Preference w = ParsePreference(d->defaults().w_train, 2, "w");
  const auto terms = points == 0 ? DfTerms(w) : RdfTerms(MakeQuadrature({d->defaults().pw, points}), w, 1.0);
  ObjectiveOptions options;
  options.reuse.enabled = state.range(2) != 0;
  const Eigen::VectorXd theta = d->model().default_theta();
  for (auto _ : state) {
    DecisionObjective objective(*d, terms, options);
    benchmark::DoNotOptimize(objective.Evaluate(theta, true).gradient);
  }
  state.counters["state_actions"] = d->problem().num_rows();
}

// The kernels the reuse path trades against each other: a numeric factorisation of the
// Newton Jacobian A = I − γΠP_θ (symbolic analysis reused), one triangular solve, and a
// GMRES solve of a neighbouring preference's A preconditioned with the first LU.
struct NavigationSystems {
  std::unique_ptr<Domain> d;
  CsrMatrix A, A_next;
  explicit NavigationSystems(int size) : d(Navigation(size)) {
    const TransitionsD P = d->model().Evaluate(d->model().default_theta());
    SoftBellmanPlanner planner(PlannerOptions{});
    StateSystem system(P.pattern, d->problem().num_actions);
    for (double w : {0.8, 0.84}) {
      const Eigen::VectorXd R = CombineRewards(d->problem().rewards, PreferenceFromScalar(w));
      const auto sol = planner.Solve(d->problem(), P, R, d->problem().tau, nullptr, "bench");
      system.Assemble(P, sol.pi, d->problem().gamma, w == 0.8 ? &A : &A_next);
    }
  }
};

void NavigationFactorize(benchmark::State& state) {
  NavigationSystems sys(static_cast<int>(state.range(0)));
  auto lu = MakeSparseLu(LuBackend::kUmfpack);
  lu->Factorize(sys.A, "bench");
  for (auto _ : state) lu->Factorize(sys.A, "bench");
  state.counters["lu_nnz"] = static_cast<double>(lu->stats().lu_nnz);
}

void NavigationTriangularSolve(benchmark::State& state) {
  NavigationSystems sys(static_cast<int>(state.range(0)));
  auto lu = MakeSparseLu(LuBackend::kUmfpack);
  lu->Factorize(sys.A, "bench");
  std::vector<double> b(sys.A.n, 1.0), x(sys.A.n);
  for (auto _ : state) lu->SolveRaw(b.data(), x.data(), false);
}

void NavigationPreconditionedGmres(benchmark::State& state) {
  NavigationSystems sys(static_cast<int>(state.range(0)));
  auto lu = MakeSparseLu(LuBackend::kUmfpack);
  lu->Factorize(sys.A, "bench");
  const Preconditioner M = [&](const double* v, double* out) { lu->SolveRaw(v, out, false); };
  std::vector<double> b(sys.A.n, 1.0), x;
  int iterations = 0;
  for (auto _ : state) {
    x.clear();
    iterations = Gmres(sys.A_next, false, b, M, GmresOptions{1e-13, 100, 30}, &x).iterations;
  }
  state.counters["iterations"] = iterations;
}

}  // namespace

BENCHMARK(NavigationGradient)
    ->Args({56, 0, 1})
    ->Args({56, 21, 1})
    ->Args({56, 21, 0})
    ->Args({112, 0, 1})
    ->Args({112, 21, 1})
    ->Args({112, 21, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(NavigationFactorize)->Arg(56)->Arg(112)->Arg(224)->Unit(benchmark::kMillisecond);
BENCHMARK(NavigationTriangularSolve)->Arg(56)->Arg(112)->Arg(224)->Unit(benchmark::kMillisecond);
BENCHMARK(NavigationPreconditionedGmres)->Arg(56)->Arg(112)->Arg(224)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(Gradient, toy_df_cold, std::string("toy"), false, false)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_rdf_cold, std::string("toy"), true, false)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_df_warm, std::string("toy"), false, true)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, toy_rdf_warm, std::string("toy"), true, true)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Gradient, ring_rdf_warm, std::string("slippery-ring"), true, true)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(PlannerSolve, toy, std::string("toy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(EvaluatePolicy, toy, std::string("toy"))->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
