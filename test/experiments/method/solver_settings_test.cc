// The typed solver options (experiments/method/solver_settings.h): every setting parsed once from
// its flag, checked once (a bad value of any flag, on any command that builds an objective,
// is one line naming that flag), written back as the same text, and recorded by a sweep
// when it differs from the default; and the domain defaults struct's field table.
#include <doctest/doctest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/domain_defaults.h"
#include "core/registry.h"
#include "experiments/method/solver_settings.h"
#include "experiments/sweep/sweep_definition.h"
#include "test/test_util.h"

namespace rdfl {
namespace {

// Per setting: a value its parser refuses, and a well-formed value outside the range.
struct BadValues {
  std::string unparsable, out_of_range;
};
const std::map<std::string, BadValues>& BadValuesByFlag() {
  static const std::map<std::string, BadValues> table = {
      {"tau", {"x", "0"}},
      {"planner", {"newtn", "value-iterations"}},
      {"lu", {"superlu", "UMFPACK"}},
      {"tolerance", {"1e-3x", "1e-2"}},
      {"threads", {"1.5", "0"}},
      {"reuse", {"yes", "1"}},
      {"preconditioner", {"ilu", "jacobi"}},
      {"chains", {"two", "4097"}},
      {"krylov-tolerance", {"tight", "1e-5"}},
      {"krylov-iterations", {"1e3", "-1"}},
      {"ilu-iterations", {"many", "0"}},
      {"refresh-after", {"x", "10001"}},
  };
  return table;
}

// A non-default value of every setting (each accepted by Validate).
const std::map<std::string, std::string>& OtherValues() {
  static const std::map<std::string, std::string> values = {
      {"tau", "0.3"},
      {"planner", "value-iteration"},
      {"lu", "klu"},
      {"tolerance", "1e-10"},
      {"threads", "3"},
      {"reuse", "off"},
      {"preconditioner", "nearby-lu"},
      {"chains", "5"},
      {"krylov-tolerance", "1e-11"},
      {"krylov-iterations", "7"},
      {"ilu-iterations", "40"},
      {"refresh-after", "4"},
  };
  return values;
}

}  // namespace

TEST_CASE("options: every solver setting has a bad-value row and a non-default value in these tables") {
  for (const auto& s : SolverSettings()) {
    INFO(s.flag);
    CHECK(BadValuesByFlag().count(s.flag) == 1);
    CHECK(OtherValues().count(s.flag) == 1);
  }
  CHECK(BadValuesByFlag().size() == SolverSettings().size());
}

TEST_CASE(
    "options: a bad value of any solver flag, on any objective-building command, is one line naming it") {
  const std::string scratch = test::Scratch("options_test_sweep");
  // The commands that take the solver flags, each with what else it needs to get that far.
  const std::vector<std::string> commands = {
      "train --domain toy --method df --iterations 1 --restarts 1",
      "compare --domain toy --iterations 1 --restarts 1",
      "evaluate --domain toy --w 1 --true-model",
      "gradcheck --domain toy",
      "bench --domain toy",
      "sweep --domain toy --methods df --iterations 1 --restarts 1 --out " + scratch,
  };
  int index = 0;
  for (const auto& command : commands)
    for (const auto& [flag, bad] : BadValuesByFlag())
      for (const std::string& value : {bad.unparsable, bad.out_of_range}) {
        if (!test::InSanitizedSample(index++)) continue;
        const std::string args = command + " --" + flag + " " + value;
        INFO(args);
        test::CheckOneLineInputError(test::RunRdfl(args), "--" + flag + ":");
      }
  test::RunCommand("rm -rf " + scratch);
}

TEST_CASE("options: each setting's text sets its field, and is written back as the same text") {
  for (const auto& s : SolverSettings()) {
    INFO(s.flag);
    ObjectiveOptions o;
    const std::string before = s.get(o);
    s.set(OtherValues().at(s.flag), &o);
    CHECK(s.get(o) == OtherValues().at(s.flag));
    CHECK(s.get(o) != before);
    o.Validate();  // the non-default values are accepted
    // Exactly this setting now differs from the defaults.
    std::vector<std::string> changed;
    for (const auto kind :
         {SolverSetting::Kind::kPlanner, SolverSetting::Kind::kParallel, SolverSetting::Kind::kReuse})
      for (const auto& [flag, text] : NonDefaultSolverSettings(o, kind)) changed.push_back(flag + "=" + text);
    CHECK(changed == std::vector<std::string>{s.flag + "=" + OtherValues().at(s.flag)});
  }
  CHECK(test::MessageOf<InputError>([] {
          ObjectiveOptions o;
          SetSolverSetting("krylov-tol", "1e-12", &o);
        }).find("known: tau, planner") != std::string::npos);
}

TEST_CASE("options: a sweep's definition records the reuse settings that differ from the defaults") {
  SweepDefinition d;
  d.domain = "toy";
  const nlohmann::json defaults = d.ToJson();
  CHECK_FALSE(defaults["shared"].contains("solver"));  // the keys of earlier sweeps stay valid
  for (const auto& s : SolverSettings()) {
    if (s.kind != SolverSetting::Kind::kReuse) continue;
    INFO(s.flag);
    SweepDefinition changed = d;
    s.set(OtherValues().at(s.flag), &changed.base.objective);
    const nlohmann::json j = changed.ToJson();
    REQUIRE(j["shared"].contains("solver"));
    CHECK(j["shared"]["solver"][s.flag] == OtherValues().at(s.flag));
    CHECK_FALSE(DefinitionDifferences(defaults, j).empty());  // so a resume is refused
  }
}

TEST_CASE(
    "options: a sweep resumed with another reuse setting is refused, and its manifest keeps the setting") {
  const std::string dir = test::Scratch("options_test_resume");
  test::RunCommand("rm -rf " + dir);
  const std::string sweep = "sweep --domain slippery-ring --methods df --iterations 2 --restarts 1 ";
  REQUIRE(test::RunRdfl(sweep + "--chains 3 --out " + dir).status == 0);
  const auto changed = test::RunRdfl(sweep + "--chains 4 --resume --out " + dir);
  CHECK(changed.status == 2);
  CHECK(changed.err.find("shared/solver") != std::string::npos);
  const auto rerun = test::RunRdfl("sweep --config " + dir + "/manifest.ini --resume");
  INFO(rerun.err);
  CHECK(rerun.status == 0);
  CHECK(rerun.out.find("1 already done, 0 run now") != std::string::npos);
  test::RunCommand("rm -rf " + dir);
}

TEST_CASE("domain defaults: every registered domain's defaults round-trip through their field table") {
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    INFO(info.name);
    const DomainDefaults d = DomainRegistry::Global().Create(info.name)->defaults();
    DomainDefaults back;
    back.w_train = "other";
    back.pw_points = -1;
    for (const auto& [key, text] : DefaultsFields(d)) SetDefaultsField(key, text, &back);
    CHECK(back == d);
  }
  // Values without a short decimal form survive too, and every field is in the table.
  DomainDefaults odd;
  odd.lambda = 1.0 / 3.0;
  odd.learning_rate = 0.1 + 0.2;
  odd.iterations = 7;
  DomainDefaults back;
  for (const auto& [key, text] : DefaultsFields(odd)) SetDefaultsField(key, text, &back);
  CHECK(back == odd);
  CHECK(DefaultsFields(odd).size() == 7);
  CHECK(test::MessageOf<InputError>([&] {
          SetDefaultsField("lambdas", "1", &back);
        }).find("known: w-train") != std::string::npos);
  CHECK(test::MessageOf<InputError>([&] { SetDefaultsField("restarts", "0", &back); }).find("--restarts") !=
        std::string::npos);
}

}  // namespace rdfl
