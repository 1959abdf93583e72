// experiments/method/objective_terms.h: ObjectiveKind's one names table and MakeTerms, the one
// map from an objective kind to its preference terms that the CLI, Python and training use.
#include "experiments/method/objective_terms.h"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/pw_spec.h"

namespace rdfl {
namespace {

void CheckSameTerms(const std::vector<PreferenceTerm>& a, const std::vector<PreferenceTerm>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].w == b[i].w);
    CHECK(a[i].weight == b[i].weight);
    CHECK(a[i].role == b[i].role);
  }
}

TEST_CASE("objective terms: every ObjectiveKind name parses back to its kind, an unknown one lists them") {
  int kinds = 0;
  for (const auto& [kind, name] : kObjectiveKindNames) {
    CHECK(ToString(kind) == name);
    CHECK(ParseObjectiveKind(name, "--objective") == kind);
    ++kinds;
  }
  CHECK(kinds == 2);
  CHECK_THROWS_WITH_AS(ParseObjectiveKind("mixed", "--objective"),
                       "--objective: unknown objective 'mixed' (accepted: df, rdf)", InputError);
  CHECK_THROWS_WITH_AS(ParseObjectiveKind("", "method"), "method: unknown objective '' (accepted: df, rdf)",
                       InputError);
}

TEST_CASE(
    "objective terms: MakeTerms gives DfTerms for df and RdfTerms for rdf, λ = 0 dropping the train term") {
  const Preference w_train = PreferenceFromScalar(0.3);
  const Quadrature q = MakeQuadrature({"uniform:0.2:0.9", 4}, &w_train);
  for (double lambda : {0.0, 0.5, 2.0}) {
    INFO("lambda ", lambda);
    CheckSameTerms(MakeTerms(ObjectiveKind::kDf, w_train, q, lambda), DfTerms(w_train));
    const auto rdf = MakeTerms(ObjectiveKind::kRdf, w_train, q, lambda);
    CheckSameTerms(rdf, RdfTerms(q, w_train, lambda));
    CHECK(rdf.size() == q.points.size() + (lambda > 0.0 ? 1 : 0));
  }
  CHECK_THROWS_AS(MakeTerms(ObjectiveKind::kRdf, w_train, q, -1.0), InputError);
  CHECK_NOTHROW(MakeTerms(ObjectiveKind::kDf, w_train, q, -1.0));  // DF has no λ
}

TEST_CASE("objective terms: MakeTerms from settings resolves P(w) and λ only for rdf, λ first") {
  const Preference w_train = PreferenceFromScalar(0.6);
  std::vector<std::string> calls;
  const auto quadrature = [&] {
    calls.push_back("quadrature");
    return MakeQuadrature({"uniform:0:1", 3}, &w_train);
  };
  const auto lambda = [&] {
    calls.push_back("lambda");
    return 1.5;
  };
  CheckSameTerms(MakeTerms(ObjectiveKind::kDf, w_train, quadrature, lambda), DfTerms(w_train));
  CHECK(calls.empty());
  CheckSameTerms(MakeTerms(ObjectiveKind::kRdf, w_train, quadrature, lambda),
                 RdfTerms(MakeQuadrature({"uniform:0:1", 3}, &w_train), w_train, 1.5));
  CHECK(calls == std::vector<std::string>{"lambda", "quadrature"});
  // A bad λ is reported before P(w) is built (rdfl gradcheck's order of errors).
  calls.clear();
  const auto bad_lambda = [&]() -> double {
    calls.push_back("lambda");
    throw InputError("--lambda: bad");
  };
  CHECK_THROWS_WITH_AS(MakeTerms(ObjectiveKind::kRdf, w_train, quadrature, bad_lambda), "--lambda: bad",
                       InputError);
  CHECK(calls == std::vector<std::string>{"lambda"});
}

}  // namespace
}  // namespace rdfl
