// Every value a built-in domain's option accepts works (issue 15 §5), for every
// registered domain, from the options the domain's factory itself reads
// (DomainConfig::OptionsRead), so a new domain or option is covered without an edit here
// (issue 29: no hand-copied list of ranges). For each option: both ends of the accepted
// range, the default and the midpoint build the domain; a tabular domain then passes
// the model validator plugins get (core/model_validation.h: double and Jet at the default
// θ, the corners of the box and inside) and rdfl's gradient check (IFT vs finite
// differences, unrolled Jets, M·dQ/dθ = B, Taylor) at the default θ; an LQR domain is
// built (its gradients are checked by test/integration/misuse_test.cc and the LQR
// gradcheck tests). The nearest doubles outside the range, and unknown choices, are
// refused naming the option and the accepted range or values.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>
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

// Values a past bug lived at, checked besides the generated grid: the toy's spacing
// where the model's grid met the true grid's nodes (the index-unit grid fix, 4faf877).
const std::map<std::pair<std::string, std::string>, std::vector<std::string>> kRegressionValues = {
    {{"toy", "spacing"}, {"0.3", "0.4", "0.45", "0.5", "0.55", "0.6", "0.7", "1", "1.3"}},
};

// Values a domain accepts for its exact front (`rdfl front`) that make the soft planner's
// problem ill-posed: resource-gathering undiscounted, where a policy that never goes home
// collects an unbounded entropy bonus (docs/domains/resource-gathering.md). There, training
// and gradcheck must fail as a NumericalError that says why, not with NaN or a crash.
const std::set<std::tuple<std::string, std::string, std::string>> kFrontOnlyValues = {
    {"resource-gathering", "gamma", "1"},
};

// Upper ends too slow for a unit test, with the largest value checked instead. Their
// ends are still refused and accepted at construction by the memory-budget tests below.
const std::map<std::pair<std::string, std::string>, double> kCheckedUpTo = {
    {{"navigation", "size"}, 60.0},  // 1000 is 4·10⁶ pairs, about 4 GB
};

std::string Text(double x, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(x));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// The values of `o` that must build: the ends, the default, the midpoint.
std::vector<std::string> AcceptedValues(const std::string& domain, const DomainOption& o) {
  std::vector<std::string> values;
  const bool integer = o.kind == DomainOption::Kind::kInteger;
  if (o.kind == DomainOption::Kind::kChoice) {
    values = o.choices;
  } else if (o.kind != DomainOption::Kind::kText) {
    const auto cap = kCheckedUpTo.find({domain, o.key});
    const double hi = cap == kCheckedUpTo.end() ? o.hi : cap->second;
    values.push_back(Text(o.lo, integer));
    values.push_back(Text(hi, integer));
    values.push_back(o.default_text);
    const double mid = o.lo + (hi - o.lo) / 2;  // each value costs a gradient check: one interior point
    values.push_back(Text(integer ? std::round(mid) : mid, integer));
  }
  if (const auto extra = kRegressionValues.find({domain, o.key}); extra != kRegressionValues.end())
    values.insert(values.end(), extra->second.begin(), extra->second.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

// Just outside: the nearest doubles beyond each end (integers: the next integers), and an
// unknown choice.
std::vector<std::string> RefusedValues(const DomainOption& o) {
  switch (o.kind) {
    case DomainOption::Kind::kNumber: {
      // Below 0 the nearest double is subnormal, which the parser refuses as unrepresentable
      // before any range check: the nearest normal one is the range's neighbour then.
      double below = std::nextafter(o.lo, -HUGE_VAL);
      if (below != 0.0 && std::abs(below) < DBL_MIN) below = -DBL_MIN;
      return {Text(below, false), Text(std::nextafter(o.hi, HUGE_VAL), false)};
    }
    case DomainOption::Kind::kInteger:
      return {Text(o.lo - 1, true), Text(o.hi + 1, true)};
    case DomainOption::Kind::kChoice:
      return {"no-such-" + o.key};
    case DomainOption::Kind::kText:
      return {};
  }
  return {};
}

// Builds the domain with key=value, validates the model everywhere the plugin
// validator looks and gradient-checks DF at the default θ and preference.
void CheckWorks(const DomainInfo& info, const std::string& key, const std::string& value) {
  INFO("--domain ", info.name, " --domain-option ", key, "=", value);
  DomainConfig config;
  config.Set(key, value);
  if (info.family == DomainFamily::kLqr) {
    CHECK_NOTHROW(DomainRegistry::Global().CreateLqr(info.name, config));
    return;
  }
  std::unique_ptr<Domain> d;
  REQUIRE_NOTHROW(d = DomainRegistry::Global().Create(info.name, config));
  REQUIRE_NOTHROW(ValidateModelClass(d->model(), d->problem(), Cat(info.name, " model")));
  const Preference w = ParsePreference(d->defaults().w_train, d->problem().num_bases(), "w");
  if (kFrontOnlyValues.count({info.name, key, value})) {
    const std::string message = rdfl::test::MessageOf<NumericalError>(
        [&] { CheckGradient(*d, DfTerms(w), d->model().default_theta(), ObjectiveOptions{}); });
    CHECK(message.find("gamma") != std::string::npos);
    return;
  }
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

void CheckRefused(const DomainInfo& info, const DomainOption& o, const std::string& value) {
  INFO("--domain ", info.name, " --domain-option ", o.key, "=", value);
  DomainConfig config;
  config.Set(o.key, value);
  try {
    if (info.family == DomainFamily::kLqr)
      DomainRegistry::Global().CreateLqr(info.name, config);
    else
      DomainRegistry::Global().Create(info.name, config);
    FAIL("accepted");
  } catch (const InputError& e) {
    const std::string message = e.what();
    INFO(message);
    CHECK(message.find("--domain-option " + o.key) != std::string::npos);
    if (o.kind == DomainOption::Kind::kChoice) {
      for (const std::string& choice : o.choices) CHECK(message.find(choice) != std::string::npos);
    } else {
      CHECK(message.find(o.description.substr(o.description.find('['),
                                              o.description.find(']') - o.description.find('[') + 1)) !=
            std::string::npos);
    }
  }
}

// The options of every registered domain whose index in the registry's sorted list is
// `shard` mod `shards` (the shards are separate test cases, so ctest runs them in parallel).
void CheckDomainOptions(int shard, int shards) {
  RegisterBuiltinDomains();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<DomainInfo> domains = DomainRegistry::Global().List();
  int values = 0, options = 0;
  for (std::size_t i = shard; i < domains.size(); i += shards) {
    const DomainInfo& info = domains[i];
    DomainConfig defaults;
    if (info.family == DomainFamily::kLqr)
      DomainRegistry::Global().CreateLqr(info.name, defaults);
    else
      DomainRegistry::Global().Create(info.name, defaults);
    for (const DomainOption& o : defaults.OptionsRead()) {
      ++options;
      for (const std::string& v : AcceptedValues(info.name, o)) CheckWorks(info, o.key, v), ++values;
      for (const std::string& v : RefusedValues(o)) CheckRefused(info, o, v);
    }
  }
  MESSAGE(options, " options, ", values, " option values built and checked in ",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), " s");
}

constexpr int kShards = 4;

}  // namespace

TEST_CASE("domain options: every option value in range works, every domain, shard 1 of 4" *
          doctest::test_suite("statistical")) {
  CheckDomainOptions(0, kShards);
}
TEST_CASE("domain options: every option value in range works, every domain, shard 2 of 4" *
          doctest::test_suite("statistical")) {
  CheckDomainOptions(1, kShards);
}
TEST_CASE("domain options: every option value in range works, every domain, shard 3 of 4" *
          doctest::test_suite("statistical")) {
  CheckDomainOptions(2, kShards);
}
TEST_CASE("domain options: every option value in range works, every domain, shard 4 of 4" *
          doctest::test_suite("statistical")) {
  CheckDomainOptions(3, kShards);
}

TEST_CASE("domain options: every registered domain's options are listed by rdfl domains --defaults") {
  RegisterBuiltinDomains();
  int listed = 0;
  for (const DomainInfo& info : DomainRegistry::Global().List()) {
    DomainConfig config;
    if (info.family == DomainFamily::kLqr)
      DomainRegistry::Global().CreateLqr(info.name, config);
    else
      DomainRegistry::Global().Create(info.name, config);
    for (const DomainOption& o : config.OptionsRead()) {
      INFO(info.name, " ", o.key);
      CHECK(!o.description.empty());
      if (o.kind == DomainOption::Kind::kNumber || o.kind == DomainOption::Kind::kInteger)
        CHECK(o.lo <= o.hi);
      ++listed;
    }
  }
  CHECK(listed >= 20);  // toy 3, cancer 5, mountain car 7, navigation 3, the LQR domains' 13, ...
  const rdfl::test::CommandResult r = rdfl::test::RunRdfl("domains --defaults");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("  --domain-option mtd_nodes: integer in [4, 60], default 20\n") != std::string::npos);
  CHECK(r.out.find("  --domain-option model: one of tabular, physics, tied, default ") != std::string::npos);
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
