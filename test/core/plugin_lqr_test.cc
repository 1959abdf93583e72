// A plugin registers an LQR domain (PluginRegistrar::AddLqrDomain): it joins the registry
// as family lqr, trains through the same methods, and what it throws names the plugin.
#include <doctest/doctest.h>

#include "core/error.h"
#include "core/plugin_loader.h"
#include "core/registry.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/training.h"
#include "test/test_paths.h"

using namespace rdfl;

TEST_CASE("a plugin's LQR domain: family lqr, trained like a built-in, its errors attributed") {
  DomainRegistry registry;
  LoadPlugin(RDFL_PLUGIN_LQR_FIXTURE, registry);
  REQUIRE(registry.Contains("fixture-lqr"));
  CHECK(registry.Family("fixture-lqr") == DomainFamily::kLqr);
  auto lqr = registry.CreateLqr("fixture-lqr");
  auto d = ViewDecisionDomain(*lqr);
  TrainSettings s = DefaultSettings(*d, Method::kDf);
  s.restarts = 1;
  s.adam.iterations = 30;
  const TrainResult r = Train(*d, s);
  CHECK(std::isfinite(r.J_train));
  CHECK(Train(*d, DefaultSettings(*d, Method::kTrue)).J_train >= r.J_train - 1e-6);
  CHECK_THROWS_WITH_AS(Train(*d, DefaultSettings(*d, Method::kMle)),
                       doctest::Contains(rdfl::Cat("[plugin ", RDFL_PLUGIN_LQR_FIXTURE, "]").c_str()),
                       InputError);
}
