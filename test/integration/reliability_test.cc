// The reliability promises of docs/reliability.md that no other test file proves: config
// files, optimiser NaN handling, probabilities out of range, ill-conditioned solves,
// atomic output under SIGKILL, the health record, and sweep determinism across --threads.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/adam.h"
#include "core/error.h"
#include "core/registry.h"
#include "core/transitions.h"
#include "domains/builtin.h"
#include "experiments/io/json_io.h"
#include "experiments/method/gradcheck.h"
#include "experiments/sweep/results_store.h"
#include "solvers/sparse_lu.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::MessageOf;
using test::RunCommand;
using test::RunRdfl;

namespace {

std::string WriteTemp(const std::string& name, const std::string& contents) {
  const std::string path = test::Scratch("reliability_" + name);
  std::ofstream(path) << contents;
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("config files: unknown keys, missing '=', repeated or mistyped values are one line and exit 2") {
  struct Case {
    const char* name;
    const char* contents;
    const char* expect;  // in the message
  };
  const Case cases[] = {
      {"unknown.ini", "domain = toy\nno-such-flag = 3\n", "no-such-flag"},
      {"noequals.ini", "domain = toy\niterations\n", "--config"},
      {"repeated.ini", "domain = toy\ndomain = cancer\n", "--config"},
      {"mistyped.ini", "domain = toy\nrestarts = many\n", "--restarts"},
      {"badpw.ini", "domain = toy\npw = uniform:0.9:0.1\n", "--pw"},
  };
  for (const auto& c : cases) {
    const std::string path = WriteTemp(c.name, c.contents);
    const auto r = RunRdfl("train --method df --iterations 1 --config " + path);
    INFO(std::string(c.name));
    test::CheckOneLineInputError(r, c.expect);
    std::remove(path.c_str());
  }
  test::CheckOneLineInputError(RunRdfl("train --config /tmp/rdfl_reliability_does_not_exist.ini"),
                               "--config: cannot read");
}

TEST_CASE("Boost's message placeholders in a flag, value or config line are refused, never a hang") {
  // Found by fuzz_config: Boost.Program_options 1.74 loops forever formatting the error
  // for an unknown option named '%canonical_option%' (test/fuzz/corpus/config/boost_placeholder_hang).
  for (const std::string args : {"train --%canonical_option%", "train --domain toy --x%option%y=1",
                                 "sweep --domain toy --out /tmp/x --pw %value%"}) {
    const auto r = RunCommand("timeout 20 " + std::string(RDFL_BINARY) + " " + args);
    INFO(args);
    test::CheckOneLineInputError(r, "is not accepted in flags or values");
  }
  const std::string path = WriteTemp("placeholder.ini", "domain = toy\nx%canonical_option%y = 3\n");
  test::CheckOneLineInputError(
      RunCommand("timeout 20 " + std::string(RDFL_BINARY) + " train --config " + path),
      "--config '" + path + "': '%canonical_option%' is not accepted");
  std::remove(path.c_str());
}

TEST_CASE("Adam: a NaN step is rolled back with a halved step, counted, and never accepted") {
  // f(θ) = −(θ − 3)² is finite only for θ < 2: the optimum is out of reach, so Adam must
  // keep stepping into the NaN region and back off.
  int nan_calls = 0;
  const ObjectiveFn f = [&](const Eigen::VectorXd& x) {
    ValueAndGradient vg;
    vg.gradient = Eigen::VectorXd::Constant(1, -2.0 * (x[0] - 3.0));
    vg.value = -(x[0] - 3.0) * (x[0] - 3.0);
    if (x[0] >= 2.0) {
      vg.value = std::numeric_limits<double>::quiet_NaN();
      ++nan_calls;
    }
    return vg;
  };
  AdamOptions o;
  o.iterations = 60;
  o.learning_rate = 0.5;
  const AdamResult r = MaximizeAdam(f, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, -10),
                                    Eigen::VectorXd::Constant(1, 10), o, "test");
  CHECK(r.rollbacks > 0);
  CHECK(r.rollbacks == nan_calls);
  CHECK(r.theta[0] < 2.0);
  CHECK(r.theta[0] > 1.5);  // it still got close to the edge of the finite region
  for (double v : r.history) CHECK(std::isfinite(v));

  // NaN everywhere but the start: a clear error after max_rollbacks successive halvings.
  const ObjectiveFn nan_after_start = [](const Eigen::VectorXd& x) {
    ValueAndGradient vg{x[0] == 0.0 ? 0.0 : std::numeric_limits<double>::quiet_NaN(),
                        Eigen::VectorXd::Ones(1)};
    return vg;
  };
  o.max_rollbacks = 5;
  const std::string msg = MessageOf<NumericalError>([&] {
    MaximizeAdam(nan_after_start, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, -1),
                 Eigen::VectorXd::Constant(1, 1), o, "df restart 0");
  });
  CHECK(msg.find("df restart 0: 6 successive Adam steps gave NaN/Inf at iteration 1") == 0);
  // NaN at the start point is refused at once.
  const ObjectiveFn nan_start = [](const Eigen::VectorXd&) {
    return ValueAndGradient{std::numeric_limits<double>::infinity(), Eigen::VectorXd::Ones(1)};
  };
  CHECK(MessageOf<NumericalError>([&] {
          MaximizeAdam(nan_start, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, -1),
                       Eigen::VectorXd::Constant(1, 1), o, "mle");
        }).find("NaN/Inf at the starting point") != std::string::npos);
}

TEST_CASE("probabilities below 0 or above 1 are named by state and action") {
  TransitionsD P =
      TransitionsFromTriplets(4, 2, {{0, 0, 0.5}, {0, 1, 0.5}, {1, 1, 1.0}, {2, 0, 1.0}, {3, 1, 1.0}});
  CHECK_NOTHROW(ValidateTransitions(P, 2, "model"));
  P.values[2] = -0.25;  // row 1 = (s=0, a=1)
  CHECK(MessageOf<NumericalError>([&] { ValidateTransitions(P, 2, "model"); }) ==
        "model: P(s'=1 | s=0, a=1) = -0.25 is not a probability");
  P.values[2] = 1.5;
  CHECK(MessageOf<NumericalError>([&] {
          ValidateTransitions(P, 2, "model");
        }).find("= 1.5 is not a probability") != std::string::npos);
  P.values[2] = std::numeric_limits<double>::infinity();
  CHECK(MessageOf<NumericalError>([&] { ValidateTransitions(P, 2, "model"); }).find("s=0, a=1") !=
        std::string::npos);
}

TEST_CASE("an ill-conditioned system is refused by every LU backend, never solved into a wrong answer") {
  // [[1, 1], [1, 1 + 1e-17]]: singular in double precision.
  CsrMatrix A;
  A.n = 2;
  A.row_ptr = {0, 2, 4};
  A.col = {0, 1, 0, 1};
  A.val = {1.0, 1.0, 1.0, 1.0 + 1e-17};
  for (const auto backend : {LuBackend::kUmfpack, LuBackend::kKlu, LuBackend::kEigen}) {
    INFO(ToString(backend));
    auto lu = MakeSparseLu(backend);
    const std::string msg =
        MessageOf<NumericalError>([&] { lu->Factorize(A, "policy evaluation at w = 0.5"); });
    CHECK(msg.find("policy evaluation at w = 0.5") == 0);
    CHECK((msg.find("singular") != std::string::npos || msg.find("failed") != std::string::npos));
  }
}

TEST_CASE("atomic output: a writer killed at any moment leaves the old file or the new one, whole") {
  const std::string path = test::Scratch("reliability_atomic.json");
  const std::string a(1 << 20, 'a'), b(1 << 21, 'b');
  WriteFileAtomic(path, a);
  for (int trial = 0; trial < 12; ++trial) {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      for (int i = 0;; ++i) WriteFileAtomic(path, i % 2 ? a : b);
    }
    ::usleep(static_cast<useconds_t>(2000 + 3000 * trial));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string now = ReadFile(path);
    CHECK((now == a || now == b));
  }
  RunCommand("rm -f " + path + " " + path + ".tmp.*");
  CHECK(MessageOf<InputError>([] {
          WriteFileAtomic("/dev/null/x.json", "{}");
        }).find("--out: '/dev/null' exists but is not a folder") == 0);
}

TEST_CASE("every gradient's health record is in the JSON output and says the solves were accurate") {
  const auto r = RunRdfl("train --domain toy --method rdf --iterations 2 --restarts 1 --json");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& h = j.at("health");
  // The record is the final evaluation at the best θ, warm-started from the last solve: it
  // may need 0 Newton iterations (toy's P_θ is constant within a grid cell), so only its
  // presence is checked here; the residuals below say the solves were accurate.
  CHECK(h.at("max_planner_iterations").get<int>() >= 0);
  CHECK(h.at("max_planner_residual").get<double>() <= 1e-10);
  CHECK(h.at("max_adjoint_residual").get<double>() <= 1e-10);
  CHECK(h.at("min_rcond").get<double>() > 1e-14);
  CHECK(h.at("min_rcond").get<double>() <= 1.0);
  CHECK(h.at("jet_passes").get<int>() >= 1);
  CHECK(j.contains("rollbacks"));
}

TEST_CASE("sweep determinism: --threads 1 and --threads 2 give bit-identical cells") {
  const std::string a = test::Scratch("reliability_sweep_t1"), b = test::Scratch("reliability_sweep_t2");
  RunCommand("rm -rf " + a + " " + b);
  const std::string sweep =
      "sweep --domain toy --methods df,rdf --lambda 1 --pw uniform:0.5:1 --pw-points 7 --seeds 2 "
      "--iterations 3 "
      "--restarts 1 --jobs 1 ";
  REQUIRE(RunRdfl(sweep + "--threads 1 --out " + a).status == 0);
  REQUIRE(RunRdfl(sweep + "--threads 2 --out " + b).status == 0);
  // By cell index: --threads is not part of a cell's identity, but compare positions anyway.
  std::map<int, std::string> ra, rb;
  for (const auto& row : ResultsStore::ReadRows(a))
    ra[row["index"].get<int>()] =
        nlohmann::json{row["theta"], row["J_train"], row["J_avg"], row["per_w"], row["objective"]}.dump();
  for (const auto& row : ResultsStore::ReadRows(b))
    rb[row["index"].get<int>()] =
        nlohmann::json{row["theta"], row["J_train"], row["J_avg"], row["per_w"], row["objective"]}.dump();
  CHECK(ra.size() == 4);
  CHECK(ra == rb);
  RunCommand("rm -rf " + a + " " + b);
}

TEST_CASE("health: a gradient that lost its precision to cancellation is not healthy") {
  // τ beyond the CLI's range (docs/cli.md, Flag ranges), through the library.
  RegisterBuiltinDomains();
  const auto terms = DfTerms(PreferenceFromScalar(0.5));
  auto check = [&](const char* name, double tau) {
    auto d = DomainRegistry::Global().Create(name);
    ObjectiveOptions o;
    o.tau = tau;
    return CheckGradient(*d, terms, d->model().default_theta(), o);
  };
  // In range: healthy, and IFT agrees with unrolled Jets.
  for (const char* name : {"toy", "slippery-ring", "cancer"}) {
    INFO(name);
    // Since issue 31 a gradient carried by states whose softmax is saturated below rounding
    // is not certified (GradientHealth::saturation, conservative: measured errors there reach
    // O(1) on random MDPs, test health_bound); one of these three at w = 0.5 is, and says so.
    const GradientCheckReport r = check(name, 0.5);
    CHECK(r.rel_error_unrolled < 1e-12);
    if (!r.health.PrecisionOk()) {
      CHECK(r.health.precision_cause.find("the soft policy is saturated") != std::string::npos);
      CHECK(r.health.EstimatedRelativeError() >= r.rel_error_unrolled);
      continue;
    }
    // Since issue 31 the estimate includes the conditioning (100 ε min(κ, 1000) max(o, V/τ),
    // docs/math.md), an upper bound rather than the cancellation alone: ~1e-11 here.
    CHECK(r.health.EstimatedRelativeError() < 1e-9);
    CHECK(r.health.EstimatedRelativeError() >= r.rel_error_unrolled);
    CHECK(r.rel_error_unrolled < 1e-12);
  }
  // γ < 1, τ = 1e10: V is a common offset τ log m / (1 − γ) 8e10 times its spread; the
  // gradient keeps ~5 digits (IFT vs Jets 5e-5): the record says so (estimate above the
  // error) and names the cause.
  {
    const GradientCheckReport far = check("slippery-ring", 1e10);
    CHECK(far.health.max_value_offset > 1e10);
    CHECK_FALSE(far.health.PrecisionOk());
    CHECK_FALSE(far.health.precision_cause.empty());
    CHECK(far.health.EstimatedRelativeError() * 10 > far.rel_error_unrolled);
  }
  // τ = 1e170 (the report's case): g is O(1e-170); the adjoint's residual relative to g
  // is 0.46 though relative to max(1, ‖g‖) it was tiny: now a NumericalError.
  // The check's own exact solves (experiments/method/gradcheck.cc) may keep it accurate; either
  // way a wrong gradient must not look healthy: it throws naming the precision loss, or
  // its record says the precision is gone, or it agrees with the unrolled Jets.
  try {
    const GradientCheckReport huge = check("toy", 1e170);
    INFO("IFT vs unrolled Jets " << huge.rel_error_unrolled);
    CHECK((!huge.health.PrecisionOk() || huge.rel_error_unrolled < 1e-6));
  } catch (const NumericalError& e) {
    CHECK(std::string(e.what()).find("adjoint solve lost its precision") != std::string::npos);
  }
  // Through the objective as training runs it (default solves), the report's case throws.
  {
    auto toy = DomainRegistry::Global().Create("toy");
    ObjectiveOptions o;
    o.tau = 1e170;
    DecisionObjective objective(*toy, terms, o);
    const std::string msg =
        MessageOf<NumericalError>([&] { objective.Evaluate(toy->model().default_theta(), true); });
    INFO(msg);
    CHECK(msg.find("adjoint solve lost its precision") != std::string::npos);
  }
}

TEST_CASE("RequireFinite names the JSON path of the first NaN or infinity, and passes finite results") {
  const nlohmann::json ok = {
      {"J_avg", 1.5}, {"per_w", {{{"w", 0.5}, {"J", -2.0}}}}, {"lambda", "inf"}, {"n", 3}};
  RequireFinite(ok, "evaluate");  // a string "inf" is not a number
  nlohmann::json bad = ok;
  bad["per_w"][0]["J"] = std::numeric_limits<double>::quiet_NaN();
  CHECK(MessageOf<NumericalError>([&] {
          RequireFinite(bad, "evaluate");
        }).find("evaluate: the result /per_w/0/J is nan") == 0);
  bad = ok;
  bad["J_avg"] = -std::numeric_limits<double>::infinity();
  CHECK(MessageOf<NumericalError>([&] {
          RequireFinite(bad, "train df");
        }).find("train df: the result /J_avg is -inf") == 0);
}
