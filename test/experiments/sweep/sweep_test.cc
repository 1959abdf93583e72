// Sweeps: the cell grid, resume after SIGKILL with a different --jobs, refusal when the
// definition changed, torn last lines, shards, and determinism.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/report/lambda_selection.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_definition.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunCommand;
using test::RunRdfl;

namespace {

const std::string kSweep =
    "sweep --domain toy --methods df,rdf,mle --lambda 0,1 --pw uniform:0.5:1 --pw uniform:0.75:1 --pw-points "
    "5 "
    "--seeds 2 --iterations 4 --restarts 1 ";

}  // namespace

TEST_CASE("sweep cells: the Cartesian product, λ only for RDF, unique keys, hashed seeds") {
  RegisterBuiltinDomains();
  SweepDefinition d;
  d.domain = "toy";
  d.methods = {Method::kDf, Method::kRdf, Method::kMle};
  d.lambdas = {0.0, 0.1, 1.0, 10.0};
  d.pws = {{"uniform:0.5:1", 5, QuadratureRule::kTrapezoid},
           {"uniform:0.75:1", 5, QuadratureRule::kTrapezoid}};
  d.w_trains = {PreferenceFromScalar(1.0), PreferenceFromScalar(0.8)};
  d.seeds = 5;
  d.root_seed = 42;
  const auto cells = EnumerateCells(d);
  CHECK(cells.size() == (1 + 4 + 1) * 2 * 2 * 5);
  std::set<std::string> keys;
  std::set<std::uint64_t> seeds;
  for (const auto& c : cells) {
    keys.insert(c.key);
    seeds.insert(c.seed);
    if (c.method != Method::kRdf) CHECK(c.lambda == 0.0);
  }
  CHECK(keys.size() == cells.size());
  CHECK(seeds.size() == 5);
  CHECK(seeds.count(42) == 0);
  CHECK(seeds.count(43) == 0);
  SweepDefinition other = d;
  other.base.adam.iterations += 1;
  const auto diffs = DefinitionDifferences(d.ToJson(), other.ToJson());
  REQUIRE(diffs.size() == 1);
  CHECK(diffs[0].find("shared/iterations") == 0);
}

TEST_CASE("sweep: killed with SIGKILL and resumed with other --jobs, it matches an uninterrupted run" *
          doctest::test_suite("end_to_end")) {
  const std::string a = test::Scratch("sweep_test_a"), b = test::Scratch("sweep_test_b");
  RunCommand("rm -rf " + a + " " + b);
  // Uninterrupted, one job.
  const auto full = RunRdfl(kSweep + "--jobs 1 --out " + b);
  REQUIRE(full.status == 0);
  const auto reference = test::SweepRowNumbers(b);
  CHECK(reference.size() == 16);  // (df + 2 rdf + mle) × 2 P(w) × 2 seeds
  // Killed midway (SIGKILL cannot be caught: whatever was written is what survives).
  RunCommand("timeout -s KILL 2 " + std::string(RDFL_BINARY) + " " + kSweep + "--jobs 1 --out " + a);
  const std::size_t survived = ResultsStore::ReadRows(a).size();
  MESSAGE("cells finished before SIGKILL: ", survived, " of 16");
  // Resume with two jobs; then a second resume has nothing left to do.
  const auto resumed = RunRdfl(kSweep + "--jobs 2 --resume --out " + a);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(resumed.out.find(rdfl::Cat(survived, " already done")) != std::string::npos);
  CHECK(test::SweepRowNumbers(a) == reference);
  const auto again = RunRdfl(kSweep + "--jobs 2 --resume --out " + a);
  CHECK(again.out.find("16 already done, 0 run now") != std::string::npos);
  // The CSV has one header and one line per cell.
  const auto lines = RunCommand("wc -l < " + a + "/results.csv");
  CHECK(std::stoi(lines.out) == 17);
  RunCommand("rm -rf " + a + " " + b);
}

TEST_CASE(
    "sweep: a torn last line is dropped and re-run, a changed definition is refused with the differences") {
  const std::string dir = test::Scratch("sweep_test_torn");
  RunCommand("rm -rf " + dir);
  const std::string base = "sweep --domain slippery-ring --methods df,mle --seeds 3 --restarts 1 ";
  const std::string small = base + "--iterations 3 ";
  REQUIRE(RunRdfl(small + "--out " + dir).status == 0);
  const auto reference = test::SweepRowNumbers(dir);
  // Cut the file inside its last line, as a kill during a write would.
  RunCommand("head -c -40 " + dir + "/results.jsonl > " + dir + "/x && mv " + dir + "/x " + dir +
             "/results.jsonl");
  CHECK(ResultsStore::ReadRows(dir).size() == 5);
  const auto resumed = RunRdfl(small + "--resume --out " + dir);
  REQUIRE(resumed.status == 0);
  CHECK(resumed.out.find("5 already done, 1 run now") != std::string::npos);
  CHECK(test::SweepRowNumbers(dir) == reference);
  // Without --resume an existing sweep is not overwritten.
  const auto again = RunRdfl(small + "--out " + dir);
  CHECK(again.status == 2);
  CHECK(again.err.find("add --resume") != std::string::npos);
  // A changed definition is refused, naming what changed.
  const auto changed = RunRdfl(base + "--iterations 4 --resume --out " + dir);
  CHECK(changed.status == 2);
  CHECK(changed.err.find("shared/iterations: 3 -> 4") != std::string::npos);
  // The manifest re-runs the sweep as a config file.
  const auto rerun = RunRdfl("sweep --config " + dir + "/manifest.ini --resume");
  INFO(rerun.err);
  CHECK(rerun.status == 0);
  CHECK(rerun.out.find("6 already done, 0 run now") != std::string::npos);
  RunCommand("rm -rf " + dir);
}

TEST_CASE("sweep: shards partition the cells and together equal the whole sweep") {
  const std::string dir = test::Scratch("sweep_test_shards"), whole = test::Scratch("sweep_test_whole");
  RunCommand("rm -rf " + dir + " " + whole);
  const std::string s =
      "sweep --domain slippery-ring --methods df,rdf --lambda 0.5,2 --seeds 2 --iterations 3 --restarts 1 ";
  REQUIRE(RunRdfl(s + "--out " + whole).status == 0);
  for (const char* shard : {"0/3", "1/3", "2/3"})
    REQUIRE(RunRdfl(s + "--shard " + shard + " --resume --out " + dir).status == 0);
  CHECK(test::SweepRowNumbers(dir) == test::SweepRowNumbers(whole));
  CHECK(RunRdfl(s + "--shard 3/3 --out /tmp/rdfl_never").err.find("--shard: expected I/N with 0 <= I < N") !=
        std::string::npos);
  RunCommand("rm -rf " + dir + " " + whole + " /tmp/rdfl_never");
}

namespace {

// A results.jsonl row as RunSweepCell writes it, with the fields select-lambda reads.
nlohmann::json Row(int index, const std::string& method, double lambda, const std::string& pw, int seed_index,
                   double J_train, double J_avg) {
  char key[17];
  std::snprintf(key, sizeof key, "%016x", index + 1);
  return {{"key", key},
          {"index", index},
          {"method", method},
          {"lambda", lambda},
          {"pw", pw},
          {"w_train", 1.0},
          {"seed_index", seed_index},
          {"J_train", J_train},
          {"J_avg", J_avg},
          {"per_w", nlohmann::json::array({{{"w", 1.0}, {"J", J_train}}})}};
}

// Writes `rows` as a sweep folder: with the manifest of the definition they are cells of (toy;
// df and rdf λ = 0, 1, 10; each P(w) of `pws` at one point; w_train 1; 2 seeds), each row
// keyed as its cell and its per_w at its cell's test point, since plot and select-lambda
// check both against the manifest (definition_cells.h).
void WriteSweep(const std::string& dir, std::vector<nlohmann::json> rows,
                const std::vector<std::string>& pws) {
  nlohmann::json d = {{"domain", "toy"},
                      {"domain_options", nlohmann::json::array()},
                      {"methods", {"df", "rdf"}},
                      {"lambdas", {0.0, 1.0, 10.0}},
                      {"w_trains", {1.0}},
                      {"seeds", 2},
                      {"root_seed", 0},
                      {"shared", nlohmann::json::object()},
                      {"pws", nlohmann::json::array()}};
  for (const auto& pw : pws) d["pws"].push_back({{"spec", pw}, {"points", 1}, {"rule", "mean"}});
  const auto cells = DefinitionCells(d, dir + "/manifest.json");
  for (auto& row : rows)
    for (const auto& [key, c] : cells)
      if (c.method == row["method"] && c.pw_spec == row["pw"] && c.seed_index == row["seed_index"] &&
          (c.method != "rdf" || c.lambda == row["lambda"])) {
        row["key"] = key;
        row["per_w"][0]["w"] = c.test_points[0][0];
      }
  std::ofstream(dir + "/manifest.json") << nlohmann::json{{"definition", d}}.dump() << "\n";
  std::ofstream out(dir + "/results.jsonl");
  for (const auto& row : rows) out << row.dump() << "\n";
}

}  // namespace

TEST_CASE("select-lambda: when no λ qualifies, the advice follows the shape of δ(λ)") {
  const std::string dir = test::Scratch("sweep_test_select");
  RunCommand("rm -rf " + dir + " && mkdir -p " + dir);
  // Four groups (by P(w)), DF J_train 10 on both seeds; RDF's δ(λ) for λ = 0, 1, 10 is
  // flat (4, 4, 4: with RDF's J(avg) 100 above DF's, or not above it), falling (6, 4, 3)
  // or lowest in the middle (5, 3, 4).
  const std::map<std::string, std::vector<double>> deltas = {{"uniform:0:1", {4, 4, 4}},
                                                             {"uniform:0.1:1", {4, 4, 4}},
                                                             {"uniform:0.5:1", {6, 4, 3}},
                                                             {"uniform:0.25:1", {5, 3, 4}}};
  std::vector<nlohmann::json> rows;
  std::vector<std::string> pws;
  int index = 0;
  for (const auto& [pw, delta] : deltas) {
    pws.push_back(pw);
    for (int seed = 0; seed < 2; ++seed) {
      rows.push_back(Row(index++, "df", 0.0, pw, seed, 10.0, 0.0));
      const double J_avg = pw == "uniform:0.1:1" ? -1.0 : 100.0;
      const double noise = seed == 0 ? 0.01 : -0.01;  // a standard error of 0.01
      for (std::size_t l = 0; l < 3; ++l)
        rows.push_back(
            Row(index++, "rdf", std::vector<double>{0, 1, 10}[l], pw, seed, 10.0 - delta[l] + noise, J_avg));
    }
  }
  WriteSweep(dir, rows, pws);
  const auto r = RunRdfl("select-lambda " + dir + " --delta 2");
  INFO(r.err);
  CHECK(r.status == 1);
  const auto line = [&](const std::string& pw) {
    const std::size_t at = r.out.find("P(w) = " + pw + ":");
    REQUIRE(at != std::string::npos);
    return r.out.substr(at, r.out.find('\n', at) - at);
  };
  CHECK(line("uniform:0:1")
            .find("delta does not move with lambda (4 over lambda 0 to 10): RDF's solution is the "
                  "same at every lambda of the sweep; DF's theta scores higher in RDF's objective "
                  "once lambda exceeds about dJ(avg)/delta = 100/4 = 25") != std::string::npos);
  CHECK(line("uniform:0.1:1").find("RDF's J(avg) is not above DF's, so check the training") !=
        std::string::npos);
  CHECK(line("uniform:0.5:1").find("delta falls from 6 to 3 over lambda 0 to 10: sweep larger lambdas") !=
        std::string::npos);
  CHECK(line("uniform:0.25:1")
            .find("the smallest delta is 3 at lambda 1 and the larger lambdas of the sweep do "
                  "not lower it") != std::string::npos);
  // With δ = 4 the flat and the falling groups select λ = 0 and λ = 1.
  const auto ok = RunRdfl("select-lambda " + dir + " --delta 4.5");
  CHECK(ok.status == 0);
  CHECK(ok.out.find("P(w) = uniform:0:1: lambda = 0 (delta 4") != std::string::npos);
  CHECK(ok.out.find("P(w) = uniform:0.5:1: lambda = 1 (delta 4") != std::string::npos);
  RunCommand("rm -rf " + dir);
}

TEST_CASE(
    "select-lambda: reports the paper's smallest feasible λ and Eq 6's best J(avg), and when they differ") {
  const std::string dir = test::Scratch("sweep_test_select_rules");
  RunCommand("rm -rf " + dir + " && mkdir -p " + dir);
  // DF J_train 10 on both seeds. Per group, RDF's J_train and J(avg) at λ = 0, 1, 10:
  // - uniform:0.5:1: δ < 0 everywhere (RDF beats DF at w_train too) and J(avg) grows with
  //   λ: the paper's rule takes λ = 0, the worst J(avg); Eq 6 takes λ = 10.
  // - uniform:0:1: δ < 0 everywhere and J(avg) falls with λ: both take λ = 0.
  // - uniform:0.25:1: δ = 5, 1, 0, so with D = 2 λ = 1 and 10 are feasible, J(avg) 3, 1, 2:
  //   λ = 1 by the paper's rule, λ = 10 by Eq 6 (λ = 0 has the best J(avg) but is infeasible).
  struct Group {
    std::vector<double> J_train, J_avg;
  };
  const std::map<std::string, Group> groups = {{"uniform:0.5:1", {{11, 12, 13}, {1, 2, 3}}},
                                               {"uniform:0:1", {{11, 12, 13}, {3, 2, 1}}},
                                               {"uniform:0.25:1", {{5, 9, 10}, {3, 1, 2}}}};
  std::vector<nlohmann::json> rows;
  std::vector<std::string> pws;
  int index = 0;
  for (const auto& [pw, g] : groups) {
    pws.push_back(pw);
    for (int seed = 0; seed < 2; ++seed) {
      rows.push_back(Row(index++, "df", 0.0, pw, seed, 10.0, 0.0));
      for (std::size_t l = 0; l < 3; ++l) {
        // Seed noise that grows with λ: the paired J(avg) gain of λ = 10 over λ = 0 is
        // 2 ± 0.2 per seed (mean 2, standard error 0.2).
        const double noise = (seed == 0 ? 0.1 : -0.1) * static_cast<double>(l);
        rows.push_back(Row(index++, "rdf", std::vector<double>{0, 1, 10}[l], pw, seed, g.J_train[l],
                           g.J_avg[l] + noise));
      }
    }
  }
  WriteSweep(dir, rows, pws);
  const auto r = RunRdfl("select-lambda " + dir + " --delta 2");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto line = [&](const std::string& pw) {
    const std::size_t at = r.out.find("P(w) = " + pw + ":");
    REQUIRE(at != std::string::npos);
    return r.out.substr(at, r.out.find('\n', at) - at);
  };
  INFO(r.out);
  CHECK(line("uniform:0.5:1")
            .find(": lambda = 0 (delta -1 <= 2, J(avg) 1); the rules differ: Eq 6 (the best "
                  "J(avg) with delta <= 2) takes lambda = 10 (delta -3, J(avg) 3, +2 paired "
                  "over 2 seeds, s.e. 0.2)") != std::string::npos);
  CHECK(line("uniform:0:1").find(": lambda = 0 (delta -1 <= 2, J(avg) 3; also Eq 6's choice") !=
        std::string::npos);
  CHECK(line("uniform:0.25:1").find(": lambda = 1 (delta 1 <= 2, J(avg) 1); the rules differ: Eq 6") !=
        std::string::npos);
  CHECK(line("uniform:0.25:1").find("takes lambda = 10 (delta 0, J(avg) 2,") != std::string::npos);

  const auto js = RunRdfl("select-lambda " + dir + " --delta 2 --json");
  REQUIRE(js.status == 0);
  std::map<std::string, nlohmann::json> by_pw;
  const nlohmann::json document = nlohmann::json::parse(js.out);
  for (const auto& g : document["groups"]) by_pw[g["pw"].get<std::string>()] = g;
  const auto& up = by_pw.at("uniform:0.5:1");
  CHECK(up["lambda"] == 0.0);
  CHECK(up["best_feasible"]["lambda"] == 10.0);
  CHECK(up["best_feasible"]["delta"].get<double>() == doctest::Approx(-3.0));
  CHECK(up["best_feasible"]["J_avg"].get<double>() == doctest::Approx(3.0));
  CHECK(up["rules_differ"] == true);
  CHECK(up["J_avg_gain"]["mean"].get<double>() == doctest::Approx(2.0));
  CHECK(up["J_avg_gain"]["stderror"].get<double>() == doctest::Approx(0.2));
  CHECK(up["J_avg_gain"]["seeds"] == 2);
  const auto& down = by_pw.at("uniform:0:1");
  CHECK(down["lambda"] == 0.0);
  CHECK(down["best_feasible"]["lambda"] == 0.0);
  CHECK(down["rules_differ"] == false);
  CHECK_FALSE(down.contains("J_avg_gain"));
  CHECK(by_pw.at("uniform:0.25:1")["best_feasible"]["lambda"] == 10.0);

  // D = 0: in uniform:0.25:1 only λ = 10 (δ = 0) is feasible, so both rules take it.
  const auto tight = RunRdfl("select-lambda " + dir + " --delta 0 --json");
  CHECK(tight.status == 0);
  const nlohmann::json tight_document = nlohmann::json::parse(tight.out);
  int seen = 0;
  for (const auto& g : tight_document["groups"])
    if (g["pw"] == "uniform:0.25:1") {
      ++seen;
      CHECK(g["lambda"] == 10.0);  // δ = 0 ≤ 0
      CHECK(g["best_feasible"]["lambda"] == 10.0);
      CHECK(g["rules_differ"] == false);
    }
  CHECK(seen == 1);
  RunCommand("rm -rf " + dir);
}

TEST_CASE("select-lambda rules: on random δ(λ) curves, Fig 6 is the smallest feasible λ and Eq 6 the best") {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int differ = 0, infeasible = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::vector<DeltaPoint> curve;
    const int n = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < n; ++i)
      curve.push_back({std::pow(10.0, i - 1.0), unit(rng), 0.0, std::round(4.0 * unit(rng))});  // ties in J
    std::shuffle(curve.begin(), curve.end(), rng);
    const double D = 0.5 * unit(rng);
    const LambdaSelection s = SelectLambda(curve, D);
    bool any = false;
    for (const auto& p : curve) any |= p.delta <= D;
    REQUIRE(s.smallest_feasible.has_value() == any);
    REQUIRE(s.best_feasible.has_value() == any);
    if (!any) {
      ++infeasible;
      CHECK_FALSE(s.rules_differ());
      continue;
    }
    CHECK(s.smallest_feasible->delta <= D);
    CHECK(s.best_feasible->delta <= D);
    for (const auto& p : curve) {
      if (p.delta > D) continue;
      CHECK(s.smallest_feasible->lambda <= p.lambda);
      CHECK(s.best_feasible->J_avg >= p.J_avg);
      if (p.J_avg == s.best_feasible->J_avg) CHECK(s.best_feasible->lambda <= p.lambda);  // ties: smaller λ
    }
    CHECK(s.best_feasible->J_avg >= s.smallest_feasible->J_avg);
    CHECK(s.rules_differ() == (s.best_feasible->lambda != s.smallest_feasible->lambda));
    differ += s.rules_differ();
  }
  CHECK(differ > 100);
  CHECK(infeasible > 50);
}
