// `rdfl gradcheck --json` writes one schema for both planner families (issue 31, class 3):
// the same keys, at every level, on a tabular domain, an LQR domain with an adjoint and
// one without; what a family does not compute is null, and only there.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "experiments/io/version.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunRdfl;

namespace {

// Every key path of an object ("settings.rtol"), descending into objects only (arrays of
// vectors and components are data, not schema).
void KeyPaths(const nlohmann::json& j, const std::string& prefix, std::set<std::string>* out) {
  for (const auto& [key, value] : j.items()) {
    out->insert(prefix + key);
    if (value.is_object()) KeyPaths(value, prefix + key + ".", out);
  }
}

std::set<std::string> NullPaths(const nlohmann::json& j, const std::string& prefix = "") {
  std::set<std::string> out;
  for (const auto& [key, value] : j.items()) {
    if (value.is_null()) out.insert(prefix + key);
    if (value.is_object())
      for (const auto& p : NullPaths(value, prefix + key + ".")) out.insert(p);
  }
  return out;
}

nlohmann::json Gradcheck(const std::string& args) {
  const auto r = RunRdfl("gradcheck --json " + args);
  INFO(args, ": ", r.err);
  REQUIRE(r.status == 0);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("gradcheck --json: one schema, the same key set on tabular and LQR domains") {
  const nlohmann::json tabular = Gradcheck("--domain toy");
  std::set<std::string> tabular_keys;
  KeyPaths(tabular, "", &tabular_keys);
  CHECK(tabular["schema"] == kGradcheckJsonSchema);
  CHECK(tabular["family"] == "tabular");
  CHECK(NullPaths(tabular) == std::set<std::string>{"max_rel_error_vjp_jets"});  // the toy has no VJP
  // The LQR family leaves null what it does not compute (docs/cli.md), nothing else.
  const std::set<std::string> lqr_null{"value_noise",
                                       "components",
                                       "identity_residual",
                                       "max_rel_error_vjp_jets",
                                       "settings.atol",
                                       "settings.fd_safety",
                                       "settings.identity_tolerance",
                                       "settings.vjp_tolerance",
                                       "settings.max_full_params",
                                       "settings.directions"};
  for (const auto& [args, route] : {std::pair<std::string, std::string>{"--domain linear-lqr", "adjoint"},
                                    {"--domain linear-lqr --objective rdf", "adjoint"},
                                    {"--domain point-mass", "forward_jets"}}) {
    CAPTURE(args);
    const nlohmann::json lqr = Gradcheck(args);
    std::set<std::string> lqr_keys;
    KeyPaths(lqr, "", &lqr_keys);
    CHECK(lqr_keys == tabular_keys);
    CHECK(lqr["schema"] == kGradcheckJsonSchema);
    CHECK(lqr["family"] == "lqr");
    CHECK(lqr["ift_route"] == route);
    std::set<std::string> expected_null = lqr_null;
    // Without an adjoint the exact gradient is the forward Jets: nothing independent to compare.
    if (route == "forward_jets") expected_null.insert("max_rel_error_unrolled");
    CHECK(NullPaths(lqr) == expected_null);
    // Where both families have a value, it has the same JSON type.
    for (const auto& key : tabular_keys) {
      if (key.find('.') != std::string::npos) continue;
      if (lqr[key].is_null() || tabular[key].is_null()) continue;
      CAPTURE(key);
      CHECK(lqr[key].type_name() == std::string(tabular[key].type_name()));
    }
    // The numbers mean the same: the relative error vs FD is within the rtol the check used.
    CHECK(lqr["ok"] == true);
    CHECK(lqr["fd_passed"] == true);
    CHECK(lqr["max_rel_error"].get<double>() <= lqr["settings"]["rtol"].get<double>());
    CHECK(lqr["gradient_ift"].size() == lqr["theta"].size());
    CHECK(lqr["taylor"]["passed"] == true);
  }
}
