// The plugin-facing model validator (core/model_validation.h) accepts every built-in
// domain, and the --plugin flag parser takes the flag out from anywhere in argv.
#include <doctest/doctest.h>

#include "core/model_validation.h"
#include "core/plugin_loader.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "test/test_util.h"

TEST_CASE("plugin validation: every built-in domain passes the plugin model checks") {
  rdfl::RegisterBuiltinDomains();
  for (const char* name : {"toy", "slippery-ring", "aggregated-ring", "cancer", "mountain-car"}) {
    INFO(name);
    const auto domain = rdfl::DomainRegistry::Global().Create(name);
    CHECK_NOTHROW(rdfl::ValidateDomainModel(*domain, name));
  }
}

TEST_CASE("plugin validation: TakePluginFlags removes --plugin PATH and --plugin=PATH anywhere") {
  std::vector<std::string> args = {"--plugin", "a.so",          "train",  "--domain",
                                   "x",        "--plugin=b.so", "--seed", "1"};
  CHECK(rdfl::TakePluginFlags(&args) == std::vector<std::string>{"a.so", "b.so"});
  CHECK(args == std::vector<std::string>{"train", "--domain", "x", "--seed", "1"});
  std::vector<std::string> dangling = {"domains", "--plugin"};
  CHECK(rdfl::test::MessageOf<rdfl::InputError>([&] { rdfl::TakePluginFlags(&dangling); }) ==
        "--plugin: expected the path of a plugin shared library");
}
