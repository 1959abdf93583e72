// Issue 32, "Replication over problem instances": every reproduce setting says what its
// seeds replicate (experiments/reproduce/replication.h), and the claim is checked against
// its domain here: a setting that claims problem instances or patients must build another
// true MDP at its second seed than at its first; one that claims only optimiser seeds and
// MLE samples must build the same one. The benchmark domains' map rows are map-only and
// read their domain's defaults.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "core/registry.h"
#include "core/rng.h"
#include "domains/builtin.h"
#include "experiments/method/decision_domain.h"
#include "experiments/reproduce/table_settings.h"

using namespace rdfl;

namespace {

// The true transitions of the setting's domain at its sweep's seed index `index`.
std::vector<double> TruthAt(const TableSetting& s, int index) {
  DomainConfig config;
  for (const auto& kv : s.experiment.definition.domain_options) config.Set(kv);
  config.seed = DeriveSeed(s.experiment.definition.root_seed, static_cast<std::uint64_t>(index));
  return DomainRegistry::Global().Create(s.experiment.definition.domain, config)->true_transitions().values;
}

}  // namespace

TEST_CASE("reproduce settings: each states its replication, and the claim matches its domain's seeds") {
  RegisterBuiltinDomains();
  std::set<std::string> kinds;
  for (const auto& s : PaperTableSettings(2)) {
    INFO("setting ", s.id, " (", s.experiment.definition.domain, ")");
    kinds.insert(ReplicationText(s.replication));
    if (CreateDecisionDomain(s.experiment.definition.domain, DomainConfig{})->family() !=
        DomainFamily::kTabular) {
      // LQR truths are simulators (no transitions to compare): cancer-lqr draws the patient
      // per seed (domains/cancer_lqr, PatientForSeed), point mass only its noise stream.
      CHECK(s.replication == (s.experiment.definition.domain == "cancer-lqr"
                                  ? Replication::kPatients
                                  : Replication::kOptimiserAndSampling));
      continue;
    }
    const bool varies = TruthAt(s, 0) != TruthAt(s, 1);
    CHECK(varies == (s.replication != Replication::kOptimiserAndSampling));
  }
  CHECK(kinds.size() == 3);  // every kind occurs: fixed truths, patients, problem instances
  CHECK(kinds.count("problem instances (true dynamics drawn per seed)") == 1);
}

TEST_CASE(
    "reproduce settings: the benchmark domains' map rows are map-only, at their defaults, over instances") {
  RegisterBuiltinDomains();
  const auto settings = BenchmarkMapSettings(10);
  std::set<std::string> domains;
  for (const auto& s : settings) {
    INFO(s.id);
    const SweepDefinition& d = s.experiment.definition;
    domains.insert(d.domain);
    CHECK(s.map_only);
    CHECK(s.target == "map");
    CHECK(s.replication == Replication::kProblemInstances);
    CHECK(d.seeds == 10);
    const auto domain = CreateDecisionDomain(d.domain, DomainConfig{});
    const DomainDefaults defaults = domain->defaults();
    CHECK(d.lambdas == std::vector<double>{defaults.lambda});
    REQUIRE(d.pws.size() == 1);
    CHECK(d.pws[0].spec == defaults.pw);
    CHECK(d.w_trains.size() == 1);
    CHECK(d.base.w_train == ParsePreference(defaults.w_train, domain->num_bases(), "w_train"));
    CHECK(d.methods.size() == 4);  // DF, MLE, RDF and True
  }
  CHECK(domains ==
        std::set<std::string>{"deep-sea-treasure", "four-room", "fruit-tree", "resource-gathering"});
  // And they are among reproduce's settings (so `reproduce map` and `all` run them).
  std::set<std::string> ids;
  for (const auto& s : PaperTableSettings(2)) ids.insert(s.id);
  for (const auto& s : settings) CHECK(ids.count(s.id) == 1);
}
