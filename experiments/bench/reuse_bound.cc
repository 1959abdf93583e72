// How much could reusing work between neighbouring preferences save, at best?
//
// Along the chain w_1 … w_K of an RDF objective every preference must solve three
// linear systems of its own after its fixed point (math.md, "The implicit gradient"):
//   V^π:      A_w V = Π_w R_w        A_w = I − γ Π_w P*      (policy evaluation)
//   ρ:        A_wᵀ ρ = d0                                      (visitation)
//   adjoint:  Ã_wᵀ u = P_θᵀ g        Ã_w = I − γ Π_w P_θ      (∂J/∂Q pulled back)
// exactly as solvers/system_solver.cc solves them. This program counts the GMRES
// iterations that reach a relative residual of --tolerance (the reuse path's 1e-13) for
// each of them under increasingly well-informed starts, spaces and preconditioners:
//   cold       x0 = 0, ILU(0) of the system's own matrix (what a DF gradient has)
//   neighbour  x0 = the neighbouring preference's exact solution
//   secant     x0 = x_{i−1} + α (x_{i−1} − x_{i−2}), α from the w spacing (rdfl's predictor)
//   recycle    minimal residual over span(x_{i−1}, …, x_{i−4}, the neighbour's whole
//              preconditioned Krylov basis) + the Krylov space of the projected
//              operator: GCRO with that fixed recycled space (de Sturler 1999)
//   +eigen     recycle plus the 20 exact eigenvectors of the current preconditioned
//              operator nearest 0 (dense: only for n ≤ --max-dense): ideal deflation
//   nearby-LU  the exact LU of the neighbour's matrix as preconditioner, secant x0
// and turns the counts into a lower bound on RDF/DF (docs/performance.md), taking the
// fixed points (Newton) and everything but these iterations as free.
//
//   build/rdfl_reuse_bound [--size N] [--pw SPEC] [--pw-points K] [--tolerance T] [--max-dense D]
//
// Navigation only: its true MDP is the model's (no Q lift), which the systems assume.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "autodiff/implicit_gradient.h"
#include "core/domain_config.h"
#include "core/error.h"
#include "core/preference.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/api/allocator.h"
#include "experiments/method/objective.h"
#include "solvers/gmres.h"
#include "solvers/ilu0.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"

namespace {

using namespace rdfl;
namespace po = boost::program_options;
using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using Op = std::function<void(const Vec&, Vec*)>;
using Clock = std::chrono::steady_clock;

// No restarts, so the count is that of full GMRES; 200 is far above the ≈ 25–30 that
// ILU(0)-GMRES needs here, so reaching it means something is wrong (and is reported).
constexpr int kMaxIterations = 200;

constexpr int kSystems = 3;
const char* const kSystemNames[kSystems] = {"V_pi", "rho", "adjoint"};
enum Strategy { kCold, kNeighbour, kSecant, kRecycle, kEigen, kNearbyLu, kStrategies };
const char* const kStrategyNames[kStrategies] = {"cold",    "neighbour", "secant",
                                                 "recycle", "+eigen",    "nearby-LU"};

struct KrylovRun {
  int iterations = 0;
  double initial_residual = 1.0;  // ‖r0‖ / ‖b‖ after the start and the recycled space
  double true_residual = 0.0;     // ‖b − op x‖ / ‖b‖ of the returned x
  Mat directions;                 // the preconditioned Krylov directions M⁻¹ v_j (solution space)
  Vec x;
  double seconds = 0.0;
};

// An orthonormal basis of op(span W), with the matching combinations of W: op·Wq = Q.
// W is orthonormalised first so that op(W) is as well conditioned as op itself (a
// nearly dependent W would make Wq huge and the solution inaccurate).
void RecycledBasis(const Op& op, const Mat& W, Mat* Q, Mat* Wq) {
  const Eigen::Index n = W.rows();
  Mat Wo(n, W.cols());
  int width = 0;
  for (Eigen::Index k = 0; k < W.cols(); ++k) {
    Vec w = W.col(k);
    const double before = w.norm();
    for (int pass = 0; pass < 2; ++pass) w -= Wo.leftCols(width) * (Wo.leftCols(width).transpose() * w);
    if (w.norm() > 1e-12 * before) Wo.col(width++) = w / w.norm();
  }
  Q->resize(n, width);
  Wq->resize(n, width);
  int rank = 0;
  for (int k = 0; k < width; ++k) {
    Vec c(n), w = Wo.col(k);
    op(w, &c);
    const double before = c.norm();
    for (int pass = 0; pass < 2; ++pass) {
      const Vec h = Q->leftCols(rank).transpose() * c;
      c -= Q->leftCols(rank) * h;
      w -= Wq->leftCols(rank) * h;
    }
    const double after = c.norm();
    if (!(after > 1e-10 * before)) continue;
    Q->col(rank) = c / after;
    Wq->col(rank) = w / after;
    ++rank;
  }
  Q->conservativeResize(n, rank);
  Wq->conservativeResize(n, rank);
}

// Minimal residual over x0 + span(W) + M⁻¹ K_j((I − QQᵀ) op M⁻¹, (I − QQᵀ) r0): GCRO with
// a fixed recycled space W. Unpreconditioned residual, CGS2 against Q and the Arnoldi
// basis, Givens rotations, no restarts. With W empty it is right-preconditioned GMRES.
// Note that the Krylov space starts from the projected residual, so "recycle" need not
// beat "secant" although span(W) holds the secant start.
KrylovRun AugmentedGmres(const Op& op, const Op& precondition, const Vec& b, const Vec& x0, const Mat& W,
                         double tolerance, const std::string& where) {
  const auto start = Clock::now();
  const Eigen::Index n = b.size();
  const double bnorm = b.norm();
  Vec r = b, tmp(n);
  if (x0.size()) {
    op(x0, &tmp);
    r -= tmp;
  }
  Mat Q, Wq;
  RecycledBasis(op, W, &Q, &Wq);
  const Vec c0 = Q.transpose() * r;
  r -= Q * c0;
  KrylovRun run;
  Vec x = x0.size() ? x0 : Vec::Zero(n);
  x += Wq * c0;
  Mat V(n, kMaxIterations + 1), Z(n, kMaxIterations), H = Mat::Zero(kMaxIterations + 1, kMaxIterations);
  Mat E = Mat::Zero(Q.cols(), kMaxIterations);  // Qᵀ op M⁻¹ v_j
  Vec cs(kMaxIterations), sn(kMaxIterations), g = Vec::Zero(kMaxIterations + 1);
  const double beta = r.norm();
  run.initial_residual = beta / bnorm;
  int j = 0;
  if (beta > tolerance * bnorm) {
    V.col(0) = r / beta;
    g[0] = beta;
    while (true) {
      if (j == kMaxIterations)
        throw NumericalError(
            Cat(where, ": GMRES did not reach ", tolerance, " in ", kMaxIterations, " iterations"));
      Vec z(n), w(n);
      precondition(V.col(j), &z);
      Z.col(j) = z;
      op(z, &w);
      for (int pass = 0; pass < 2; ++pass) {
        const Vec e = Q.transpose() * w;
        w -= Q * e;
        E.col(j) += e;
        const Vec h = V.leftCols(j + 1).transpose() * w;
        w -= V.leftCols(j + 1) * h;
        H.col(j).head(j + 1) += h;
      }
      H(j + 1, j) = w.norm();
      if (H(j + 1, j) > 0.0) V.col(j + 1) = w / H(j + 1, j);  // 0: the solution is in the space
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
      if (std::abs(g[j]) <= tolerance * bnorm) break;
    }
  }
  if (j > 0) {
    const Vec y = H.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    x += Z.leftCols(j) * y;
    x -= Wq * (E.leftCols(j) * y);  // the Q component of op M⁻¹ V y
  }
  op(x, &tmp);
  run.iterations = j;
  run.true_residual = (b - tmp).norm() / bnorm;
  run.directions = Z.leftCols(j);
  run.x = x;
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

// One linear system of one preference: op(A) x = b, op = A or Aᵀ.
struct System {
  CsrMatrix A;
  bool transpose = false;
  Vec b;
};

Op ApplyOp(const System& s) {
  return [&s](const Vec& x, Vec* y) {
    y->resize(x.size());
    Apply(s.A, s.transpose, x.data(), y->data());
  };
}

// The `count` eigenvectors of op(A)·M⁻¹ nearest 0, mapped to the solution space (M⁻¹ y),
// real and imaginary parts as separate columns (a conjugate pair gives the same two).
Mat DeflationVectors(const System& s, const Op& precondition, int count) {
  const int n = s.A.n;
  Mat B(n, n);
  Vec e = Vec::Zero(n), z(n), w(n);
  const Op op = ApplyOp(s);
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

// Every preference's three systems, at its exact fixed point (direct planner and LU).
std::vector<std::array<System, kSystems>> BuildChain(const Domain& domain, const TransitionsD& P,
                                                     const Quadrature& q) {
  const Problem& problem = domain.problem();
  const TransitionsD& P_true = domain.true_transitions();
  const int m = problem.num_actions;
  StateSystem model_system(P.pattern, m), true_system(P_true.pattern, m);
  SoftBellmanPlanner planner(PlannerOptions{});
  PolicyEvaluator evaluator(LuBackend::kUmfpack);
  std::vector<std::array<System, kSystems>> chain;
  for (const Preference& w : q.points) {
    const Vec R = CombineRewards(problem.rewards, w);
    const PlannerSolution sol = planner.Solve(problem, P, R, problem.tau, nullptr, "reuse_bound");
    const PolicyEvaluation eval = evaluator.Evaluate(problem, P_true, R, sol.pi, true, "reuse_bound");
    const Vec g = ReturnGradientWrtQ(eval, sol.pi, m, problem.tau);
    std::array<System, kSystems> s;
    true_system.Assemble(P_true, sol.pi, problem.gamma, &s[0].A);
    s[0].b = ApplyPolicy(sol.pi, m, R);
    s[1].A = s[0].A;
    s[1].transpose = true;
    s[1].b = problem.start;
    model_system.Assemble(P, sol.pi, problem.gamma, &s[2].A);
    s[2].transpose = true;
    s[2].b = MultiplyTranspose(P, g);
    chain.push_back(std::move(s));
  }
  return chain;
}

// Sums over the counted preferences (i ≥ 4: the recycled space needs four predecessors).
struct Tally {
  int counted = 0;
  double iterations[kSystems][kStrategies] = {};
  double log_r0[kSystems][kStrategies] = {};
  double seconds[kStrategies] = {}, all_iterations[kStrategies] = {};
  double worst_residual = 0.0;
  // rdfl's own GMRES (solvers/gmres.h, the reuse path's options) on the cold systems.
  int rdfl_iterations = 0;
  double rdfl_seconds = 0.0;
};

Tally RunOracles(const std::vector<std::array<System, kSystems>>& chain, const Quadrature& q,
                 double tolerance, bool dense) {
  const int n = chain.front()[0].A.n;
  Tally tally;
  std::vector<std::array<KrylovRun, kSystems>> cold(chain.size());
  GmresWorkspace workspace;
  const GmresOptions rdfl_gmres{tolerance, 300, 60};  // ReuseOptions::ilu_krylov with the caller's tolerance
  for (std::size_t i = 0; i < chain.size(); ++i) {
    double alpha = 1.0;  // as DecisionObjective::SolveChain: (w − w1)·(w1 − w2) / ‖w1 − w2‖²
    if (i >= 2) {
      const Preference &w = q.points[i], &w1 = q.points[i - 1], &w2 = q.points[i - 2];
      alpha = (w - w1).dot(w1 - w2) / (w1 - w2).squaredNorm();
    }
    for (int k = 0; k < kSystems; ++k) {
      const System& s = chain[i][k];
      const std::string where = Cat("reuse_bound: ", kSystemNames[k], " at w index ", i);
      Ilu0 ilu;
      if (!ilu.Factorize(s.A)) throw NumericalError(Cat(where, ": ILU(0) has a zero pivot"));
      const Op M = [&](const Vec& v, Vec* out) {
        out->resize(v.size());
        ilu.Solve(v.data(), out->data(), s.transpose);
      };
      const Op op = ApplyOp(s);
      cold[i][k] = AugmentedGmres(op, M, s.b, Vec(), Mat(n, 0), tolerance, where);
      if (i < 4) continue;
      const Vec& x1 = cold[i - 1][k].x;
      const Vec secant = x1 + alpha * (x1 - cold[i - 2][k].x);
      const Mat& basis = cold[i - 1][k].directions;
      Mat W(n, 4 + basis.cols());
      for (int d = 0; d < 4; ++d) W.col(d) = cold[i - 1 - d][k].x;
      W.rightCols(basis.cols()) = basis;
      KrylovRun runs[kStrategies];
      runs[kCold] = cold[i][k];
      runs[kNeighbour] = AugmentedGmres(op, M, s.b, x1, Mat(n, 0), tolerance, where);
      runs[kSecant] = AugmentedGmres(op, M, s.b, secant, Mat(n, 0), tolerance, where);
      runs[kRecycle] = AugmentedGmres(op, M, s.b, Vec(), W, tolerance, where);
      if (dense) {
        const Mat D = DeflationVectors(s, M, 20);
        Mat WD(n, W.cols() + D.cols());
        WD << W, D;
        runs[kEigen] = AugmentedGmres(op, M, s.b, Vec(), WD, tolerance, where);
      }
      std::unique_ptr<SparseLu> lu = MakeSparseLu(LuBackend::kUmfpack);
      lu->Factorize(chain[i - 1][k].A, Cat(where, ": the neighbour's LU"));
      const Op nearby = [&](const Vec& v, Vec* out) {
        out->resize(v.size());
        lu->SolveRaw(v.data(), out->data(), s.transpose);
      };
      runs[kNearbyLu] = AugmentedGmres(op, nearby, s.b, secant, Mat(n, 0), tolerance, where);
      for (int t = 0; t < kStrategies; ++t) {
        if (t == kEigen && !dense) continue;
        tally.iterations[k][t] += runs[t].iterations;
        tally.log_r0[k][t] += std::log10(std::max(runs[t].initial_residual, 1e-300));
        tally.seconds[t] += runs[t].seconds;
        tally.all_iterations[t] += runs[t].iterations;
        tally.worst_residual = std::max(tally.worst_residual, runs[t].true_residual);
      }
      // rdfl's production GMRES(60) on the same cold system, the ILU built outside the
      // timer: the cost of one iteration of exactly the kind the bound counts.
      std::vector<double> x, b(s.b.data(), s.b.data() + n);
      const auto start = Clock::now();
      const GmresResult result = Gmres(
          s.A, s.transpose, b, [&](const double* v, double* out) { ilu.Solve(v, out, s.transpose); },
          rdfl_gmres, &x, &workspace);
      tally.rdfl_seconds += std::chrono::duration<double>(Clock::now() - start).count();
      if (!result.converged) throw NumericalError(Cat(where, ": rdfl's GMRES did not converge"));
      tally.rdfl_iterations += result.iterations;
    }
    if (i >= 4) ++tally.counted;
  }
  return tally;
}

void PrintTables(const Tally& t, bool dense) {
  std::printf("\nGMRES iterations per preference (mean over %d preferences):\n%-10s", t.counted, "system");
  for (const char* name : kStrategyNames) std::printf("%11s", name);
  std::printf("\n");
  for (int k = 0; k <= kSystems; ++k) {
    std::printf("%-10s", k < kSystems ? kSystemNames[k] : "all three");
    for (int s = 0; s < kStrategies; ++s) {
      double sum = 0.0;
      for (int kk = 0; kk < kSystems; ++kk)
        if (k == kSystems || kk == k) sum += t.iterations[kk][s];
      if (s == kEigen && !dense)
        std::printf("%11s", "-");
      else
        std::printf("%11.1f", sum / t.counted);
    }
    std::printf("\n");
  }
  std::printf("\nlog10 of the starting residual ‖r0‖/‖b‖ (mean):\n");
  for (int k = 0; k < kSystems; ++k) {
    std::printf("%-10s", kSystemNames[k]);
    for (int s = 0; s < kStrategies; ++s) {
      if (s == kEigen && !dense)
        std::printf("%11s", "-");
      else
        std::printf("%11.2f", t.log_r0[k][s] / t.counted);
    }
    std::printf("\n");
  }
}

// RDF/DF ≥ 1 + (|W| − 1) · I · t_it / t_DF: the first preference costs at least a DF
// gradient, each other at least I iterations of the three systems at t_it each; the
// fixed points, assemblies, ILU builds, the recycled space's orthogonalisation and the
// nearby LU's factorisations are free. Nearby-LU iterations are scaled by their cost
// relative to cold ILU(0) ones, both measured here.
void PrintBound(const Tally& t, bool dense, int preferences, double t_df, double t_it) {
  std::printf(
      "\nlower bound on RDF/DF with these oracles (%d extra preferences, t_DF %.4f s, t_it %.3f ms):\n",
      preferences - 1, t_df, 1e3 * t_it);
  const double lu_scale =
      (t.seconds[kNearbyLu] / t.all_iterations[kNearbyLu]) / (t.seconds[kCold] / t.all_iterations[kCold]);
  for (int s = 0; s < kStrategies; ++s) {
    if (s == kEigen && !dense) continue;
    double three = 0.0;
    for (int k = 0; k < kSystems; ++k) three += t.iterations[k][s] / t.counted;
    char note[64] = "";
    if (s == kNearbyLu) std::snprintf(note, sizeof note, " x %.2f (an LU iteration's cost)", lu_scale);
    std::printf("  %-10s %5.1f iterations%s -> RDF/DF >= %.1f\n", kStrategyNames[s], three, note,
                1.0 + (preferences - 1) * three * (s == kNearbyLu ? lu_scale : 1.0) * t_it / t_df);
  }
}

int Run(int argc, char** argv) {
  int size = 32, points = 21, max_dense = 1200;
  double tolerance = 1e-13;
  std::string pw;
  po::options_description desc(
      "rdfl_reuse_bound: GMRES iterations of each preference's V^π, ρ and adjoint systems under oracle reuse "
      "between neighbouring preferences, and the lower bound on RDF/DF they imply (navigation)");
  desc.add_options()("help", "this text")("size", po::value(&size)->default_value(size),
                                          "grid side N (4·N² pairs)")(
      "pw", po::value(&pw), "P(w) (default: the domain's, uniform:0.2:1)")(
      "pw-points", po::value(&points)->default_value(points), "quadrature points of P(w)")(
      "tolerance", po::value(&tolerance)->default_value(tolerance), "relative residual of every solve")(
      "max-dense", po::value(&max_dense)->default_value(max_dense), "largest n for the dense +eigen oracle");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(Cat("rdfl_reuse_bound: ", e.what(), " (see --help)"));
  }
  if (vm.count("help")) {
    std::cout << desc << "\n";
    return 0;
  }
  if (size < 4 || size > 500) throw InputError(Cat("--size: must be in [4, 500] (got ", size, ")"));
  if (points < 5 || points > 1000)
    throw InputError(Cat("--pw-points: must be in [5, 1000] (got ", points, ")"));
  if (!(tolerance >= 1e-15 && tolerance <= 1e-7))
    throw InputError(Cat("--tolerance: must be in [1e-15, 1e-7] (got ", tolerance, ")"));
  if (max_dense < 0) throw InputError(Cat("--max-dense: must be >= 0 (got ", max_dense, ")"));

  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size=" + std::to_string(size));
  const auto domain = DomainRegistry::Global().Create("navigation", config);
  const Problem& problem = domain->problem();
  const DomainDefaults defaults = domain->defaults();
  const Quadrature q = MakeQuadrature({pw.empty() ? defaults.pw : pw, points, QuadratureRule::kTrapezoid});
  const int preferences = static_cast<int>(q.points.size());
  if (preferences < 5)
    throw InputError(Cat("--pw/--pw-points: P(w) has ", preferences, " points; the oracles need at least 5"));
  const Preference w_train = ParsePreference(defaults.w_train, problem.num_bases(), "w_train");
  const Eigen::VectorXd theta = domain->model().default_theta();

  // rdfl's DF and RDF gradients (reuse path, ILU(0), one thread), fastest of 3 fresh objectives.
  ObjectiveOptions options;
  options.reuse.krylov.tolerance = tolerance;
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

  const TransitionsD P = domain->model().Evaluate(theta);
  const bool dense = problem.num_states <= max_dense;
  const Tally tally = RunOracles(BuildChain(*domain, P, q), q, tolerance, dense);
  // Every count must be that of a real solution (the minimal-residual estimate is
  // checked against ‖b − op x‖), or nothing is printed.
  if (!(tally.worst_residual <= 10 * tolerance))
    throw NumericalError(Cat("reuse_bound: a counted solve's true residual is ", tally.worst_residual,
                             " > 10 x ", tolerance, ": the counts are wrong"));

  std::printf("navigation N = %d: %d states, %d state-action pairs, %d preferences (%s), tolerance %.0e\n",
              size, problem.num_states, problem.num_rows(), preferences, q.description.c_str(), tolerance);
  std::printf(
      "rdfl, one thread: DF %.4f s (%d GMRES iterations, %d Newton steps), RDF %.4f s (%d iterations, "
      "%d Newton steps, plan phase %.0f%% of the time), RDF/DF %.1f\n",
      df.profile.wall_seconds, df.profile.solves.krylov_iterations, df.profile.newton_iterations,
      rdf.profile.wall_seconds, rdf.profile.solves.krylov_iterations, rdf.profile.newton_iterations,
      100.0 * rdf.profile.plan_seconds / rdf.profile.wall_seconds,
      rdf.profile.wall_seconds / df.profile.wall_seconds);
  PrintTables(tally, dense);
  std::printf(
      "\nworst true residual of the counted solves: %.1e; rdfl's GMRES(60) on the cold systems: %.1f "
      "iterations per preference (the oracle's cold: %.1f)\n",
      tally.worst_residual, static_cast<double>(tally.rdfl_iterations) / tally.counted,
      tally.all_iterations[kCold] / tally.counted);
  const double t_it = tally.rdfl_seconds / tally.rdfl_iterations;
  PrintBound(tally, dense, preferences, df.profile.wall_seconds, t_it);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  rdfl::cli::ConfigureAllocator();  // as in rdfl itself, so the DF and RDF times match rdfl bench
  try {
    return Run(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rdfl_reuse_bound: %s\n", e.what());
    return 1;
  }
}
