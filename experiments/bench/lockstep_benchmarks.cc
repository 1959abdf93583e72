// Lockstep solves against the present single-system path (docs/performance.md, "Lockstep
// solves"), on the systems an RDF gradient solves after each preference's fixed point on
// navigation at its default θ and P(w) grid (21 trapezoid points of uniform:0.2:1):
//   V^π:      A_w V = Π_w R_w         A_w = I − γ Π_w P*      (policy evaluation)
//   ρ:        A_wᵀ ρ = d0                                      (visitation, the same ILU(0))
//   adjoint:  Ã_wᵀ u = P_θᵀ g         Ã_w = I − γ Π_w P_θ      (its own ILU(0))
// each to 1e-13 by ILU(0)-GMRES(60) from x0 = 0 (ReuseOptions::ilu_krylov), the ILU(0)s
// included. The preferences are taken in w order in blocks of B (the last block shorter),
// so a block holds neighbouring preferences, as a chain would. The time per preference
// is the counter `per_preference` (seconds).
//
//   build/rdfl_lockstep_benchmarks [--benchmark_filter=…] [--benchmark_repetitions=3]
//
// Size 112 is 5·10⁴ state-action pairs (12 544 states); 56 is 1.25·10⁴.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <algorithm>
#include <map>
#include <memory>

#include "autodiff/implicit_gradient.h"
#include "core/domain_config.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/api/allocator.h"
#include "experiments/method/objective.h"
#include "solvers/gmres.h"
#include "solvers/ilu0.h"
#include "solvers/lockstep_gmres.h"
#include "solvers/lockstep_ilu0.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/state_system.h"

namespace {

using namespace rdfl;

// |W| of the performance targets (the domain's own default is 11 points).
constexpr int kPreferences = 21;

// Every preference's two matrices and three right-hand sides, at its exact fixed point.
struct PreferenceSystems {
  std::vector<CsrMatrix> evaluation, adjoint;
  std::vector<std::vector<double>> value_rhs, visitation_rhs, adjoint_rhs;
  int count() const { return static_cast<int>(evaluation.size()); }
};

std::vector<double> ToStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

PreferenceSystems BuildSystems(int size) {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size", std::to_string(size));
  const auto domain = DomainRegistry::Global().Create("navigation", config);
  const Problem& problem = domain->problem();
  const int m = problem.num_actions;
  const TransitionsD P = domain->model().Evaluate(domain->model().default_theta());
  const TransitionsD& P_true = domain->true_transitions();
  const StateSystem model_system(P.pattern, m), true_system(P_true.pattern, m);
  SoftBellmanPlanner planner(PlannerOptions{});
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  const Quadrature q = MakeQuadrature({domain->defaults().pw, kPreferences});
  PreferenceSystems s;
  for (const Preference& w : q.points) {
    const Eigen::VectorXd R = CombineRewards(problem.rewards, w);
    const PlannerSolution sol = planner.Solve(problem, P, R, problem.tau, nullptr, "lockstep bench");
    const PolicyEvaluation eval = evaluator.Evaluate(problem, P_true, R, sol.pi, true, "lockstep bench");
    const Eigen::VectorXd g = ReturnGradientWrtQ(eval, sol.pi, m, problem.tau);
    s.evaluation.emplace_back();
    true_system.Assemble(P_true, sol.pi, problem.gamma, &s.evaluation.back());
    s.adjoint.emplace_back();
    model_system.Assemble(P, sol.pi, problem.gamma, &s.adjoint.back());
    s.value_rhs.push_back(ToStd(ApplyPolicy(sol.pi, m, R)));
    s.visitation_rhs.push_back(ToStd(problem.start));
    s.adjoint_rhs.push_back(ToStd(MultiplyTranspose(P, g)));
  }
  return s;
}

const PreferenceSystems& Systems(int size) {
  static std::map<int, PreferenceSystems> cache;
  auto it = cache.find(size);
  if (it == cache.end()) it = cache.emplace(size, BuildSystems(size)).first;
  return it->second;
}

const GmresOptions kKrylov = ReuseOptions{}.ilu_krylov;

void Report(benchmark::State& state, int preferences, long long iterations) {
  state.counters["per_preference"] = benchmark::Counter(
      preferences, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["iterations_per_preference"] = static_cast<double>(iterations) / preferences;
}

// The present path: per preference, one ILU(0) for V^π and ρ, one for the adjoint, and
// GMRES on each system alone (what SystemSolver::SolveIlu does).
void Single(benchmark::State& state) {
  const PreferenceSystems& s = Systems(static_cast<int>(state.range(0)));
  GmresWorkspace workspace;
  Ilu0 ilu;
  long long iterations = 0;
  auto solve = [&](const CsrMatrix& A, bool transpose, const std::vector<double>& b) {
    const Preconditioner M = [&](const double* v, double* out) { ilu.Solve(v, out, transpose); };
    std::vector<double> x;
    const GmresResult r = Gmres(A, transpose, b, M, kKrylov, &x, &workspace);
    if (!r.converged) state.SkipWithError("GMRES did not converge");
    iterations += r.iterations;
  };
  for (auto _ : state) {
    iterations = 0;
    for (int k = 0; k < s.count(); ++k) {
      if (!ilu.Factorize(s.evaluation[k])) state.SkipWithError("ILU(0) failed");
      solve(s.evaluation[k], false, s.value_rhs[k]);
      solve(s.evaluation[k], true, s.visitation_rhs[k]);
      if (!ilu.Factorize(s.adjoint[k])) state.SkipWithError("ILU(0) failed");
      solve(s.adjoint[k], true, s.adjoint_rhs[k]);
    }
  }
  Report(state, s.count(), iterations);
}

// The lockstep path: the same systems, B preferences at a time (range(1) = B).
void Lockstep(benchmark::State& state) {
  const PreferenceSystems& s = Systems(static_cast<int>(state.range(0)));
  const int B = static_cast<int>(state.range(1));
  LockstepGmresWorkspace workspace;
  LockstepIlu0 ilu;
  long long iterations = 0, lane_steps = 0;  // lane_steps: B × the block's longest solve
  auto solve = [&](const LockstepSystems& A, bool transpose, const std::vector<std::vector<double>>& rhs,
                   int first, int count) {
    const std::vector<std::vector<double>> b(rhs.begin() + first, rhs.begin() + first + count);
    std::vector<std::vector<double>> x(count);
    int longest = 0;
    for (const GmresResult& r : LockstepIluGmres(A, ilu, transpose, b, kKrylov, &x, &workspace)) {
      if (!r.converged) state.SkipWithError("lockstep GMRES did not converge");
      iterations += r.iterations;
      longest = std::max(longest, r.iterations);
    }
    lane_steps += static_cast<long long>(count) * longest;
  };
  auto block = [&](const std::vector<CsrMatrix>& matrices, int first, int count) {
    std::vector<const CsrMatrix*> members;
    for (int k = first; k < first + count; ++k) members.push_back(&matrices[k]);
    return LockstepSystems::Interleave(members, "lockstep bench");
  };
  for (auto _ : state) {
    iterations = lane_steps = 0;
    for (int first = 0; first < s.count(); first += B) {
      const int count = std::min(B, s.count() - first);
      const LockstepSystems evaluation = block(s.evaluation, first, count);
      if (ilu.Factorize(evaluation) != count) state.SkipWithError("ILU(0) failed");
      solve(evaluation, false, s.value_rhs, first, count);
      solve(evaluation, true, s.visitation_rhs, first, count);
      const LockstepSystems adjoint = block(s.adjoint, first, count);
      if (ilu.Factorize(adjoint) != count) state.SkipWithError("ILU(0) failed");
      solve(adjoint, true, s.adjoint_rhs, first, count);
    }
  }
  Report(state, s.count(), iterations);
  // The share of the block's lanes doing useful work (1: all systems of a block needed
  // the same number of iterations; a finished system's lane idles until the block ends).
  state.counters["lane_use"] = static_cast<double>(iterations) / static_cast<double>(lane_steps);
}

// The sparse kernels alone, per system: y = A x, then an ILU(0) solve and a transposed one of y,
// for a block of B (range(1); 0 = the single-system kernels). These are what lockstep
// shares; GMRES's Gram–Schmidt passes over each system's basis it does not.
void Kernels(benchmark::State& state) {
  const PreferenceSystems& s = Systems(static_cast<int>(state.range(0)));
  const int B = static_cast<int>(state.range(1));
  const int n = s.evaluation[0].n;
  if (B == 0) {
    Ilu0 ilu;
    ilu.Factorize(s.evaluation[0]);
    std::vector<double> x(s.value_rhs[0]), y(n), z(n), u(n);
    for (auto _ : state) {
      Apply(s.evaluation[0], false, x.data(), y.data());
      ilu.Solve(y.data(), z.data(), false);
      ilu.Solve(y.data(), u.data(), true);
      benchmark::DoNotOptimize(z.data());
      benchmark::DoNotOptimize(u.data());
    }
    state.counters["per_system"] =
        benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    return;
  }
  std::vector<const CsrMatrix*> members;
  for (int k = 0; k < B; ++k) members.push_back(&s.evaluation[k % s.count()]);
  const LockstepSystems A = LockstepSystems::Interleave(members, "lockstep bench");
  LockstepIlu0 ilu;
  ilu.Factorize(A);
  std::vector<double> x(static_cast<std::size_t>(n) * B, 1.0), y(x.size()), z(x.size()), u(x.size());
  for (auto _ : state) {
    ApplyLockstep(A, false, x.data(), y.data());
    ilu.Solve(y.data(), z.data(), false);
    ilu.Solve(y.data(), u.data(), true);
    benchmark::DoNotOptimize(z.data());
    benchmark::DoNotOptimize(u.data());
  }
  state.counters["per_system"] =
      benchmark::Counter(B, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// What lockstep does not share: CGS2 of a new vector against j = range(2) basis vectors,
// for B = range(1) systems in turn, each with its own basis (n × 61, as GMRES(60) keeps),
// per system. With B > 1 the bases are visited round-robin, as in a lockstep step, so the
// working set is B bases instead of one.
void GramSchmidt(benchmark::State& state) {
  const int n = Systems(static_cast<int>(state.range(0))).evaluation[0].n;
  const int B = static_cast<int>(state.range(1)), j = static_cast<int>(state.range(2));
  std::vector<Eigen::MatrixXd> V(B, Eigen::MatrixXd::Random(n, kKrylov.restart + 1));
  std::vector<Eigen::VectorXd> w(B, Eigen::VectorXd::Random(n));
  Eigen::VectorXd h(j);
  for (auto _ : state) {
    for (int b = 0; b < B; ++b) {
      const auto basis = V[b].leftCols(j);
      h.noalias() = basis.transpose() * w[b];
      w[b].noalias() -= 1e-3 * (basis * h);  // scaled so that w stays of the same size
      const Eigen::VectorXd correction = basis.transpose() * w[b];
      w[b].noalias() -= 1e-3 * (basis * correction);
      benchmark::DoNotOptimize(w[b].data());
    }
  }
  state.counters["per_system"] =
      benchmark::Counter(B, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(Single)->Arg(56)->Arg(112)->Unit(benchmark::kMillisecond);
BENCHMARK(Lockstep)->ArgsProduct({{56, 112}, {1, 4, 8}})->Unit(benchmark::kMillisecond);
BENCHMARK(Kernels)->ArgsProduct({{112}, {0, 1, 2, 4, 8}})->Unit(benchmark::kMicrosecond);
BENCHMARK(GramSchmidt)->ArgsProduct({{112}, {1, 4, 8}, {13, 26}})->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  rdfl::cli::ConfigureAllocator();  // as in rdfl itself, so the times match rdfl bench's
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
