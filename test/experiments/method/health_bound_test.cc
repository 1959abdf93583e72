// Does the gradient's health record bound its real error? Random small file-domain MDPs
// over γ = 1 − 10^-k (k = 1 … 10), τ at both ends of --tau's range and 1, every LU backend and
// the reuse path, each gradient compared with a 50-digit reference
// (test/fixtures/high_precision_reference.h). The promise (docs/reliability.md): the estimated
// relative error bounds the real one, or precision_ok is false, or the call is refused
// (NumericalError). RDFL_HEALTH_TABLE=1 prints the table of docs/math.md (the worst case of
// each γ, τ and solver), RDFL_HEALTH_TABLE=cases every case; RDFL_HEALTH_PROBLEMS=N sets the
// number of random problems (default 3; docs/math.md's table used 20).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "core/error.h"
#include "core/preference.h"
#include "domains/file/file_domain.h"
#include "experiments/method/objective.h"
#include "test/fixtures/high_precision_reference.h"

namespace rdfl {
namespace {

MatrixMarket ToMatrixMarket(const Eigen::MatrixXd& x) {
  MatrixMarket mm;
  mm.rows = static_cast<int>(x.rows());
  mm.cols = static_cast<int>(x.cols());
  for (int i = 0; i < mm.rows; ++i)
    for (int j = 0; j < mm.cols; ++j)
      if (x(i, j) != 0.0) mm.entries.emplace_back(i, j, x(i, j));
  return mm;
}

// A random row-stochastic (n·m) × n matrix: each row on a random support of 1 … n
// states; with `sticky`, most mass stays in the row's own state (slow mixing).
Eigen::MatrixXd RandomKernel(int n, int m, bool sticky, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * m, n);
  for (int s = 0; s < n; ++s)
    for (int a = 0; a < m; ++a) {
      const int row = s * m + a;
      for (int t = 0; t < n; ++t)
        if (t == s || u(rng) < 0.5) K(row, t) = u(rng);
      if (sticky) K(row, s) += 20.0;
      K.row(row) /= K.row(row).sum();
    }
  return K;
}

struct RandomCase {
  FileDomainInput input;
  test::DenseMdp dense;
  Eigen::VectorXd theta;
  Preference w;
};

RandomCase MakeCase(int index, double gamma, double tau) {
  std::mt19937_64 rng(1000 + index);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 3 + index % 4, m = 2, kernels = 2 + index % 2;
  const bool sticky = index % 3 == 2;
  RandomCase c;
  FileDomainInput& in = c.input;
  in.problem_name = "random problem";
  in.n = n;
  in.m = m;
  in.gamma = gamma;
  in.tau = tau;
  c.dense.n = n;
  c.dense.m = m;
  c.dense.gamma = gamma;
  c.dense.tau = tau;
  c.dense.P_true = RandomKernel(n, m, sticky, rng);
  in.P_true = {"P_true", ToMatrixMarket(c.dense.P_true)};
  for (int j = 0; j < kernels; ++j) {
    c.dense.kernels.push_back(RandomKernel(n, m, sticky, rng));
    in.kernels.push_back({Cat("K_", j), ToMatrixMarket(c.dense.kernels.back())});
  }
  Eigen::MatrixXd rewards(n * m, 2);
  for (int e = 0; e < n * m; ++e) rewards.row(e) << u(rng), u(rng);
  in.rewards = {"rewards", ToMatrixMarket(rewards)};
  in.rewards_label = "rewards";
  c.dense.d0 = Eigen::VectorXd::Zero(n);
  c.dense.d0[0] = 1.0;
  in.d0 = {"d0", ToMatrixMarket(c.dense.d0)};
  c.w = PreferenceFromScalar(0.25 + 0.5 * u(rng));
  c.dense.R = CombineRewards(rewards, c.w);
  c.theta = Eigen::VectorXd(kernels);
  for (int j = 0; j < kernels; ++j) c.theta[j] = -2.0 + 4.0 * u(rng);
  return c;
}

struct Solver {
  const char* name;
  LuBackend lu;
  bool reuse;
};
constexpr Solver kSolvers[] = {{"umfpack", LuBackend::kUmfpack, false},
                               {"klu", LuBackend::kKlu, false},
                               {"eigen", LuBackend::kEigen, false},
                               {"reuse (GMRES)", LuBackend::kUmfpack, true}};

struct Outcome {
  double true_error = 0.0, estimate = 0.0;
  GradientHealth health;
  bool precision_ok = false, refused = false;
  std::string refusal;
};

Outcome Measure(const RandomCase& c, const test::ReferenceGradient& reference, const Solver& solver) {
  const FileDomain domain(c.input);
  ObjectiveOptions options;
  options.planner.lu = solver.lu;
  options.reuse.enabled = solver.reuse;
  DecisionObjective objective(domain, DfTerms(c.w), options);
  Outcome out;
  try {
    const ObjectiveValue v = objective.Evaluate(c.theta, true);
    const double scale = reference.gradient.cwiseAbs().maxCoeff();
    out.true_error = (v.gradient - reference.gradient).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
    out.estimate = v.health.EstimatedRelativeError();
    out.precision_ok = v.health.PrecisionOk();
    out.health = v.health;
  } catch (const NumericalError& e) {
    out.refused = true;
    out.refusal = e.what();
  }
  return out;
}

int ProblemCount() {
  const char* text = std::getenv("RDFL_HEALTH_PROBLEMS");
  return text ? std::max(1, std::atoi(text)) : 3;
}

}  // namespace

TEST_CASE("health: the estimated error bounds the real one, or precision_ok is false, or refused") {
  const char* table = std::getenv("RDFL_HEALTH_TABLE");
  const bool print = table != nullptr, print_cases = print && std::string(table) == "cases";
  const int problems = ProblemCount();
  int judged = 0, bounded = 0, flagged = 0, refused = 0, missed_by_cancellation_alone = 0;
  if (print)
    std::printf("| 1 − γ | τ | solver | largest true error | its estimate | ok / not ok / refused |\n");
  for (int k = 1; k <= 10; ++k) {
    const double gamma = 1.0 - std::pow(10.0, -k);
    for (double tau : {ObjectiveOptions::kMinTau, 1.0, ObjectiveOptions::kMaxTau}) {
      struct Worst {
        double true_error = -1.0, estimate = 0.0;
        int ok = 0, not_ok = 0, refused = 0;
      } worst[std::size(kSolvers)];
      for (int p = 0; p < problems; ++p) {
        const RandomCase c = MakeCase(p, gamma, tau);
        const test::ReferenceGradient reference = test::HighPrecisionDfGradient(c.dense, c.theta);
        for (std::size_t s = 0; s < std::size(kSolvers); ++s) {
          const Solver& solver = kSolvers[s];
          const Outcome o = Measure(c, reference, solver);
          Worst& w = worst[s];
          (o.refused ? w.refused : o.precision_ok ? w.ok : w.not_ok)++;
          if (!o.refused && o.true_error > w.true_error) {
            w.true_error = o.true_error;
            w.estimate = o.estimate;
          }
          // The estimate before issue 31 had the first two terms only (docs/math.md).
          const double eps = std::numeric_limits<double>::epsilon();
          const double cancellation_alone =
              o.health.max_adjoint_relative_residual +
              eps * std::max(o.health.max_adjoint_cancellation, o.health.max_value_offset);
          if (!o.refused && cancellation_alone <= GradientHealth::kMaxRelativeError &&
              o.true_error > cancellation_alone)
            ++missed_by_cancellation_alone;
          ++judged;
          if (o.refused)
            ++refused;
          else if (!o.precision_ok)
            ++flagged;
          else if (o.true_error <= o.estimate)
            ++bounded;
          if (print_cases)
            std::printf(
                "k=%d tau=%g problem=%d %-14s true=%.2e estimate=%.2e kappa=%.1e offset=%.1e cancel=%.1e "
                "adjres=%.1e planres=%.1e %s\n",
                k, tau, p, solver.name, o.true_error, o.estimate, o.health.max_condition,
                o.health.max_value_offset, o.health.max_adjoint_cancellation,
                o.health.max_adjoint_relative_residual, o.health.max_planner_residual,
                o.refused        ? ("refused: " + o.refusal).c_str()
                : o.precision_ok ? "precision_ok"
                                 : "precision_ok=false");
          INFO("1 - gamma = 1e-", k, ", tau = ", tau, ", problem ", p, ", ", solver.name, ": true error ",
               o.true_error, ", estimate ", o.estimate);
          CHECK((o.refused || !o.precision_ok || o.true_error <= o.estimate));
        }
      }
      if (print)
        for (std::size_t s = 0; s < std::size(kSolvers); ++s)
          std::printf("| 1e-%d | %g | %s | %.1e | %.1e | %d / %d / %d |\n", k, tau, kSolvers[s].name,
                      std::max(worst[s].true_error, 0.0), worst[s].estimate, worst[s].ok, worst[s].not_ok,
                      worst[s].refused);
    }
  }
  if (print)
    std::printf(
        "%d cases: %d bounded, %d precision_ok=false, %d refused; the cancellation terms alone would "
        "have missed %d\n",
        judged, bounded, flagged, refused, missed_by_cancellation_alone);
}

}  // namespace rdfl

namespace rdfl {

TEST_CASE("health: a gradient beyond double precision says so, naming the system, gamma and kappa") {
  // 1 − γ = 1e-10 with τ = 1000: V is a common offset τ log 2 / (1 − γ) ~ 7e12 over a spread
  // of O(1), in a system with κ ~ 2e10: no digit of the gradient survives (measured: 1e-2
  // relative error against the 50-digit reference, docs/reliability.md).
  const RandomCase c = MakeCase(0, 1.0 - 1e-10, ObjectiveOptions::kMaxTau);
  const FileDomain domain(c.input);
  DecisionObjective objective(domain, DfTerms(c.w), ObjectiveOptions{});
  const ObjectiveValue v = objective.Evaluate(c.theta, true);
  const std::string& message = v.health.precision_cause;
  INFO(message);
  CHECK_FALSE(v.health.PrecisionOk());
  CHECK(message.find("condition number") != std::string::npos);
  CHECK(message.find("γ = ") != std::string::npos);
  // A healthy gradient carries no cause.
  const RandomCase easy = MakeCase(0, 0.9, 1.0);
  const FileDomain easy_domain(easy.input);
  DecisionObjective easy_objective(easy_domain, DfTerms(easy.w), ObjectiveOptions{});
  const ObjectiveValue e = easy_objective.Evaluate(easy.theta, true);
  CHECK(e.health.PrecisionOk());
  CHECK(e.health.precision_cause.empty());
}

}  // namespace rdfl
