// The LQR planner family behind the methods layer: the registry's families, every
// registered LQR domain gradient-checked (adjoint vs forward Jets vs finite differences,
// Taylor remainder) at random θ and preferences, the refusal of the options that do not
// apply, True, the least-squares MLE, and cancer-lqr's simulator against the grid's.
#include <doctest/doctest.h>

#include <random>

#include "core/error.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/cancer/cancer_simulator.h"
#include "domains/cancer_lqr/cancer_lqr_domain.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/lqr_gradcheck.h"
#include "experiments/method/solver_settings.h"
#include "experiments/method/training.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/run_sweep.h"
#include "test/test_util.h"

using namespace rdfl;

TEST_CASE("the registry holds both families, and each Create refuses the other's domains") {
  RegisterBuiltinDomains();
  auto& registry = DomainRegistry::Global();
  CHECK(registry.Family("cancer-lqr") == DomainFamily::kLqr);
  CHECK(registry.Family("cancer") == DomainFamily::kTabular);
  CHECK_FALSE(registry.List(DomainFamily::kLqr).empty());
  CHECK(registry.List().size() ==
        registry.List(DomainFamily::kLqr).size() + registry.List(DomainFamily::kTabular).size());
  CHECK_THROWS_AS(registry.Create("cancer-lqr"), InputError);
  CHECK_THROWS_AS(registry.CreateLqr("cancer"), InputError);
  CHECK_THROWS_AS(registry.Family("no-such-domain"), InputError);
  DomainConfig unknown;
  unknown.Set("no_such_option=1");
  CHECK_THROWS_AS(registry.CreateLqr("cancer-lqr", unknown), InputError);
}

TEST_CASE("every registered LQR domain: gradients agree every way at 20 random θ and preferences") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kLqr)) {
    auto d = CreateDecisionDomain(info.name);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Eigen::VectorXd lo = d->lower_bounds(), hi = d->upper_bounds();
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd theta(d->num_params());
      for (int j = 0; j < theta.size(); ++j) theta[j] = lo[j] + (0.1 + 0.8 * u(rng)) * (hi[j] - lo[j]);
      Preference w(d->num_bases());
      for (int k = 0; k < w.size(); ++k) w[k] = -std::log(u(rng) + 1e-12);  // uniform on the simplex
      w /= w.sum();
      // Every fourth trial the RDF objective (P(w)'s quadrature plus λ at w).
      std::vector<PreferenceTerm> terms = DfTerms(w);
      if (trial % 4 == 3) terms = RdfTerms(MakeQuadrature({d->defaults().pw, 3}, &w), w, 0.5);
      INFO("domain ", info.name, ", trial ", trial, ", w = ", FormatPreference(w));
      LqrGradientCheckOptions check;
      check.rtol_fd = 1e-5;  // central differences without an error estimate (clipped doses)
      const LqrGradientCheckReport r = CheckLqrGradient(*d, terms, theta, ObjectiveOptions{}, check);
      for (const auto& line : r.log) MESSAGE(line);
      CHECK(r.ok);
      CHECK(r.jets.cwiseAbs().maxCoeff() > 0.0);  // a zero gradient would pass trivially
      CHECK(r.has_adjoint == d->has_true_model());
    }
  }
}

TEST_CASE("the LQR gradient check catches a wrong gradient by the Taylor test") {
  RegisterBuiltinDomains();
  auto d = CreateDecisionDomain("linear-lqr");
  const Eigen::VectorXd theta = d->default_theta();
  auto objective = d->MakeObjective(DfTerms(Preference::Constant(2, 0.5)), ObjectiveOptions{});
  const Eigen::VectorXd g = objective->Evaluate(theta, true).gradient;
  auto f = [&](const Eigen::VectorXd& x) { return objective->Evaluate(x, false).value; };
  const Eigen::VectorXd dir = Eigen::VectorXd::Constant(theta.size(), 0.1);
  CHECK(TaylorRemainderTest(f, theta, g, dir, 0.01).passed);
  const Eigen::VectorXd wrong = g + 0.01 * g.cwiseAbs().maxCoeff() * dir / dir.squaredNorm();
  CHECK_FALSE(TaylorRemainderTest(f, theta, wrong, dir, 0.01).passed);
}

TEST_CASE("LQR domains refuse every tabular-planner option, naming it") {
  RegisterBuiltinDomains();
  const std::vector<std::pair<std::string, std::string>> flags = {{"planner", "value-iteration"},
                                                                  {"lu", "klu"},
                                                                  {"tolerance", "1e-10"},
                                                                  {"threads", "2"},
                                                                  {"reuse", "off"},
                                                                  {"chains", "3"},
                                                                  {"preconditioner", "nearby-lu"},
                                                                  {"krylov-tolerance", "1e-12"},
                                                                  {"krylov-iterations", "5"},
                                                                  {"ilu-iterations", "10"},
                                                                  {"refresh-after", "3"}};
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kLqr)) {
    auto d = CreateDecisionDomain(info.name);
    d->CheckApplicable(ObjectiveOptions{});  // the defaults apply
    for (const auto& [flag, value] : flags) {
      INFO(info.name, " --", flag, " ", value);
      ObjectiveOptions o;
      SetSolverSetting(flag, value, &o);
      const std::string head = flag.rfind("krylov", 0) == 0 ? "--krylov" : "--" + flag;
      CHECK_THROWS_WITH_AS(d->CheckApplicable(o), doctest::Contains(head.c_str()), InputError);
      TrainSettings s = DefaultSettings(*d, Method::kDf);
      s.objective = o;
      CHECK_THROWS_AS(Train(*d, s), InputError);
    }
  }
}

TEST_CASE("True plans with a linear truth and is refused for a simulator truth") {
  RegisterBuiltinDomains();
  auto linear = CreateDecisionDomain("linear-lqr");
  TrainSettings s = DefaultSettings(*linear, Method::kTrue);
  const TrainResult r = Train(*linear, s);
  CHECK(std::isfinite(r.J_train));
  // The true model is the best the class can do at w_train (its truth is in the class).
  TrainSettings mle = DefaultSettings(*linear, Method::kMle);
  CHECK(Train(*linear, mle).J_train <= r.J_train + 1e-3);
  auto simulated = CreateDecisionDomain("cancer-lqr");
  CHECK_THROWS_AS(Train(*simulated, DefaultSettings(*simulated, Method::kTrue)), InputError);
  TrainSettings tol = DefaultSettings(*simulated, Method::kRdf);
  tol.pw_tolerance = 0.01;
  CHECK_THROWS_WITH_AS(Train(*simulated, tol), doctest::Contains("--pw-tolerance"), InputError);
}

TEST_CASE("the least-squares MLE recovers a linear truth in the class") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().CreateLqr("linear-lqr");
  const Eigen::VectorXd theta = d->FitMle(3);
  CHECK((theta - Eigen::Vector3d(-0.2, -0.1, 0.05)).cwiseAbs().maxCoeff() < 0.02);
  CHECK(d->FitMle(3) == theta);  // seeded
}

TEST_CASE("cancer-lqr's truth at doses 0 and 1 is the grid's simulator month, doses clipped to [0, 1]") {
  const Simulator sim = CancerLqrSimulator(0.0);
  const TumourState s{0.4, 6.0, 35.0, 2.0};
  const Eigen::VectorXd x = (Eigen::VectorXd(5) << s.P, s.Q, s.Qp, s.C, 50.0).finished();
  for (int dose : {0, 1}) {
    const TumourState n = SimulateMonth(s, dose);
    const Eigen::VectorXd y = sim.step(x, Eigen::VectorXd::Constant(1, dose), Eigen::VectorXd::Zero(4));
    CHECK(y[0] == doctest::Approx(n.P).epsilon(1e-14));
    CHECK(y[1] == doctest::Approx(n.Q).epsilon(1e-14));
    CHECK(y[2] == doctest::Approx(n.Qp).epsilon(1e-14));
    CHECK(y[3] == doctest::Approx(n.C).epsilon(1e-14));
    CHECK(y[4] == doctest::Approx(s.mtd()).epsilon(1e-14));
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  CHECK(sim.step(x, Eigen::VectorXd::Constant(1, 3.0), zero) ==
        sim.step(x, Eigen::VectorXd::Constant(1, 1.0), zero));
  CHECK(sim.step(x, Eigen::VectorXd::Constant(1, -2.0), zero) ==
        sim.step(x, Eigen::VectorXd::Constant(1, 0.0), zero));
}

TEST_CASE("cancer-lqr: DF learns, and its deployed return beats its start") {
  RegisterBuiltinDomains();
  auto d = CreateDecisionDomain("cancer-lqr");
  TrainSettings s = DefaultSettings(*d, Method::kDf);
  s.restarts = 1;
  s.adam.iterations = 20;
  const TrainResult r = Train(*d, s);
  REQUIRE(r.improved.has_value());
  CHECK(*r.improved);
  CHECK(std::isfinite(r.test.J_avg));
}

TEST_CASE("LQR per-basis returns add up to the deployed return, and a sweep runs on an LQR domain") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kLqr)) {
    INFO(info.name);
    auto d = CreateDecisionDomain(info.name);
    const Preference w = ParsePreference("0.3", d->num_bases(), "w");
    EvaluationOptions options;
    for (PolicyKind kind : {PolicyKind::kGreedy, PolicyKind::kSoft}) {
      options.policy = kind;
      const Eigen::VectorXd V = d->DeployedBasisReturns(d->default_theta(), w, options);
      CHECK(w.dot(V) == doctest::Approx(d->DeployedReturn(d->default_theta(), w, options)).epsilon(1e-10));
    }
  }
  auto d = CreateDecisionDomain("linear-lqr");
  SweepDefinition def;
  def.domain = "linear-lqr";
  def.base = DefaultSettings(*d, Method::kDf);
  def.base.adam.iterations = 3;
  def.base.restarts = 1;
  def.methods = {Method::kDf, Method::kMle, Method::kRdf, Method::kTrue};
  def.lambdas = {1.0};
  def.pws = {def.base.pw};
  def.w_trains = {def.base.w_train};
  def.seeds = 2;
  def.root_seed = 5;
  SweepRunOptions run;
  run.out_dir = test::Scratch("lqr_sweep");
  run.manifest_ini = "# lqr_domain_test\n";
  RunSweep(def, run);
  const auto rows = ResultsStore::ReadRows(run.out_dir);
  CHECK(rows.size() == 8);
  for (const auto& row : rows) {
    CHECK(row["EUM"].is_number());
    for (const auto& p : row["per_w"]) {
      const double w1 = p["w"].get<double>();  // two bases: the weight of the first
      const double total = w1 * p["V"][0].get<double>() + (1.0 - w1) * p["V"][1].get<double>();
      CHECK(total == doctest::Approx(p["J"].get<double>()).epsilon(1e-9));
    }
  }
}
