// Issue 21, parts 3 and 4: verdicts with a practical floor (experiments/report/verdicts.h),
// disjoint seed sets (SecondSeedSet) and the evidence map of `rdfl reproduce map`
// (experiments/reproduce/evidence_map.h), whose rows are the tables' paired differences.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "domains/builtin.h"
#include "experiments/report/verdicts.h"
#include "experiments/reproduce/reproduce.h"
#include "experiments/reproduce/table_settings.h"
#include "experiments/sweep/sweep_definition.h"
#include "test/test_util.h"

namespace fs = std::filesystem;
using namespace rdfl;

namespace {

// A method's stats, one seed per offset, with J = base + offset on both returns.
MethodStats Stats(const std::string& method, double base, std::vector<double> offsets) {
  MethodStats m;
  m.method = method;
  m.lambda = method == "rdf" ? 1.0 : 0.0;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    m.seed_index.push_back(static_cast<int>(i));
    m.J_train.values.push_back(base + offsets[i]);
    m.J_avg.values.push_back(base + offsets[i]);
  }
  return m;
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

std::set<std::string> Folders(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("verdicts: a gain above 2 s.e. counts only from the practical floor on, on every verdict") {
  // DF ≈ −20 (point-mass-like); RDF and MLE ahead by ~5e-4 with a tiny spread: many s.e.
  const MethodStats df = Stats("df", -20.0, {0.0, 0.1, -0.1, 0.0});
  const MethodStats ahead = Stats("rdf", -20.0, {5e-4, 0.1 + 6e-4, -0.1 + 4e-4, 5e-4});
  MethodStats mle = ahead;
  mle.method = "mle";
  const double ratio = 5e-4 / 20.0;  // mean(RDF − DF) / |DF's mean|, both returns
  for (const double fraction : {0.0, 0.5 * ratio, 0.999 * ratio, 1.001 * ratio, 2.0 * ratio, 0.01}) {
    CAPTURE(fraction);
    VerdictThresholds t;
    t.min_effect_fraction = fraction;
    const SettingVerdicts v = JudgeSetting(ahead, df, &mle, t);
    const bool above_floor = fraction <= ratio * (1 + 1e-9);
    REQUIRE(v.rdf_minus_df_avg.mean() > 2.0 * v.rdf_minus_df_avg.stderror());  // significant throughout
    CHECK(v.rdf_above_df == above_floor);
    // DF is "best or tied" on J(w_train) exactly when neither RDF's nor MLE's gain is clear.
    CHECK(v.df_best_train == !above_floor);
    CHECK(v.min_effect_avg == doctest::Approx(fraction * 20.0));
    CHECK(ClearGain(v.rdf_minus_df_avg, df.J_avg.mean(), fraction) == above_floor);
  }
  // And the statistical half still applies: a large mean inside 2 s.e. is no gain.
  const MethodStats noisy = Stats("rdf", -20.0, {3.0, -2.0, 4.0, -3.0});
  CHECK_FALSE(JudgeSetting(noisy, df, nullptr, VerdictThresholds{}).rdf_above_df);
  VerdictThresholds bad;
  bad.min_effect_fraction = -0.1;
  CHECK_THROWS_AS(bad.Validate(), InputError);
  bad.min_effect_fraction = std::nan("");
  CHECK_THROWS_AS(bad.Validate(), InputError);
}

TEST_CASE(
    "seed sets: the second set's seeds are disjoint from the first's, and the first set's keys unchanged") {
  RegisterBuiltinDomains();
  for (const int seeds : {2, 5}) {
    const Experiment first{"t", Definition("slippery-ring", {Method::kDf, Method::kRdf}, {1}, "0.5",
                                           {"uniform:0:1"}, {}, seeds)};
    const nlohmann::json before = first.definition.ToJson();
    CHECK_FALSE(before.contains("first_seed"));  // an existing definition hashes as it did
    const Experiment second = SecondSeedSet(first);
    CHECK(second.name != first.name);
    CHECK(second.definition.ToJson() != before);  // its own cache folder
    CHECK(first.definition.ToJson() == before);
    std::set<std::uint64_t> first_seeds;
    std::set<int> first_index;
    for (const auto& c : EnumerateCells(first.definition))
      first_seeds.insert(c.seed), first_index.insert(c.seed_index);
    std::set<int> second_index;
    for (const auto& c : EnumerateCells(second.definition)) {
      CHECK(first_seeds.count(c.seed) == 0);
      CHECK(first_index.count(c.seed_index) == 0);
      second_index.insert(c.seed_index);
    }
    CHECK(static_cast<int>(second_index.size()) == seeds);
    CHECK(*second_index.begin() == seeds);
    CHECK(*second_index.rbegin() == 2 * seeds - 1);
    // Pooled, the two sets are the cells of one sweep of twice the seeds (same keys).
    Experiment twice = first;
    twice.definition.seeds = 2 * seeds;
    std::set<std::string> pooled, doubled;
    for (const SweepDefinition* d : {&first.definition, &second.definition})
      for (const auto& c : EnumerateCells(*d)) pooled.insert(c.key);
    for (const auto& c : EnumerateCells(twice.definition)) doubled.insert(c.key);
    CHECK(pooled == doubled);
  }
}

TEST_CASE("reproduce map: one row per table setting and policy, equal to the tables' paired differences") {
  RegisterBuiltinDomains();
  // Two cheap settings in the roles of Table 1's: one with True and a second seed set, one
  // LQR setting without True. Their sweeps run through the same code as the paper's.
  auto setting = [](const std::string& id, const std::string& domain, std::vector<Method> methods,
                    bool second) {
    TableSetting s;
    s.target = "table1";
    s.table = "table1";
    s.section = "## Cheap settings";
    s.id = id;
    s.title = id;
    s.figure = "fig_" + id;
    s.domain = domain;
    s.model_class = "class of " + id;
    s.experiment = {id, Definition(domain, methods, {1}, "0.5", {"uniform:0:1"}, {}, 2)};
    s.second_seed_set = second;
    return s;
  };
  const std::vector<TableSetting> settings{
      setting("ring", "slippery-ring", {Method::kDf, Method::kMle, Method::kRdf, Method::kTrue}, true),
      setting("lqr", "linear-lqr", {Method::kDf, Method::kMle, Method::kRdf}, false)};
  const std::string root = rdfl::test::Scratch("evidence_map");
  fs::remove_all(root);
  ReproduceOptions o;
  o.seeds = 2;
  o.jobs = 2;
  o.cache_dir = root + "/cache";
  o.docs_dir = root + "/docs";
  o.what = "table1";
  REQUIRE(Reproduce(o, settings) == 0);
  const std::set<std::string> table_folders = Folders(o.cache_dir);
  CHECK(table_folders.size() == 2);
  o.what = "map";
  REQUIRE(Reproduce(o, settings) == 0);
  // The map reused the tables' folders; only the second seed set is new.
  std::set<std::string> added;
  for (const auto& f : Folders(o.cache_dir))
    if (!table_folders.count(f)) added.insert(f);
  REQUIRE(added.size() == 1);
  CHECK(added.begin()->rfind(SecondSeedSet(settings[0].experiment).name + "-", 0) == 0);

  const nlohmann::json tables = ReadJson(o.docs_dir + "/results-table1.json").at("tables");
  const nlohmann::json map = ReadJson(o.docs_dir + "/results-map.json");
  for (const auto& s : settings) {
    CAPTURE(s.id);
    int greedy = 0, soft = 0;
    for (const auto& row : map.at("evidence_map")) {
      if (row.at("table") != s.id) continue;
      CHECK(row.at("domain") == s.domain);
      CHECK(row.at("model_class") == s.model_class);
      if (row.at("deployment") == "soft") {
        ++soft;
        continue;
      }
      ++greedy;
      const auto& t = tables.at(s.id).at("rdf_minus_df");
      const auto& m = row.at("rdf_minus_df");
      CHECK(m.at("J_avg").at("mean").get<double>() == t.at("J_avg").at("mean").get<double>());
      CHECK(m.at("J_avg").at("stderror").get<double>() == t.at("J_avg_stderror").get<double>());
      CHECK(m.at("J_train").at("mean").get<double>() == t.at("J_train").at("mean").get<double>());
      CHECK(m.at("J_train").at("stderror").get<double>() == t.at("J_train_stderror").get<double>());
      CHECK(row.at("verdicts").at("rdf_above_df") == t.at("significant"));
      CHECK(row.at("verdicts").at("df_best_train") == t.at("df_best_train"));
      CHECK(row.at("verdicts").at("rdf_best_avg") == t.at("rdf_best_avg"));
      CHECK(row.at("verdicts").at("rdf_within_delta") == t.at("rdf_within_delta"));
      CHECK(row.contains("true_minus_df") == (s.id == "ring"));
      // Regret against the exact CCS: the tabular setting only (LQR has no CCS).
      CHECK(m.contains("regret") == (s.id == "ring"));
      if (s.id == "ring") CHECK(std::isfinite(m.at("regret").at("stderror").get<double>()));
    }
    CHECK(greedy == 1);
    CHECK(soft == 1);
  }
  // The seed sets: the table's seeds, the next ones, and both pooled.
  const auto& sets = map.at("seed_sets");
  CHECK(sets.size() == 1);
  const auto& ring = sets.at("ring");
  CHECK(ring.at("first").at("seeds") == "0…1");
  CHECK(ring.at("second").at("seeds") == "2…3");
  CHECK(ring.at("pooled").at("seeds") == "0…3");
  CHECK(ring.at("first").at("rdf_minus_df") == map.at("evidence_map")[0].at("rdf_minus_df"));
  std::ifstream md_in(o.docs_dir + "/results-map.md");
  const std::string md((std::istreambuf_iterator<char>(md_in)), std::istreambuf_iterator<char>());
  CHECK(md.find("## Where RDF helps") != std::string::npos);
  CHECK(md.find("## Disjoint seed sets") != std::string::npos);
  CHECK(md.find("build/rdfl reproduce map --seeds 2") != std::string::npos);
  // --only: the named settings alone, from their cached sweeps (no new folder).
  o.only = {"lqr"};
  REQUIRE(Reproduce(o, settings) == 0);
  const nlohmann::json only = ReadJson(o.docs_dir + "/results-map.json");
  CHECK(only.at("evidence_map").size() == 2);
  for (const auto& row : only.at("evidence_map")) CHECK(row.at("table") == "lqr");
  CHECK(only.at("seed_sets").empty());
  CHECK(Folders(o.cache_dir).size() == 3);
  o.only = {"ring", "nope"};
  CHECK(rdfl::test::MessageOf<InputError>([&] { Reproduce(o, settings); }) ==
        "--only: unknown table setting 'nope' (accepted: ring, lqr)");
  o.only = {"ring", "ring"};
  CHECK(rdfl::test::MessageOf<InputError>([&] { Reproduce(o, settings); }) ==
        "--only: 'ring' is given twice");
  o.only.clear();
  fs::remove_all(root);
}

TEST_CASE("reproduce map: the paper's settings give a map row to every domain and model class") {
  RegisterBuiltinDomains();
  std::set<std::string> classes, second;
  for (const auto& s : PaperTableSettings(2)) {
    classes.insert(s.domain + " / " + s.model_class);
    if (s.second_seed_set) second.insert(s.id);
  }
  // toy, cancer ×2, cancer-lqr ×2, mountain car (tabular + three classes), point mass, and
  // the four benchmark domains (deep-sea-treasure, resource-gathering, fruit-tree, four-room).
  CHECK(classes.size() == 14);
  CHECK(second.count("table1_0.25") == 1);
  CHECK(second.count("table1_0.75") == 1);
}

TEST_CASE("rdfl reproduce: map is an accepted target, --only refuses unknown and repeated ids") {
  const std::string docs = rdfl::test::Scratch("evidence_cli_docs"),
                    cache = rdfl::test::Scratch("evidence_cli");
  const std::string where = " --docs " + docs + " --cache " + cache;
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("reproduce nope" + where), "figures, map, all");
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("reproduce map --only nope" + where),
                                     "--only: unknown table setting 'nope' (accepted: table2, table1_0.25,");
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("reproduce map --only table2,table2" + where),
                                     "--only: 'table2' is given twice");
  rdfl::test::CheckOneLineInputError(rdfl::test::RunRdfl("reproduce map --only table2,,table3" + where),
                                     "--only: empty setting id");
  CHECK_FALSE(fs::exists(cache));  // refused before anything ran
  CHECK(rdfl::test::RunRdfl("reproduce --help").out.find("map") != std::string::npos);
}
