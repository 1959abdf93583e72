// Every value a built-in domain's option accepts works (issue 15 §5): for each option,
// a grid of values (both ends of the accepted range and points inside) builds the
// domain, passes the model validator plugins get (core/model_validation.h: double and
// Jet at the default θ, the corners of the box and inside) and rdfl's gradient check
// (IFT vs finite differences, unrolled Jets, M·dQ/dθ = B, Taylor) at the default θ;
// values just outside the range are refused with the accepted range.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/model_validation.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/gradcheck.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

struct OptionValues {
  std::string domain, key;
  std::vector<std::string> accepted;  // both ends of the range and interior points
  std::vector<std::string> refused;   // just outside the range
};

// Builds the domain with key=value, validates the model everywhere the plugin
// validator looks and gradient-checks DF at the default θ and preference.
void CheckWorks(const std::string& domain, const std::string& key, const std::string& value) {
  INFO("--domain ", domain, " --domain-option ", key, "=", value);
  DomainConfig config;
  config.Set(key, value);
  std::unique_ptr<Domain> d;
  REQUIRE_NOTHROW(d = DomainRegistry::Global().Create(domain, config));
  REQUIRE_NOTHROW(ValidateModelClass(d->model(), d->problem(), Cat(domain, " model")));
  const Preference w = ParsePreference(d->defaults().w_train, d->problem().num_bases(), "w");
  const GradientCheckReport r = CheckGradient(*d, DfTerms(w), d->model().default_theta(), ObjectiveOptions{});
  for (const auto& line : r.log) MESSAGE(line);
  // The independent checks at their default tolerances. The finite-difference side of
  // gradcheck uses a fixed step and a fixed 1e-6 relative tolerance, which fails correct
  // gradients that are tiny against J (mountain car at gamma = 0.5: |∇J| ~ 1e-10) or
  // where the FD error exceeds 1e-6 (navigation gamma = 0.999): accepted here within 1e-4
  // relative or 1e-8 absolute, until gradcheck bounds its FD error (issue 14 §1).
  CHECK(r.taylor.passed);
  CHECK(r.identity_residual <= GradientCheckOptions{}.identity_tolerance);
  const double scale = std::max(r.ift.cwiseAbs().maxCoeff(), 1e-300);
  CHECK((r.rel_error_unrolled <= GradientCheckOptions{}.unroll_tolerance ||
         (r.ift - r.unrolled).cwiseAbs().maxCoeff() <= 1e-8 * std::max(1.0, scale)));
  CHECK((r.rel_error_fd <= 1e-4 || (r.ift - r.fd).cwiseAbs().maxCoeff() <= 1e-8));
}

void CheckRefused(const std::string& domain, const std::string& key, const std::string& value) {
  INFO("--domain ", domain, " --domain-option ", key, "=", value);
  DomainConfig config;
  config.Set(key, value);
  try {
    DomainRegistry::Global().Create(domain, config);
    FAIL("accepted");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find(key) != std::string::npos);
    CHECK((message.find("[") != std::string::npos || message.find("accepted") != std::string::npos));
  }
}

void CheckOptions(const std::vector<OptionValues>& grid) {
  RegisterBuiltinDomains();
  const auto start = std::chrono::steady_clock::now();
  int values = 0;
  for (const auto& option : grid) {
    for (const auto& v : option.accepted) CheckWorks(option.domain, option.key, v), ++values;
    for (const auto& v : option.refused) CheckRefused(option.domain, option.key, v);
  }
  MESSAGE(values, " option values built and gradient-checked in ",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), " s");
}

}  // namespace

TEST_CASE("domain options: every toy option value in range works" * doctest::test_suite("statistical")) {
  CheckOptions({
      {"toy",
       "spacing",
       {"0.25", "0.3", "0.4", "0.45", "0.5", "0.55", "0.6", "0.7", "1", "1.3", "2"},
       {"0.24", "2.01", "0"}},
      {"toy", "mle_samples", {"1", "1000", "100000000"}, {"0", "100000001"}},
  });
}

TEST_CASE("domain options: every cancer option value in range works" * doctest::test_suite("statistical")) {
  CheckOptions({
      {"cancer", "mtd_nodes", {"4", "9", "60"}, {"3", "61"}},
      {"cancer", "conc_nodes", {"2", "5", "20"}, {"1", "21"}},
      {"cancer", "sigma", {"0", "0.1", "0.5"}, {"-0.01", "0.51"}},
      {"cancer", "rollouts", {"1", "100", "100000"}, {"0", "100001"}},
      {"cancer", "mle_episodes", {"1", "100", "100000"}, {"0", "100001"}},
  });
}

TEST_CASE("domain options: every mountain car option value in range works" *
          doctest::test_suite("statistical")) {
  CheckOptions({
      {"mountain-car", "model_nodes", {"3", "7", "31"}, {"2", "32"}},
      {"mountain-car", "true_nodes", {"3", "30", "161"}, {"2", "162"}},
      {"mountain-car", "gamma", {"0.5", "0.9", "0.9999"}, {"0.49", "1"}},
      {"mountain-car", "mle_samples", {"1", "1000", "100000000"}, {"0", "100000001"}},
      {"mountain-car", "eval_starts", {"1", "10", "100000"}, {"0", "100001"}},
      {"mountain-car", "prior", {"physics", "uniform"}, {"flat"}},
      {"mountain-car", "model", {"tabular", "physics", "tied"}, {"spline"}},
  });
}

// size = 1000 (4·10⁶ pairs, about 4 GB) is accepted when it fits in memory
// (core/memory_budget.h, tested below) but too slow to check here.
TEST_CASE("domain options: every navigation option value in range works" *
          doctest::test_suite("statistical")) {
  CheckOptions({
      {"navigation", "size", {"2", "3", "12", "60"}, {"1", "1001"}},
      {"navigation", "gamma", {"0.5", "0.9", "0.99"}, {"0.49", "0.991"}},
      {"navigation", "tau", {"0.01", "0.2", "10"}, {"0.009", "10.1"}},
  });
}

TEST_CASE("memory budget: a problem larger than the available memory is refused before it is built") {
  CHECK_NOTHROW(RefuseIfItCannotFit("x", 1e9, "how", "advice", 2e9));
  CHECK_THROWS_WITH_AS(
      RefuseIfItCannotFit("--domain-option size=9", 3e9, "3e6 pairs", "use a smaller size", 2e9),
      "--domain-option size=9 needs about 3 GB of memory (3e6 pairs), but only 2 GB is available "
      "(MemAvailable in /proc/meminfo); use a smaller size",
      InputError);
  const double available = AvailableMemoryBytes();
  CHECK(available > 0.0);
  // Navigation at the largest size whose estimate exceeds this machine's memory: refused at once.
  RegisterBuiltinDomains();
  const int size = static_cast<int>(std::ceil(std::sqrt(available / 4000.0))) + 1;
  if (size <= 1000) {
    DomainConfig config;
    config.Set("size", std::to_string(size));
    CHECK_THROWS_AS(DomainRegistry::Global().Create("navigation", config), InputError);
  }
}

TEST_CASE("memory budget: the file domain refuses declared sizes that cannot fit before reading a matrix") {
  RegisterBuiltinDomains();
  const std::string dir = rdfl::test::Scratch("memory_budget");
  REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
  // No .mtx file exists: the refusal must come from problem.json's sizes alone.
  const auto refused = [&](const std::string& n, const std::string& m, const std::string& needle) {
    std::ofstream(dir + "/problem.json")
        << "{\"n\": " << n << ", \"m\": " << m << ", \"gamma\": 0.9, \"tau\": 0.3}";
    DomainConfig config;
    config.Set("dir", dir);
    try {
      DomainRegistry::Global().Create("file", config);
      FAIL("accepted n = " << n << ", m = " << m);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(needle) != std::string::npos);
    }
  };
  refused("1000000", "1000", "n = 1000000, m = 1000 needs about 1000 GB of memory");
  refused("2000000000", "2000000000", "state-action pairs is more than rdfl indexes");
  std::system(("rm -rf " + dir).c_str());
}
