// How much could reusing work between neighbouring preferences save, at best?
//
// Along the chain w_1 … w_K of an RDF objective every preference must solve three
// linear systems of its own after its fixed point (math.md, "The implicit gradient"):
//   V^π:      A_w V = r_π            A_w = I − γ Π_w P*      (policy evaluation)
//   ρ:        A_wᵀ ρ = d0                                      (visitation)
//   adjoint:  Ã_wᵀ u = P_θᵀ g        Ã_w = I − γ Π_w P_θ      (∂J/∂Q pulled back)
// This program counts the GMRES iterations that reach the reuse path's tolerance (1e-13
// relative) for each of them under progressively stronger *oracles* of reuse, each
// handed information no real solver has for free:
//   cold       x0 = 0, ILU(0) of the system's own matrix (the DF gradient's situation)
//   neighbour  x0 = the neighbouring preference's exact solution
//   secant     x0 = x_{i−1} + α (x_{i−1} − x_{i−2})  (the reuse path's predictor)
//   recycle    minimal residual over x0 + span(x_{i−1…i−4}, the neighbour's whole
//              preconditioned Krylov basis) + the new Krylov space: an upper bound on
//              what GCRO-DR-style recycling of the neighbour's subspace can do
//   +eigen     recycle plus the 20 exact eigenvectors of the preconditioned operator
//              nearest 0 (dense; only for n ≤ --max-dense): ideal deflation
//   nearby-LU  the exact LU of the neighbour's matrix as preconditioner, secant x0
// The fixed points themselves (Newton) are taken as free. What it prints bounds the
// RDF/DF ratio that reuse between preferences can reach (docs/performance.md).
//
//   build/rdfl_reuse_bound [--size N] [--pw SPEC] [--pw-points K] [--max-dense D] [--tolerance T]
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/domain_config.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/preference.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/cli/allocator.h"
#include "experiments/objective.h"
#include "solvers/gmres.h"
#include "solvers/ilu0.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"

namespace {

using namespace rdfl;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using Op = std::function<void(const Vec&, Vec*)>;

double g_tolerance = 1e-13;  // ReuseOptions::krylov.tolerance; --tolerance sets both
constexpr int kMaxIterations = 200;

struct KrylovRun {
  int iterations = 0;
  double initial_residual = 1.0;  // ‖r0‖ / ‖b‖ after the start and the recycled space
  double true_residual = 0.0;  // ‖b − op x‖ / ‖b‖ of the returned x (a check of the count)
  Mat directions;              // the preconditioned Krylov directions M⁻¹ v_j (solution space)
  Vec x;
  double seconds = 0.0;
};

// Minimal-residual solve over x0 + span(W) + M⁻¹ K_j((I − QQᵀ) op M⁻¹, r0) where A·W = Q R
// (GCRO with a fixed recycled space W, de Sturler 1999): unpreconditioned residual,
// CGS2 against Q and the Arnoldi basis, Givens rotations. With W empty it is plain
// right-preconditioned GMRES without restarts.
KrylovRun AugmentedGmres(const Op& op, const Op& precondition, const Vec& b, const Vec& x0, const Mat& W) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = b.size();
  const double bnorm = b.norm();
  Vec r = b, tmp(n);
  if (x0.size()) {
    op(x0, &tmp);
    r -= tmp;
  }
  // Wo: an orthonormal basis of span(W) (so that op(Wo) is as well conditioned as op);
  // Q: an orthonormal basis of op(Wo); Wq: the matching combinations of Wo (op Wq = Q).
  Mat Wo(n, W.cols());
  int width = 0;
  for (Eigen::Index k = 0; k < W.cols(); ++k) {
    Vec w = W.col(k);
    const double before = w.norm();
    for (int pass = 0; pass < 2; ++pass) w -= Wo.leftCols(width) * (Wo.leftCols(width).transpose() * w);
    if (w.norm() > 1e-12 * before) Wo.col(width++) = w / w.norm();
  }
  Mat Q(n, width), Wq(n, width);
  int rank = 0;
  for (int k = 0; k < width; ++k) {
    Vec c(n), w = Wo.col(k);
    op(w, &c);
    const double before = c.norm();
    for (int pass = 0; pass < 2; ++pass) {
      const Vec h = Q.leftCols(rank).transpose() * c;
      c -= Q.leftCols(rank) * h;
      w -= Wq.leftCols(rank) * h;
    }
    const double after = c.norm();
    if (!(after > 1e-10 * before)) continue;  // dependent on the columns already kept
    Q.col(rank) = c / after;
    Wq.col(rank) = w / after;
    ++rank;
  }
  const auto Qr = Q.leftCols(rank);
  const Vec c0 = Qr.transpose() * r;
  r -= Qr * c0;
  KrylovRun run;
  Vec x = x0.size() ? x0 : Vec::Zero(n);
  x += Wq.leftCols(rank) * c0;
  Mat V(n, kMaxIterations + 1), Z(n, kMaxIterations), H = Mat::Zero(kMaxIterations + 1, kMaxIterations);
  Mat E = Mat::Zero(rank, kMaxIterations);  // Qᵀ op M⁻¹ v_j
  Vec cs(kMaxIterations), sn(kMaxIterations), g = Vec::Zero(kMaxIterations + 1);
  const double beta = r.norm();
  run.initial_residual = beta / bnorm;
  int j = 0;
  if (beta > g_tolerance * bnorm) {
    V.col(0) = r / beta;
    g[0] = beta;
    for (; j < kMaxIterations;) {
      Vec z(n), w(n);
      precondition(V.col(j), &z);
      Z.col(j) = z;
      op(z, &w);
      for (int pass = 0; pass < 2; ++pass) {
        const Vec e = Qr.transpose() * w;
        w -= Qr * e;
        E.col(j) += e;
        const Vec h = V.leftCols(j + 1).transpose() * w;
        w -= V.leftCols(j + 1) * h;
        H.col(j).head(j + 1) += h;
      }
      H(j + 1, j) = w.norm();
      V.col(j + 1) = w / H(j + 1, j);
      for (int i = 0; i < j; ++i) {  // earlier rotations, then a new one for row j + 1
        const double t = cs[i] * H(i, j) + sn[i] * H(i + 1, j);
        H(i + 1, j) = -sn[i] * H(i, j) + cs[i] * H(i + 1, j);
        H(i, j) = t;
      }
      const double d = std::hypot(H(j, j), H(j + 1, j));
      cs[j] = H(j, j) / d;
      sn[j] = H(j + 1, j) / d;
      H(j, j) = d;
      H(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      ++j;
      if (std::abs(g[j]) <= g_tolerance * bnorm) break;
    }
  }
  if (j > 0) {
    const Vec y = H.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    x += Z.leftCols(j) * y;
    x -= Wq.leftCols(rank) * (E.leftCols(j) * y);  // the Q component of op M⁻¹ V y
  }
  op(x, &tmp);
  run.iterations = j;
  run.true_residual = (b - tmp).norm() / bnorm;
  run.directions = Z.leftCols(j);
  run.x = x;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

// One linear system of one preference: op(A) x = b, op = A or Aᵀ.
struct System {
  CsrMatrix A;
  bool transpose = false;
  Vec b;
};

Op Apply(const System& s) {
  return [&s](const Vec& x, Vec* y) {
    y->resize(x.size());
    rdfl::Apply(s.A, s.transpose, x.data(), y->data());
  };
}

// The 20 eigenvectors of op(A)·M⁻¹ nearest 0, mapped to the solution space (M⁻¹ y),
// real and imaginary parts as separate columns.
Mat DeflationVectors(const System& s, const Op& precondition, int count) {
  const int n = s.A.n;
  Mat B(n, n);
  Vec e = Vec::Zero(n), z(n), w(n);
  const Op op = Apply(s);
  for (int k = 0; k < n; ++k) {
    e[k] = 1.0;
    precondition(e, &z);
    op(z, &w);
    B.col(k) = w;
    e[k] = 0.0;
  }
  Eigen::EigenSolver<Mat> eig(B);
  std::vector<int> order(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(eig.eigenvalues()[a]) < std::abs(eig.eigenvalues()[b]); });
  Mat out(n, 2 * count);
  int cols = 0;
  for (int k = 0; k < count; ++k) {
    const Eigen::VectorXcd y = eig.eigenvectors().col(order[k]);
    for (const Vec& part : {Vec(y.real()), Vec(y.imag())}) {
      if (part.norm() < 1e-12) continue;
      precondition(part, &z);
      out.col(cols++) = z;
    }
  }
  return out.leftCols(cols);
}

std::string Flag(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; i += 2)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

int IntFlag(int argc, char** argv, const std::string& name, int fallback, int lo, int hi) {
  const std::string text = Flag(argc, argv, name, std::to_string(fallback));
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < lo || value > hi)
    throw InputError(Cat(name, ": must be an integer in [", lo, ", ", hi, "] (got '", text, "')"));
  return static_cast<int>(value);
}

}  // namespace

int main(int argc, char** argv) try {
  rdfl::cli::ConfigureAllocator();  // as in rdfl itself, so the DF and RDF times match rdfl bench
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if ((a != "--size" && a != "--pw-points" && a != "--pw" && a != "--max-dense" && a != "--tolerance") ||
        i + 1 >= argc)
      throw InputError(Cat("rdfl_reuse_bound: unknown or incomplete flag '", a,
                           "' (accepted: --size N, --pw SPEC, --pw-points K, --max-dense D, --tolerance T)"));
  }
  g_tolerance = ParseDouble(Flag(argc, argv, "--tolerance", "1e-13"), "--tolerance");
  if (!(g_tolerance >= 1e-15 && g_tolerance <= 1e-7))
    throw InputError(Cat("--tolerance: must be in [1e-15, 1e-7] (got ", g_tolerance, ")"));
  const int size = IntFlag(argc, argv, "--size", 32, 4, 500), points = IntFlag(argc, argv, "--pw-points", 21, 5, 1000);
  const int max_dense = IntFlag(argc, argv, "--max-dense", 1200, 0, 10000);
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size=" + std::to_string(size));
  const auto domain = DomainRegistry::Global().Create("navigation", config);
  const Problem& problem = domain->problem();
  const int n = problem.num_states, m = problem.num_actions;
  const double tau = problem.tau, gamma = problem.gamma;
  const Eigen::VectorXd theta = domain->model().default_theta();
  const TransitionsD P = domain->model().Evaluate(theta);
  const TransitionsD& P_true = domain->true_transitions();
  const DomainDefaults defaults = domain->defaults();
  const Preference w_train = ParsePreference(defaults.w_train, problem.num_bases(), "w_train");
  const Quadrature q = MakeQuadrature({Flag(argc, argv, "--pw", defaults.pw), points, QuadratureRule::kTrapezoid});

  // The DF and RDF gradients as rdfl computes them (ILU(0) reuse path, one thread), the
  // fastest of three fresh objectives each, as `rdfl bench --repeat 3` measures them.
  ObjectiveOptions options;
  options.reuse.krylov.tolerance = g_tolerance;
  options.Validate();
  auto fastest = [&](const std::vector<PreferenceTerm>& terms) {
    ObjectiveValue best;
    for (int r = 0; r < 3; ++r) {
      ObjectiveValue v = DecisionObjective(*domain, terms, options).Evaluate(theta, true);
      if (r == 0 || v.profile.wall_seconds < best.profile.wall_seconds) best = std::move(v);
    }
    return best;
  };
  const ObjectiveValue df = fastest(DfTerms(w_train));
  const ObjectiveValue rdf = fastest(RdfTerms(q, w_train, 1.0));
  // rdfl's cost of one ILU(0)-GMRES iteration (preconditioner included) in this RDF gradient.
  const double iteration_seconds = rdf.profile.solve_seconds / std::max(1, rdf.profile.krylov_iterations);

  // Every preference's three systems, at its exact fixed point.
  StateSystem model_system(P.pattern, m), true_system(P_true.pattern, m);
  SoftBellmanPlanner planner(PlannerOptions{});
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  const char* kNames[3] = {"V_pi", "rho", "adjoint"};
  std::vector<std::array<System, 3>> chain;
  for (const Preference& w : q.points) {
    const Vec R = CombineRewards(problem.rewards, w);
    const PlannerSolution sol = planner.Solve(problem, P, R, tau, nullptr, "reuse_bound");
    const PolicyEvaluation eval = evaluator.Evaluate(problem, P_true, R, sol.pi, true, "reuse_bound");
    const Vec g = ReturnGradientWrtQ(eval, sol.pi, m, tau);
    std::array<System, 3> s;
    true_system.Assemble(P_true, sol.pi, gamma, &s[0].A);
    s[0].b = ApplyPolicy(sol.pi, m, R);
    s[1].A = s[0].A;
    s[1].transpose = true;
    s[1].b = problem.start;
    model_system.Assemble(P, sol.pi, gamma, &s[2].A);
    s[2].transpose = true;
    s[2].b = MultiplyTranspose(P, g);
    chain.push_back(std::move(s));
  }

  const char* kStrategies[] = {"cold", "neighbour", "secant", "recycle", "+eigen", "nearby-LU"};
  constexpr int kNumStrategies = 6;
  const bool dense = n <= max_dense;
  std::map<std::pair<int, int>, double> total;  // (system, strategy) → iterations summed over the chain
  std::map<std::pair<int, int>, double> log_r0;  // (system, strategy) → Σ log10 ‖r0‖/‖b‖
  std::map<int, double> seconds, iterations;      // strategy → summed over every counted solve
  double worst_residual = 0.0;
  int counted = 0;
  std::vector<std::array<KrylovRun, 3>> cold(chain.size());
  std::vector<std::array<Vec, 3>> exact(chain.size());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const System& s = chain[i][k];
      Ilu0 ilu;
      if (!ilu.Factorize(s.A)) throw NumericalError(Cat("reuse_bound: ILU(0) failed, w index ", i));
      const Op M = [&](const Vec& v, Vec* out) {
        out->resize(v.size());
        ilu.Solve(v.data(), out->data(), s.transpose);
      };
      const Op op = Apply(s);
      cold[i][k] = AugmentedGmres(op, M, s.b, Vec(), Mat(n, 0));
      exact[i][k] = cold[i][k].x;
      if (i < 4) continue;  // the oracles need four predecessors
      const Vec& x1 = exact[i - 1][k];
      const Vec& x2 = exact[i - 2][k];
      Mat W(n, 4 + cold[i - 1][k].directions.cols());
      for (int d = 0; d < 4; ++d) W.col(d) = exact[i - 1 - d][k];
      W.rightCols(cold[i - 1][k].directions.cols()) = cold[i - 1][k].directions;
      std::vector<KrylovRun> runs;
      runs.push_back(cold[i][k]);
      runs.push_back(AugmentedGmres(op, M, s.b, x1, Mat(n, 0)));
      runs.push_back(AugmentedGmres(op, M, s.b, Vec(2 * x1 - x2), Mat(n, 0)));
      runs.push_back(AugmentedGmres(op, M, s.b, Vec(), W));
      if (dense) {
        const Mat D = DeflationVectors(s, M, 20);
        Mat WD(n, W.cols() + D.cols());
        WD << W, D;
        runs.push_back(AugmentedGmres(op, M, s.b, Vec(), WD));
      } else {
        KrylovRun skipped;
        skipped.iterations = -1;
        runs.push_back(skipped);
      }
      std::unique_ptr<SparseLu> lu = MakeSparseLu(LuBackend::kUmfpack);
      lu->Factorize(chain[i - 1][k].A, "reuse_bound: neighbour's LU");
      const Op nearby = [&](const Vec& v, Vec* out) {
        out->resize(v.size());
        lu->SolveRaw(v.data(), out->data(), s.transpose);
      };
      runs.push_back(AugmentedGmres(op, nearby, s.b, Vec(2 * x1 - x2), Mat(n, 0)));
      for (int t = 0; t < kNumStrategies; ++t) {
        total[{k, t}] += runs[t].iterations;
        log_r0[{k, t}] += std::log10(std::max(runs[t].initial_residual, 1e-300));
        seconds[t] += runs[t].seconds;
        iterations[t] += runs[t].iterations;
        if (runs[t].iterations >= 0) worst_residual = std::max(worst_residual, runs[t].true_residual);
      }
    }
    if (i >= 4) ++counted;
  }

  // Every count must be that of a real solution, or nothing is printed.
  if (!(worst_residual <= 10 * g_tolerance)) {
    std::fprintf(stderr, "rdfl_reuse_bound: a counted solve's true residual is %.1e > 10 x tolerance: the counts are wrong\n",
                 worst_residual);
    return 1;
  }
  std::printf("navigation N = %d: %d states, %d state-action pairs, |W| = %d (%s), tolerance %.0e\n", size, n,
              problem.num_rows(), points, q.description.c_str(), g_tolerance);
  std::printf("rdfl's gradients (ILU(0) reuse path; time them with rdfl bench): DF %d GMRES iterations "
              "(%d solves, %d Newton steps), RDF %d iterations (%d solves, %d Newton steps)\n",
              df.profile.krylov_iterations, df.profile.krylov_solves, df.profile.newton_iterations,
              rdf.profile.krylov_iterations, rdf.profile.krylov_solves, rdf.profile.newton_iterations);
  std::printf("\nGMRES iterations to %.0e per preference (mean over the %d preferences w_5 … w_%d):\n", g_tolerance,
              counted, points);
  std::printf("%-10s", "system");
  for (const char* name : kStrategies) std::printf("%11s", name);
  std::printf("\n");
  for (int k = 0; k <= 3; ++k) {
    std::printf("%-10s", k < 3 ? kNames[k] : "all three");
    for (int t = 0; t < kNumStrategies; ++t) {
      double sum = 0.0;
      for (int kk = (k < 3 ? k : 0); kk <= (k < 3 ? k : 2); ++kk) sum += total[{kk, t}];
      if (t == 4 && !dense) std::printf("%11s", "-");
      else std::printf("%11.1f", sum / counted);
    }
    std::printf("\n");
  }
  std::printf("\nlog10 of the starting residual ‖r0‖/‖b‖ (mean):\n");
  for (int k = 0; k < 3; ++k) {
    std::printf("%-10s", kNames[k]);
    for (int t = 0; t < kNumStrategies; ++t) {
      if (t == 4 && !dense) std::printf("%11s", "-");
      else std::printf("%11.2f", log_r0[{k, t}] / counted);
    }
    std::printf("\n");
  }
  std::printf("\nworst true residual of the counted solves: %.1e (every count is of a real solution)\n",
              worst_residual);

  // The bound: RDF ≥ DF + (|W| − 1) extra preferences, each at least its three systems
  // under the oracle (Newton, assembly and ILU(0) builds taken as free), an iteration
  // costing what rdfl's ILU(0)-GMRES iteration costs (recycling's extra orthogonalisation
  // taken as free); nearby-LU's iterations are scaled by their measured cost here
  // relative to the cold ILU(0) ones, and its factorisations taken as free.
  const double t_df = df.profile.wall_seconds;
  std::printf("\nrdfl, one thread: DF %.4f s, RDF %.4f s, RDF/DF %.1f; one ILU(0)-GMRES iteration %.3f ms\n", t_df,
              rdf.profile.wall_seconds, rdf.profile.wall_seconds / t_df, 1e3 * iteration_seconds);
  const int extra = static_cast<int>(q.points.size()) - 1;
  std::printf("lower bound on RDF/DF with the oracle's reuse (%d extra preferences):\n", extra);
  const double lu_scale = (seconds[5] / std::max(1.0, iterations[5])) / (seconds[0] / std::max(1.0, iterations[0]));
  for (int t = 0; t < kNumStrategies; ++t) {
    if (t == 4 && !dense) continue;
    double three = 0.0;
    for (int k = 0; k < 3; ++k) three += total[{k, t}] / counted;
    const double scale = t == 5 ? lu_scale : 1.0;
    char note[64] = "";
    if (t == 5) std::snprintf(note, sizeof note, " x %.2f (an LU iteration's cost)", lu_scale);
    std::printf("  %-10s %5.1f iterations%s -> RDF/DF >= %.1f\n", kStrategies[t], three, note,
                1.0 + extra * three * scale * iteration_seconds / t_df);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "%s\n", e.what());
  return 1;
}
