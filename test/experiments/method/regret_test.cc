// Regret over the preference space (experiments/method/regret.h) on the registered
// domains: never below −ε at any w for any θ, zero-ish for the True method and exactly the
// soft gap (computed here by planners that share none of regret.cc's code), the exact
// expectation against a dense brute-force integration, the worst case against a dense
// grid, and the "regret" object in every writer (train, evaluate, compare, sweep).
#include "experiments/method/regret.h"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "core/registry.h"
#include "core/rng.h"
#include "core/soft_bellman.h"
#include "domains/builtin.h"
#include "experiments/api/settings.h"
#include "experiments/api/train_settings.h"
#include "experiments/method/regret_json.h"
#include "experiments/method/regret_reference.h"
#include "experiments/method/training.h"
#include "solvers/deterministic_planner.h"
#include "solvers/planner.h"
#include "solvers/policy_evaluation.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

// Small instances of the registered domains (as exact_front_test.cc's), any other at its defaults.
std::vector<std::string> SmallOptions(const std::string& name) {
  if (name == "navigation") return {"size=6"};
  if (name == "mountain-car") return {"true_nodes=15", "model_nodes=5"};
  if (name == "cancer") return {"mtd_nodes=6", "conc_nodes=3", "rollouts=2"};
  if (name == "toy") return {"spacing=1"};
  if (name == "fruit-tree") return {"depth=5"};
  return {};
}

std::unique_ptr<Domain> Small(const std::string& name) {
  DomainConfig config;
  for (const auto& kv : SmallOptions(name)) config.Set(kv);
  return DomainRegistry::Global().Create(name, config);
}

Preference RandomWeight(int K, Rng& rng) {
  std::exponential_distribution<double> e(1.0);
  Preference w(K);
  for (int k = 0; k < K; ++k) w[k] = e(rng);
  return w / w.sum();
}

Eigen::VectorXd RandomTheta(const Domain& d, Rng& rng) {
  const Eigen::VectorXd lo = d.model().lower_bounds(), hi = d.model().upper_bounds();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd theta(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) theta[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
  return theta;
}

double Scale(const RegretReference& ref) { return ref.value_scale; }

PwOptions DefaultPw(const Domain& d) {
  PwOptions pw;
  pw.bases = d.problem().num_bases();
  pw.spec = pw.bases == 2 ? "uniform:0.2:0.9" : "simplex:4";
  pw.points = 5;
  return pw;
}

// A small instance of `name` with its regret reference and `points` trapezoid nodes of
// uniform:0.1:0.95 (the K = 2 support the search and dense-grid cases integrate over).
struct SmallRegretCase {
  SmallRegretCase(const std::string& name, int points)
      : domain(Small(name)), view(ViewDecisionDomain(*domain)), ref(RegretReferenceFor(*domain)) {
    pw.spec = "uniform:0.1:0.95";
    pw.points = points;
    q = MakeQuadrature(pw);
  }
  std::unique_ptr<Domain> domain;
  std::unique_ptr<DecisionDomain> view;
  std::shared_ptr<const RegretReference> ref;
  PwOptions pw;
  Quadrature q;
  double scale() const { return Scale(*ref); }
};

}  // namespace

TEST_CASE("regret: >= -epsilon at random w for random theta and the True method, every tabular domain" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  Rng rng(DeriveSeed(32, 7));
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    CAPTURE(info.name);
    const auto domain = Small(info.name);
    const auto ref = RegretReferenceFor(*domain);
    const int K = ref->num_bases();
    const double tol = ref->epsilon + 1e-9 * (1.0 + Scale(*ref));
    double lowest = 1e300;
    for (int draw = 0; draw < 3; ++draw) {
      const std::optional<Eigen::VectorXd> theta =
          draw == 0 ? std::nullopt : std::optional<Eigen::VectorXd>(RandomTheta(*domain, rng));
      for (PolicyKind policy : {PolicyKind::kGreedy, PolicyKind::kSoft}) {
        EvaluationOptions o;
        o.policy = policy;
        for (int t = 0; t < 3; ++t) {
          const Preference w = RandomWeight(K, rng);
          const DeployedValue d = DeployedValueAt(*domain, theta, w, o);
          const double regret = ref->VStar(w) - w.dot(d.V);
          lowest = std::min(lowest, regret);
          CHECK(regret >= -tol);
          CHECK(d.greedy == (policy == PolicyKind::kGreedy));
        }
      }
    }
    MESSAGE(info.name, ": smallest regret ", lowest, " (tolerance ", tol, ")");
  }
}

TEST_CASE("regret: the True method's greedy regret is within its bound and its soft regret is the soft gap") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    CAPTURE(info.name);
    const auto domain = Small(info.name);
    const Problem& truth = domain->true_problem();
    const TransitionsD& P = domain->true_transitions();
    const auto ref = RegretReferenceFor(*domain);
    const double tol = ref->epsilon + 1e-8 * (1.0 + Scale(*ref));
    const PwOptions pw = DefaultPw(*domain);
    const Quadrature q = MakeQuadrature(pw);
    const auto view = ViewDecisionDomain(*domain);
    const double tau = domain->problem().tau, m = truth.num_actions, gamma = truth.gamma;

    EvaluationOptions greedy;
    const auto g = EvaluateRegret(*view, std::nullopt, q, &pw, greedy);
    REQUIRE(g);
    // Greedy in the soft Q*_τ: ‖Q_τ − Q*‖ ≤ γ τ log m / (1 − γ), and greedy in a δ-accurate
    // Q loses at most 2δ / (1 − γ).
    for (double r : g->per_w) {
      CHECK(r >= -tol);
      if (gamma < 1) CHECK(r <= 2 * gamma * tau * std::log(m) / ((1 - gamma) * (1 - gamma)) + tol);
    }
    MESSAGE(info.name, ": True (greedy) E[regret] = ", g->expected, ", worst ", g->worst.regret);

    // Soft: V*(w) by exact policy iteration and J of softmax(Q_τ/τ) by exact evaluation,
    // neither through regret.cc; 0 ≤ V* − J ≤ d0ᵀ V_soft − J (the discounted entropy term).
    EvaluationOptions soft;
    soft.policy = PolicyKind::kSoft;
    const auto s = EvaluateRegret(*view, std::nullopt, q, &pw, soft);
    REQUIRE(s);
    DeterministicPlanner exact(truth, P);
    SoftBellmanPlanner planner(PlannerOptions{});
    PolicyEvaluator evaluator(LuBackend::kUmfpack);
    double gap = 0.0;
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      const Preference& w = q.points[i];
      const Eigen::VectorXd R = CombineRewards(truth.rewards, w);
      const double v_star = w.dot(exact.Solve(w).value);
      const PlannerSolution sol = planner.Solve(truth, P, R, tau, nullptr, "soft gap test");
      Eigen::VectorXd V_soft, pi;
      SoftPolicy(sol.Q, truth.num_actions, tau, &V_soft, &pi);
      const double J = evaluator.Evaluate(truth, P, R, pi, false, "soft gap test").J;
      CHECK(s->per_w[i] == doctest::Approx(v_star - J).epsilon(1e-8).scale(Scale(*ref)));
      CHECK(v_star - J >= -tol);
      CHECK(v_star - J <= truth.start.dot(V_soft) - J + tol);
      gap += q.weights[i] * (v_star - J);
    }
    REQUIRE(s->soft_gap);
    CHECK(s->expected == doctest::Approx(gap).epsilon(1e-8).scale(Scale(*ref)));
    CHECK(*s->soft_gap == doctest::Approx(gap).epsilon(1e-8).scale(Scale(*ref)));
  }
}

TEST_CASE("regret: the exact expectation matches a dense integration and the worst case a dense grid" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  Rng rng(DeriveSeed(32, 11));
  int switches = 0;
  for (const char* name : {"deep-sea-treasure", "slippery-ring", "toy"}) {
    CAPTURE(name);
    const SmallRegretCase c(name, 9);
    const auto& domain = c.domain;
    const auto& view = c.view;
    const auto& ref = c.ref;
    const double scale = c.scale();
    const PwOptions& pw = c.pw;
    const Quadrature& q = c.q;
    EvaluationOptions greedy;
    for (int draw = 0; draw < 3; ++draw) {
      const Eigen::VectorXd theta = RandomTheta(*domain, rng);
      const auto report = EvaluateRegret(*view, theta, q, &pw, greedy);
      REQUIRE(report);
      REQUIRE(report->expected_exact);
      switches += static_cast<int>(report->worst.segments.size()) - 1;
      // The dense midpoint rule: its error on a function of total variation TV is ≤ TV / N.
      const int N = 800;
      double dense = 0.0, tv = 0.0, previous = 0.0, dense_max = -1e300;
      for (int i = 0; i < N; ++i) {
        const Preference w = PreferenceFromScalar(0.1 + 0.85 * (i + 0.5) / N);
        const double r = ref->VStar(w) - w.dot(DeployedValueAt(*domain, theta, w, greedy).V);
        dense += r / N;
        if (i > 0) tv += std::abs(r - previous);
        previous = r;
        dense_max = std::max(dense_max, r);
      }
      CAPTURE(draw);
      CHECK(std::abs(*report->expected_exact - dense) <= 2 * tv / N + 1e-9 * (1 + scale));
      CHECK(*report->quadrature_error ==
            doctest::Approx(std::abs(report->expected - *report->expected_exact)));
      CHECK(report->worst.regret >= dense_max - 1e-9 * (1 + scale));
      CHECK(report->worst.regret >= report->worst.sampled);
    }
  }
  MESSAGE("policy switches located over the draws: ", switches);
  CHECK(switches > 0);  // the comparison is not only of linear integrands
}

TEST_CASE(
    "regret: the warm-started probes give the regret a cold plan gives, greedy and soft, random theta") {
  // EvaluateRegret plans each probe from the nearest probed preference's values with one
  // reused planner; DeployedValueAt plans cold with its own. Same policy, same numbers.
  RegisterBuiltinDomains();
  Rng rng(DeriveSeed(32, 13));
  for (const std::string name : {"toy", "deep-sea-treasure", "four-room", "slippery-ring"}) {
    CAPTURE(name);
    const SmallRegretCase c(name, 7);
    const auto& domain = c.domain;
    const auto& view = c.view;
    const auto& ref = c.ref;
    const double scale = c.scale();
    const PwOptions& pw = c.pw;
    const Quadrature& q = c.q;
    for (const PolicyKind policy : {PolicyKind::kGreedy, PolicyKind::kSoft}) {
      EvaluationOptions o;
      o.policy = policy;
      const std::string kind = ToString(policy);
      CAPTURE(kind);
      for (int draw = 0; draw < 3; ++draw) {
        CAPTURE(draw);
        const Eigen::VectorXd theta = RandomTheta(*domain, rng);
        const auto report = EvaluateRegret(*view, theta, q, &pw, o);
        REQUIRE(report);
        REQUIRE(report->per_w.size() == q.points.size());
        for (std::size_t i = 0; i < q.points.size(); ++i) {
          const Preference& w = q.points[i];
          const double cold = ref->VStar(w) - w.dot(DeployedValueAt(*domain, theta, w, o).V);
          CHECK(report->per_w[i] == doctest::Approx(cold).epsilon(1e-9).scale(1 + scale));
        }
        // Soft: the worst case is attained at its w. Greedy: at a switch of the deployed
        // policy it is a one-sided limit (docs/math.md), so a cold plan a bisection bracket
        // (10⁻⁶ of the interval) to either side attains it, up to the regret's slope × that.
        const auto cold_regret = [&](double x) {
          const Preference w = PreferenceFromScalar(x);
          return ref->VStar(w) - w.dot(DeployedValueAt(*domain, theta, w, o).V);
        };
        const double x = report->worst.w[0], h = 1e-6 * 0.85;
        if (policy == PolicyKind::kSoft) {
          CHECK(report->worst.regret == doctest::Approx(cold_regret(x)).epsilon(1e-9).scale(1 + scale));
        } else {
          CHECK(report->worst.regret >= cold_regret(x) - 1e-9 * (1 + scale));
          const double sides =
              std::max(cold_regret(std::max(0.1, x - h)), cold_regret(std::min(0.95, x + h)));
          CHECK(report->worst.regret == doctest::Approx(sides).epsilon(1e-5).scale(1 + scale));
        }
      }
    }
  }
}

TEST_CASE("regret: V*'s exact integral under beta and union densities matches a dense weighted sum") {
  RegisterBuiltinDomains();
  const auto domain = Small("deep-sea-treasure");
  const auto view = ViewDecisionDomain(*domain);
  const auto ref = RegretReferenceFor(*domain);
  for (const char* spec : {"beta:2:5", "uniform:0.05:0.3+beta:3:2:0.4:0.9", "normal:0.6:0.1:0.3:1"}) {
    CAPTURE(spec);
    PwOptions pw;
    pw.spec = spec;
    pw.points = 5;
    const auto report = EvaluateRegret(*view, std::nullopt, MakeQuadrature(pw), &pw, EvaluationOptions{});
    REQUIRE(report);
    REQUIRE(report->V_star_exact);
    double num = 0.0, den = 0.0;
    for (const auto& t : AdaptiveIntervalTerms(pw)) {
      const int N = 200000;
      for (int i = 0; i < N; ++i) {
        const double x = t.lo + (t.hi - t.lo) * (i + 0.5) / N, c = (t.hi - t.lo) / N * t.density(x);
        num += c * ref->VStar(PreferenceFromScalar(x));
        den += c;
      }
    }
    CHECK(*report->V_star_exact == doctest::Approx(num / den).epsilon(1e-7));
    CHECK(*report->V_star_reference_error < 1e-9 * (1 + std::abs(*report->V_star_exact)));
  }
}

TEST_CASE("regret: V* pointwise (the CCS over its budget) equals the CCS's surface at random w") {
  RegisterBuiltinDomains();
  Rng rng(DeriveSeed(32, 13));
  for (const char* name : {"deep-sea-treasure", "slippery-ring", "resource-gathering"}) {
    CAPTURE(name);
    const auto domain = Small(name);
    const RegretReference exact(domain->true_problem(), domain->true_transitions());
    const RegretReference pointwise(domain->true_problem(), domain->true_transitions(), 1);
    REQUIRE(exact.exact_ccs());
    REQUIRE_FALSE(pointwise.exact_ccs());
    for (int t = 0; t < 50; ++t) {
      const Preference w = RandomWeight(exact.num_bases(), rng);
      CHECK(pointwise.VStar(w) == doctest::Approx(exact.VStar(w)).epsilon(1e-9).scale(exact.value_scale));
    }
  }
}

TEST_CASE("regret: the reference is computed once per true MDP, and LQR domains get none") {
  RegisterBuiltinDomains();
  const auto a = Small("deep-sea-treasure"), b = Small("deep-sea-treasure");
  const auto ra = RegretReferenceFor(*a);
  const int computed = RegretReferencesComputed();
  CHECK(RegretReferenceFor(*b) == ra);
  CHECK(RegretReferencesComputed() == computed);
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kLqr)) {
    CAPTURE(info.name);
    const auto lqr = CreateDecisionDomain(info.name);
    PwOptions pw;
    pw.spec = lqr->defaults().pw;
    pw.points = lqr->defaults().pw_points;
    pw.bases = lqr->num_bases();
    CHECK_FALSE(EvaluateRegret(*lqr, std::nullopt, MakeQuadrature(pw), &pw, EvaluationOptions{}).has_value());
  }
}

namespace {

// The fields every writer's "regret" object must hold, finite.
void CheckRegretObject(const nlohmann::json& r, std::size_t nodes) {
  REQUIRE(r.is_object());
  for (const char* key : {"expected", "J_avg_exact", "V_star_avg", "ccs_epsilon"})
    CHECK_MESSAGE((r.at(key).is_number() && std::isfinite(r.at(key).get<double>())), key);
  CHECK(r.at("ccs_entries").get<int>() >= 0);
  CHECK(r.at("reference").get<std::string>().rfind("V*(w): ", 0) == 0);
  CHECK(r.at("per_w").size() == nodes);
  CHECK(std::isfinite(r.at("worst").at("regret").get<double>()));
  CHECK(r.at("worst").at("regret").get<double>() >= r.at("worst").at("sampled").get<double>());
  for (const char* key : {"captured", "expected_exact", "V_star_exact", "soft_gap"})
    CHECK_MESSAGE((r.at(key).is_null() || std::isfinite(r.at(key).get<double>())), key);
}

}  // namespace

TEST_CASE("regret: train and evaluate JSON carry the regret object, finite, and the train text prints it") {
  RegisterBuiltinDomains();
  const auto domain = Small("deep-sea-treasure");
  TrainSettings s = DefaultSettings(*domain, Method::kDf);
  s.adam.iterations = 2;
  s.restarts = 1;
  const TrainResult r = Train(*domain, s);
  const nlohmann::json j = cli::TrainResultJson(*domain, "deep-sea-treasure", {}, s, r);
  REQUIRE(j.contains("regret"));
  CheckRegretObject(j["regret"], r.test.per_w.size());
  // Not simulated: the exact returns are the row's own J.
  CHECK_FALSE(j["regret"]["simulated_headline"].get<bool>());
  for (std::size_t i = 0; i < r.test.per_w.size(); ++i)
    CHECK(j["regret"]["J_exact"][i].get<double>() == doctest::Approx(r.test.per_w[i].J).epsilon(1e-9));
  CHECK(j["regret"]["J_avg_exact"].get<double>() == doctest::Approx(j["J_avg"].get<double>()).epsilon(1e-9));

  cli::SolverFlags solver;
  solver.domain = "deep-sea-treasure";
  DeployedEvaluation e;
  const cli::EvaluateSettings points{solver, {}, {"0.3", "0.8"}, "greedy"};
  const nlohmann::json ej =
      cli::DeployedEvaluationJson(*domain, "deep-sea-treasure", points, std::nullopt, &e);
  CheckRegretObject(ej["regret"], 2);
  CHECK(ej["regret"]["worst"]["method"] == "points");
  CHECK(ej["regret"]["expected_exact"].get<double>() == ej["regret"]["expected"].get<double>());

  const auto text = test::RunRdfl("train --domain toy --method mle");
  REQUIRE(text.status == 0);
  CHECK(text.out.find("E[regret] = ") != std::string::npos);
}

TEST_CASE("regret: compare's results and table carry regret per region, with RDF - DF") {
  const std::string out = test::Scratch("regret_compare.json");
  const auto r = test::RunRdfl(
      "compare --domain deep-sea-treasure --iterations 2 --restarts 1 --lambda 1 "
      "--eval-pw uniform:0.3:0.6 --out " +
      out);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("regret against V*(w)") != std::string::npos);
  CHECK(r.out.find("rdf - df, E[regret]:") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::ReadText(out));
  REQUIRE(j["results"].size() == 4);
  for (const auto& row : j["results"]) {
    CAPTURE(row["method"]);
    REQUIRE(row["regions"].size() == 2);
    for (const auto& region : row["regions"]) CheckRegretObject(region["regret"], region["per_w"].size());
    CHECK(row["regions"][0]["regret"] == row["regret"]);
  }
}
