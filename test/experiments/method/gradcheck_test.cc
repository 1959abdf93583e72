// The gradient checker's statistical acceptance (issue 14): for every registered domain
// and the windy-corridor example plugin, at 20 θ drawn uniformly in the model's box and
// at preferences covering both ends of [0, 1] (the simplex's vertices and interior points
// for K > 2), a correct IFT gradient never fails (DF at every point, RDF at fewer), and
// the same gradient with one component perturbed by a relative 1e-4 (the test-only fault
// hook, GradientCheckOptions::test_fault_component) is caught by the finite-difference
// comparison at every one of those points. Also: the false-failure class of the issue
// (a gradient small against |J|) passes at default settings, and the flags validate.
#include "experiments/method/gradcheck.h"

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "core/plugin_api.h"
#include "core/preference.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "test/test_util.h"

extern "C" const RdflPluginInfo* rdfl_plugin_info();  // docs/examples/windy-corridor, compiled in

using namespace rdfl;

namespace {

// The example plugin's registration, run in-process (its source is compiled into this
// binary: a dlopen'ed plugin would register into librdfl.so's registry, not ours).
class LocalRegistrar final : public PluginRegistrar {
 public:
  void AddDomain(std::string name, std::string, DomainFactory factory) override {
    factories[std::move(name)] = std::move(factory);
  }
  std::map<std::string, DomainFactory> factories;
};

struct SweepDomain {
  std::string name;
  std::unique_ptr<Domain> domain;
};

// Every registered domain (small options where a domain is big, so the sweep stays in
// seconds) and the example plugin's.
std::vector<SweepDomain> AllDomains() {
  RegisterBuiltinDomains();
  const std::map<std::string, std::vector<std::string>> small = {
      {"navigation", {"size=4"}},
      {"toy", {"spacing=1"}},
      {"mountain-car", {"model_nodes=3", "true_nodes=9", "eval_starts=4"}},
      {"cancer", {"mtd_nodes=4", "conc_nodes=2", "rollouts=1"}},
  };
  std::vector<SweepDomain> out;
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    DomainConfig config;
    if (small.count(info.name))
      for (const auto& kv : small.at(info.name)) config.Set(kv);
    out.push_back({info.name, DomainRegistry::Global().Create(info.name, config)});
  }
  for (const auto& [name, options] : test::BasesVariants()) {  // K = 3 options of built-in domains
    DomainConfig config;
    if (small.count(name))
      for (const auto& kv : small.at(name)) config.Set(kv);
    std::string label = name;
    for (const auto& kv : options) config.Set(kv), label += " " + kv;
    out.push_back({label, DomainRegistry::Global().Create(name, config)});
  }
  LocalRegistrar registrar;
  const RdflPluginInfo* plugin = rdfl_plugin_info();
  REQUIRE(plugin->api_version == kPluginApiVersion);
  plugin->register_domains(registrar);
  for (auto& [name, factory] : registrar.factories) out.push_back({name, factory(DomainConfig{})});
  return out;
}

// θ uniform in the model's box; an infinite bound is replaced by default θ ± 3 (logits:
// probabilities from ~e^-3 to ~e^3 of their neighbours'), the documented box of the test.
std::vector<Eigen::VectorXd> DrawThetas(const ModelClass& model, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const Eigen::VectorXd d = model.default_theta();
  Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    if (!std::isfinite(lo[j])) lo[j] = d[j] - 3.0;
    if (!std::isfinite(hi[j])) hi[j] = d[j] + 3.0;
  }
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd t(d.size());
    for (Eigen::Index j = 0; j < d.size(); ++j)
      t[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    out.push_back(t);
  }
  return out;
}

// Both ends of [0, 1] and three interior points (K = 2); for K > 2 the vertices of the
// simplex, its centre and a point between.
std::vector<Preference> Preferences(int K) {
  std::vector<Preference> out;
  if (K == 2) {
    for (double w : {0.0, 0.25, 0.5, 0.75, 1.0}) out.push_back(PreferenceFromScalar(w));
    return out;
  }
  for (int k = 0; k < K; ++k) out.push_back(Preference::Unit(K, k));
  out.push_back(Preference::Constant(K, 1.0 / K));
  Preference mixed = Preference::LinSpaced(K, 1.0, static_cast<double>(K));
  out.push_back(mixed / mixed.sum());
  return out;
}

int LargestComponent(const Eigen::VectorXd& g) {
  Eigen::Index j = 0;
  g.cwiseAbs().maxCoeff(&j);
  return static_cast<int>(j);
}

struct Tally {
  int points = 0, false_failures = 0, faults = 0, faults_caught = 0, old_false_failures = 0, flat = 0,
      not_judged = 0, unresolved = 0;
  double seconds = 0.0;
};

// One point: the clean check must pass, the faulted one must fail in the FD comparison at
// the faulted component. The old criterion (central differences at ∛ε, normwise 1e-6,
// GradMode::kFd) is recorded alongside, to show the false alarms it raised.
void CheckPoint(const SweepDomain& d, const std::vector<PreferenceTerm>& terms, const Eigen::VectorXd& theta,
                Tally* tally) {
  const ObjectiveOptions options;
  const GradientCheckReport r = CheckGradient(*d.domain, terms, theta, options);
  ++tally->points;
  INFO("domain ", d.name, ", theta [", theta.transpose(), "], w ", FormatPreference(terms.back().w), ", ",
       terms.size(), " terms");
  for (const auto& line : r.log) MESSAGE(line);
  for (const auto& line : r.warnings) MESSAGE(line);
  CHECK(r.ok);
  if (!r.ok) ++tally->false_failures;
  if (!r.warnings.empty()) ++tally->not_judged;
  {
    ObjectiveOptions fd = options;
    fd.grad_mode = GradMode::kFd;
    const Eigen::MatrixXd* dirs = r.directional ? &r.directions : nullptr;
    const Eigen::VectorXd old_fd =
        DecisionObjective(*d.domain, terms, fd).Evaluate(theta, true, dirs).gradient;
    if (!(RelativeError(r.ift, old_fd) <= 1e-6)) ++tally->old_false_failures;
  }
  // The fault: the largest component of ∇J off by a relative 1e-4.
  ObjectiveOptions ift = options;
  const Eigen::VectorXd g = DecisionObjective(*d.domain, terms, ift).Evaluate(theta, true).gradient;
  GradientCheckOptions faulty;
  faulty.test_fault_component = LargestComponent(g);
  faulty.test_fault_relative = 1e-4;
  // Where J is flat to round-off (soft policies saturated: |∇J| ~ 1e-20), the fault,
  // 1e-4 of that, changes J by far less than its noise over any step: no finite
  // difference can see it. Those points are counted, and must pass, but are not faults.
  if (1e-4 * g.cwiseAbs().maxCoeff() < 100.0 * r.gradient_floor) {
    ++tally->flat;
    return;
  }
  // Where the clean check reports a resolution coarser than the fault (a steep feature of J
  // next to θ: the toy's policy switching near c = 3.5 with spacing 1), the checker has said
  // it cannot see a 1e-4 error there; such points are counted, and must be few.
  if (!(r.resolution < 1e-4)) {
    ++tally->unresolved;
    return;
  }
  const GradientCheckReport f = CheckGradient(*d.domain, terms, theta, options, faulty);
  ++tally->faults;
  INFO("fault in component ", faulty.test_fault_component, " (|g| ", g.cwiseAbs().maxCoeff(), ", floor ",
       r.gradient_floor, "), resolution ", f.resolution);
  CHECK_FALSE(f.fd_passed);
  if (!f.fd_passed) ++tally->faults_caught;
  if (!f.directional) CHECK(f.worst == faulty.test_fault_component);
}

// The sweep's promise: no false failure; every fault caught where the checker's stated
// resolution can see it; and few points where it cannot (at most 1 in 50).
void Report(const char* label, const Tally& tally) {
  MESSAGE(std::string(label), ": ", tally.points, " (domain, theta, w) points, ", tally.false_failures,
          " false failures (old checker: ", tally.old_false_failures, "), ", tally.flat,
          " flat to round-off, ", tally.unresolved, " where the resolution is coarser than the fault, ",
          tally.not_judged, " with a component not judged, faults caught ", tally.faults_caught, "/",
          tally.faults, ", ", tally.seconds, " s");
  CHECK(tally.false_failures == 0);
  CHECK(tally.faults_caught == tally.faults);
  CHECK(50 * tally.unresolved <= tally.points);
}

}  // namespace

TEST_CASE("gradcheck sweep: no false failures and a 1e-4 fault caught, every domain, 20 theta x 5 w (DF)" *
          doctest::test_suite("statistical")) {
  const auto start = std::chrono::steady_clock::now();
  Tally tally;
  std::uint64_t seed = 14;
  for (const auto& d : AllDomains()) {
    const int K = d.domain->problem().num_bases();
    for (const auto& theta : DrawThetas(d.domain->model(), 20, ++seed))
      for (const auto& w : Preferences(K)) CheckPoint(d, DfTerms(w), theta, &tally);
  }
  tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Report("DF sweep", tally);
}

TEST_CASE("gradcheck sweep: no false failures and a 1e-4 fault caught, every domain, RDF" *
          doctest::test_suite("statistical")) {
  const auto start = std::chrono::steady_clock::now();
  Tally tally;
  std::uint64_t seed = 1400;
  for (const auto& d : AllDomains()) {
    const int K = d.domain->problem().num_bases();
    const DomainDefaults defaults = d.domain->defaults();
    const Quadrature q = MakeQuadrature(PwOptions{defaults.pw, 3, QuadratureRule::kTrapezoid, K});
    const std::vector<Preference> ws = Preferences(K);
    for (const auto& theta : DrawThetas(d.domain->model(), 4, ++seed))
      for (const Preference& w : {ws.front(), ws.back()}) CheckPoint(d, RdfTerms(q, w, 0.5), theta, &tally);
  }
  tally.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Report("RDF sweep", tally);
}

// The false-failure class: a correct gradient that is small against |J| (there the
// fixed-step FD's noise, ~ tol·|J|/h, dominated a fixed relative tolerance). On the toy
// (one parameter) a scan of c finds where |dJ/dc| / |J| crosses 1e-4 (the tails of its
// policy switches), refined by bisection; at every such crossing, for every w of the
// sweep, the check must pass at default settings and catch the 1e-4 fault.
TEST_CASE(
    "gradcheck: a correct gradient small against |J| passes at default settings, a 1e-4 fault is caught") {
  int found = 0, old_failures = 0;
  for (const auto& d : AllDomains()) {
    if (d.name != "toy") continue;
    const ModelClass& model = d.domain->model();
    for (const Preference& w : Preferences(2)) {
      const auto terms = DfTerms(w);
      DecisionObjective objective(*d.domain, terms, ObjectiveOptions{});
      auto excess = [&](double c) {  // log(|g| / |J|) − log(1e-4)
        const ObjectiveValue v = objective.Evaluate(Eigen::VectorXd::Constant(1, c), true);
        return std::log(std::abs(v.gradient[0]) / std::abs(v.value)) - std::log(1e-4);
      };
      const double lo = model.lower_bounds()[0] + 0.01, hi = model.upper_bounds()[0] - 0.01;
      double a = lo, fa = excess(a);
      for (int i = 1; i <= 60; ++i) {
        const double b = lo + i * (hi - lo) / 60, fb = excess(b);
        if (std::isfinite(fa) && std::isfinite(fb) && fa * fb < 0) {
          double x = a, y = b, fx = fa;
          for (int it = 0; it < 40; ++it) {
            const double m = 0.5 * (x + y), fm = excess(m);
            if (fm * fx > 0)
              x = m, fx = fm;
            else
              y = m;
          }
          const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, 0.5 * (x + y));
          // The toy's P_θ interpolates s + c on a grid of spacing 1 (AllDomains): at integer c
          // it has a kink, where dJ/dc jumps through the crossing; not a smooth point.
          if (std::abs(theta[0] - std::round(theta[0])) < 1e-3) {
            a = b, fa = fb;
            continue;
          }
          const ObjectiveValue v = objective.Evaluate(theta, true);
          INFO("toy, w ", FormatPreference(w), ", c = ", theta[0], ": dJ/dc ", v.gradient[0], ", J ",
               v.value);
          REQUIRE(std::abs(v.gradient[0]) < 2e-4 * std::abs(v.value));
          ++found;
          const GradientCheckReport r = CheckGradient(*d.domain, terms, theta, ObjectiveOptions{});
          for (const auto& line : r.log) MESSAGE(line);
          CHECK(r.ok);
          CHECK(r.warnings.empty());
          ObjectiveOptions fd;
          fd.grad_mode = GradMode::kFd;
          const Eigen::VectorXd old_fd =
              DecisionObjective(*d.domain, terms, fd).Evaluate(theta, true).gradient;
          if (!(RelativeError(r.ift, old_fd) <= 1e-6)) ++old_failures;
          GradientCheckOptions faulty;
          faulty.test_fault_component = 0;
          faulty.test_fault_relative = 1e-4;
          CHECK_FALSE(CheckGradient(*d.domain, terms, theta, ObjectiveOptions{}, faulty).fd_passed);
        }
        a = b, fa = fb;
      }
    }
  }
  MESSAGE(found, " points with |dJ/dc| = 1e-4 |J| on the toy, ", old_failures,
          " failed by the old criterion");
  CHECK(found >= 3);
}

TEST_CASE("gradcheck CLI: --rtol, --atol, --fd-step validated in one line, --w refused naming --w-train") {
  using rdfl::test::CheckOneLineInputError;
  using rdfl::test::RunRdfl;
  const std::string g = "gradcheck --domain toy ";
  for (const auto& [flags, needle] : std::vector<std::pair<std::string, std::string>>{
           {"--rtol -1", "--rtol: must be a number in [0, 1)"},
           {"--rtol 1", "--rtol: must be a number in [0, 1)"},
           {"--rtol nan", "--rtol"},
           {"--rtol x", "--rtol"},
           {"--atol -1e-3", "--atol: must be a finite number >= 0"},
           {"--atol inf", "--atol"},
           {"--fd-step 0", "--fd-step: expected 'auto' or a step in (0, 0.1]"},
           {"--fd-step 0.5", "--fd-step: expected 'auto' or a step in (0, 0.1]"},
           {"--fd-step fast", "--fd-step: expected 'auto' or a step in (0, 0.1]"},
           {"--w 0.5", "--w: gradcheck's preference flag is --w-train"},
           {"--w-train 2", "--w-train"}}) {
    INFO(flags);
    CheckOneLineInputError(RunRdfl(g + flags), needle);
  }
}

TEST_CASE("gradcheck CLI: the JSON carries the settings and the per-component table, for df and rdf") {
  for (const std::string& extra : {std::string("--objective df --w-train 0"), std::string("--objective rdf"),
                                   std::string("--fd-step 1e-4 --rtol 1e-5 --atol 1e-12")}) {
    const auto r =
        rdfl::test::RunRdfl("gradcheck --json --domain navigation --domain-option size=4 " + extra);
    INFO(extra, r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["ok"] == true);
    CHECK(j["fd_passed"] == true);
    REQUIRE(j["components"].size() == 4);
    for (const auto& c : j["components"]) {
      for (const char* key : {"index", "ift", "fd", "unrolled", "abs_error", "rel_error", "fd_error",
                              "tolerance", "fd_step", "fd_evaluations", "passed"})
        CHECK(c.contains(key));
      CHECK(c["abs_error"].get<double>() <= c["tolerance"].get<double>());
    }
    const auto& s = j["settings"];
    if (extra.find("--fd-step") != std::string::npos) {
      CHECK(s["fd_step"].get<double>() == 1e-4);
      CHECK(s["rtol"].get<double>() == 1e-5);
      CHECK(s["atol"].get<double>() == 1e-12);
    } else {
      CHECK(s["fd_step"] == "auto");
      CHECK(s["rtol"].get<double>() == 1e-6);
      CHECK(s["atol"].get<double>() == 0.0);
    }
    CHECK(j["worst"].get<int>() >= 0);
    CHECK(j["resolution"].get<double>() < 1e-4);
  }
}

// A θ where the model is not differentiable: the toy interpolates s + c·a linearly between
// grid nodes 0.5 apart, so at c = 4 every s + c·a is a node and J has a kink. There
// the central difference is the mean of the two one-sided derivatives, which the exact
// gradient (one branch, like the IFT's Jets) is not: before the one-sided re-judging,
// `gradcheck --domain toy --objective rdf --tau 0.1 --theta 4` failed with relative error 1.
// Now the IFT must match one side and say so; a 1e-4 fault there must still be caught, and
// off the nodes no kink may be reported.
TEST_CASE("gradcheck at a kink: theta on a node of the toy's piecewise-linear model, one side at a time" *
          doctest::test_suite("statistical")) {
  RegisterBuiltinDomains();
  const auto toy = DomainRegistry::Global().Create("toy", DomainConfig{});
  const Preference w = PreferenceFromScalar(1.0);
  const Quadrature q = MakeQuadrature(PwOptions{"uniform:0.5:1", 3, QuadratureRule::kTrapezoid, 2});
  int kinks = 0, points = 0;
  for (double tau : {0.1})
    for (double c : {4.0, 4.1})
      for (const auto& terms : {DfTerms(w), RdfTerms(q, w, 1.0)}) {
        ObjectiveOptions options;
        options.tau = tau;
        const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, c);
        const GradientCheckReport r = CheckGradient(*toy, terms, theta, options);
        INFO("tau ", tau, ", c ", c, ", ", terms.size(), " terms");
        for (const auto& line : r.log) MESSAGE(line);
        CHECK(r.ok);
        ++points;
        const GradientComponentCheck& k = r.components[0];
        if (c == 4.1) CHECK_FALSE(k.kink);
        if (k.kink) {
          ++kinks;
          CHECK(k.side != 0);
          CHECK(std::abs(k.ift - (k.side > 0 ? k.forward : k.backward)) <= k.tolerance);
          CHECK(r.warnings.size() == 1);
          if (!r.warnings.empty()) CHECK(r.warnings[0].find("kink") != std::string::npos);
        }
        if (std::abs(k.ift) < 100.0 * r.gradient_floor) continue;  // a fault of 1e-4 of it is invisible
        GradientCheckOptions faulty;
        faulty.test_fault_component = 0;
        faulty.test_fault_relative = 1e-4;
        CHECK_FALSE(CheckGradient(*toy, terms, theta, options, faulty).fd_passed);
      }
  MESSAGE(kinks, " of ", points, " points on the nodes showed a kink");
  CHECK(kinks > 0);
}
