// The exact convex coverage set (solvers/linear_support.h, solvers/exact_front.h) checked
// against planners that share none of its code: on random finite sets of value vectors
// (the planner a brute-force argmax) and on every registered tabular domain (value
// iteration to round-off, then exact evaluation by PolicyEvaluator).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/registry.h"
#include "core/rng.h"
#include "domains/builtin.h"
#include "experiments/method/mo_metrics.h"
#include "solvers/exact_front.h"
#include "solvers/pareto_front.h"
#include "solvers/policy_evaluation.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

// A uniform random point of the simplex (normalised exponentials).
Preference RandomWeight(int K, Rng& rng) {
  std::exponential_distribution<double> e(1.0);
  Preference w(K);
  for (int k = 0; k < K; ++k) w[k] = e(rng);
  return w / w.sum();
}

// Every entry is the unique maximiser at the centroid of its corners (so some weight
// maximises it), and for K = 2 consecutive intervals meet where the two lines cross.
// The margin is compared with 1e-13 · (1 + scale), above the round-off of a dot product
// (a tie on a face computes as ±1e-15 · scale), far below ε: thin regions pass, ties fail.
void CheckEntriesAreNeeded(const CcsResult& ccs, int K, double scale) {
  const double tol = 1e-9 * (1.0 + scale), round_off = 1e-13 * (1.0 + scale);
  double smallest_margin = 1e300;
  for (std::size_t i = 0; i < ccs.entries.size(); ++i) {
    const auto& e = ccs.entries[i];
    REQUIRE(e.corners.size() >= static_cast<std::size_t>(K));
    Preference c = Preference::Zero(K);
    for (const auto& w : e.corners) c += w;
    c /= static_cast<double>(e.corners.size());
    double margin = 1e300;
    for (std::size_t j = 0; j < ccs.entries.size(); ++j)
      if (j != i) margin = std::min(margin, c.dot(e.value) - c.dot(ccs.entries[j].value));
    CHECK(margin > round_off);
    smallest_margin = std::min(smallest_margin, margin);
  }
  MESSAGE("smallest margin of an entry at its region's centroid: ", smallest_margin);
  if (K != 2 || ccs.entries.empty()) return;
  CHECK(ccs.entries.front().w_low == 0.0);
  CHECK(ccs.entries.back().w_high == 1.0);
  for (std::size_t i = 0; i + 1 < ccs.entries.size(); ++i) {
    const auto& a = ccs.entries[i];
    const auto& b = ccs.entries[i + 1];
    CHECK(std::abs(a.w_high - b.w_low) <= 1e-12);
    const Preference w = PreferenceFromScalar(a.w_high);
    CHECK(std::abs(w.dot(a.value) - w.dot(b.value)) <= tol);  // the lines cross at the breakpoint
    // and the breakpoint solves (w, 1 − w)·(a − b) = 0 exactly as a closed form
    const Eigen::VectorXd d = a.value - b.value;
    CHECK(std::abs(a.w_high - (-d[1] / (d[0] - d[1]))) <= 1e-12);
  }
}

// Q-value iteration to round-off, the greedy policy (lowest action among ties), and its
// exact return at w from the existing PolicyEvaluator.
double IndependentOptimum(const Problem& problem, const TransitionsD& P, const Preference& w,
                          PolicyEvaluator& evaluator, int* sweeps) {
  const int n = problem.num_states, m = problem.num_actions;
  const Eigen::VectorXd R = CombineRewards(problem.rewards, w);
  Eigen::VectorXd V = Eigen::VectorXd::Zero(n), Q;
  for (*sweeps = 0; *sweeps < 200000; ++*sweeps) {
    Q = R + problem.gamma * Multiply(P, V);
    Eigen::VectorXd next(n);
    for (int s = 0; s < n; ++s) next[s] = Q.segment(s * m, m).maxCoeff();
    const double change = (next - V).cwiseAbs().maxCoeff();
    V = next;
    if (change <= 1e-14 * (1.0 + V.cwiseAbs().maxCoeff())) break;
  }
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(n * m);
  for (int s = 0; s < n; ++s) {
    int best = 0;
    for (int a = 1; a < m; ++a)
      if (Q[s * m + a] > Q[s * m + best]) best = a;
    pi[s * m + best] = 1.0;
  }
  return evaluator.Evaluate(problem, P, R, pi, false, "independent check").J;
}

// Small instances of the registered domains (any domain not listed runs at its defaults),
// and how many random weights each gets.
struct Instance {
  std::vector<std::string> options;
  int weights;
};
Instance SmallInstance(const std::string& name) {
  if (name == "navigation") return {{"size=6"}, 200};
  if (name == "mountain-car") return {{"true_nodes=15", "model_nodes=5"}, 100};
  if (name == "cancer") return {{"mtd_nodes=6", "conc_nodes=3"}, 100};
  if (name == "toy") return {{"spacing=1"}, 200};
  if (name == "fruit-tree") return {{"depth=5"}, 1000};
  return {{}, 1000};
}

}  // namespace

TEST_CASE("linear support on random finite sets matches brute force for K = 2, 3, 4") {
  Rng rng(DeriveSeed(7, 32));
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int K = 2; K <= 4; ++K)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Eigen::VectorXd> set;
      const int size = 5 + trial;
      for (int i = 0; i < size; ++i) {
        Eigen::VectorXd v(K);
        for (int k = 0; k < K; ++k) v[k] = normal(rng);
        // Half the sets on a sphere (every point on the hull), half in a ball.
        set.push_back(trial % 2 ? Eigen::VectorXd(v.normalized()) : v);
      }
      int calls = 0;
      const ScalarisedPlanner argmax = [&](const Preference& w) {
        ++calls;
        int best = 0;
        for (int i = 1; i < size; ++i)
          if (w.dot(set[i]) > w.dot(set[best])) best = i;
        return PlannedValue{set[best], {best}};
      };
      const CcsResult ccs = OptimisticLinearSupport(argmax, K);
      INFO("K = ", K, ", trial ", trial, ", ", ccs.entries.size(), " entries");
      CHECK(ccs.planner_calls == calls);
      for (const auto& e : ccs.entries) CHECK((e.value - set[e.policy[0]]).norm() == 0.0);
      for (int t = 0; t < 1000; ++t) {
        const Preference w = RandomWeight(K, rng);
        double best = -1e300;
        for (const auto& v : set) best = std::max(best, w.dot(v));
        CHECK(best <= CcsSurface(ccs.entries, w) + ccs.epsilon);
      }
      CheckEntriesAreNeeded(ccs, K, 3.0);
    }
}

TEST_CASE("every registered tabular domain: no deterministic policy beats its exact CCS at random w" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  Rng rng(DeriveSeed(11, 32));
  // Seed 0 (the documented instance), and seed 5 where the domain draws its true dynamics
  // per seed (docs/domains/: the benchmark domains' families, cancer's patients).
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular))
    for (const std::uint64_t seed : {0, 5}) {
      const Instance instance = SmallInstance(info.name);
      DomainConfig config;
      for (const auto& kv : instance.options) config.Set(kv);
      config.seed = seed;
      const auto domain = DomainRegistry::Global().Create(info.name, config);
      if (seed != 0) {
        DomainConfig zero = config;
        zero.seed = 0;
        if (DomainRegistry::Global().Create(info.name, zero)->true_transitions().values ==
            domain->true_transitions().values)
          continue;  // the seed does not change this domain's true MDP
      }
      const Problem& truth = domain->true_problem();
      const TransitionsD& P = domain->true_transitions();
      const int K = truth.num_bases();
      const ExactFront front = ComputeExactFront(truth, P);
      const CcsResult& ccs = front.ccs;
      MESSAGE(info.name, " seed ", seed, ": ", ccs.entries.size(), " CCS entries, ", ccs.planner_calls,
              " planner calls, ", instance.weights, " random weights");
      INFO("domain ", info.name, " seed ", seed);
      REQUIRE(!ccs.entries.empty());
      double scale = 0.0;
      for (const auto& e : ccs.entries) scale = std::max(scale, e.value.cwiseAbs().maxCoeff());
      CheckEntriesAreNeeded(ccs, K, scale);
      PolicyEvaluator evaluator(LuBackend::kUmfpack);
      // Each entry is achieved by its policy (re-evaluated by the existing evaluator).
      for (const auto& e : ccs.entries) {
        const Preference w = e.corners[0];
        Eigen::VectorXd pi = OneHotPolicy(e.policy, truth.num_actions);
        const double J = evaluator.Evaluate(truth, P, CombineRewards(truth.rewards, w), pi, false, "entry").J;
        CHECK(std::abs(J - w.dot(e.value)) <= 1e-9 * (1.0 + scale));
      }
      int worst_sweeps = 0;
      double worst_excess = -1e300;
      for (int t = 0; t < instance.weights; ++t) {
        const Preference w = RandomWeight(K, rng);
        int sweeps = 0;
        const double optimum = IndependentOptimum(truth, P, w, evaluator, &sweeps);
        worst_sweeps = std::max(worst_sweeps, sweeps);
        worst_excess = std::max(worst_excess, optimum - CcsSurface(ccs.entries, w));
      }
      MESSAGE(info.name, ": largest V_VI(w) - u(w) = ", worst_excess, " (epsilon ", ccs.epsilon,
              "), value iteration sweeps <= ", worst_sweeps);
      CHECK(worst_excess <= ccs.epsilon);
    }
}

TEST_CASE("pareto: deep-sea-treasure's front is Vamplew et al.'s 10 points, of which the CCS holds 2") {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("gamma=1");  // Vamplew's undiscounted task
  const auto domain = DomainRegistry::Global().Create("deep-sea-treasure", config);
  const ParetoFront pareto = DeterministicParetoFront(domain->true_problem(), domain->true_transitions());
  // Published in Vamplew et al. (2011) (treasure, −steps); docs/domains/deep-sea-treasure.md.
  const std::vector<std::pair<double, double>> published = {
      {124, -19}, {74, -17}, {50, -14}, {24, -13}, {16, -9}, {8, -8}, {5, -7}, {3, -5}, {2, -3}, {1, -1}};
  REQUIRE(pareto.points.size() == published.size());
  for (std::size_t i = 0; i < published.size(); ++i) {
    CHECK(pareto.points[i][0] == published[i].first);
    CHECK(pareto.points[i][1] == published[i].second);
  }
  const ExactFront front = ComputeExactFront(domain->true_problem(), domain->true_transitions());
  CHECK(front.ccs.entries.size() < pareto.points.size());
  for (const auto& e : front.ccs.entries) {
    bool found = false;
    for (const auto& p : pareto.points) found = found || (p - e.value).norm() == 0.0;
    CHECK(found);
  }
}

TEST_CASE("pareto: fruit tree (depth 5) by dynamic programming equals brute force over all 32 paths") {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("depth=5");
  const auto domain = DomainRegistry::Global().Create("fruit-tree", config);
  const Problem& truth = domain->true_problem();
  const TransitionsD& P = domain->true_transitions();
  const ParetoFront pareto = DeterministicParetoFront(truth, P);
  std::vector<Eigen::VectorXd> returns;  // every action sequence, followed through P
  for (int code = 0; code < 32; ++code) {
    int s = 0;
    double discount = 1.0;
    Eigen::VectorXd total = Eigen::VectorXd::Zero(truth.num_bases());
    for (int depth = 0; depth < 5 && s >= 0; ++depth) {
      const int row = s * truth.num_actions + ((code >> depth) & 1);
      total += discount * truth.rewards.row(row).transpose();
      discount *= truth.gamma;
      const int e = P.pattern->row_ptr[row];
      s = e < P.pattern->row_ptr[row + 1] ? P.pattern->col[e] : -1;
    }
    returns.push_back(total);
  }
  int non_dominated = 0;
  for (const auto& v : returns) {
    bool dominated = false;
    for (const auto& u : returns) dominated = dominated || Dominates(u, v, 1e-12);
    if (dominated) continue;
    ++non_dominated;
    bool found = false;
    for (const auto& p : pareto.points) found = found || (p - v).norm() <= 1e-12;
    CHECK(found);
  }
  CHECK(static_cast<int>(pareto.points.size()) == non_dominated);
  MESSAGE("fruit tree depth 5: ", non_dominated, " of 32 leaves non-dominated");
}
