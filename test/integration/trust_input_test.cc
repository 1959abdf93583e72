// Issue 31, classes 4 and 5: hand-edited or foreign sweep folders are counted exactly or
// refused; no input reaches an internal error, a hang on a special file, or a message that
// hides the range it enforces.
#include <sys/stat.h>

#include <doctest/doctest.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/pw_spec.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/metrics_table.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/results_store.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::CheckOneLineInputError;
using test::ReadText;
using test::RunCommand;
using test::RunRdfl;

namespace {

const std::string kQuick = " --iterations 2 --restarts 1 --pw-points 3 --jobs 1 ";

std::vector<std::string> Lines(const std::string& path) {
  std::vector<std::string> lines;
  std::istringstream in(ReadText(path));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void WriteLines(const std::string& path, const std::vector<std::string>& lines) {
  std::ofstream out(path, std::ios::trunc);
  for (const auto& l : lines) out << l << "\n";
}

// A copy of the sweep folder `from` at `to` whose results.jsonl line `line` (1-based) has
// been changed by `edit` (or, with line 0, whose manifest's definition has).
template <class Edit>
std::string Edited(const std::string& from, const std::string& name, int line, Edit edit) {
  const std::string to = test::Scratch(name);
  RunCommand(Cat("rm -rf ", to, " && cp -r ", from, " ", to, " && rm -f ", to, "/claims.*"));
  if (line == 0) {
    nlohmann::json manifest = nlohmann::json::parse(ReadText(to + "/manifest.json"));
    edit(manifest["definition"]);
    std::ofstream(to + "/manifest.json", std::ios::trunc) << manifest.dump(2) << "\n";
    return to;
  }
  auto lines = Lines(to + "/results.jsonl");
  nlohmann::json row = nlohmann::json::parse(lines.at(static_cast<std::size_t>(line - 1)));
  edit(row);
  lines[static_cast<std::size_t>(line - 1)] = row.dump();
  WriteLines(to + "/results.jsonl", lines);
  return to;
}

// A 4-cell toy sweep (df, rdf λ = 1 × 2 seeds), run once per test process.
std::string SmallSweep(const std::string& name, const std::string& extra = "") {
  const std::string dir = test::Scratch(name);
  RunCommand("rm -rf " + dir);
  const auto r =
      RunRdfl("sweep --domain toy --methods df,rdf --lambda 1 --seeds 2" + kQuick + extra + " --out " + dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return dir;
}

// Removes this process's scratch folders whose names start with `prefix`.
void CleanUp(const std::string& prefix) { RunCommand("rm -rf " + test::Scratch(prefix) + "*"); }

}  // namespace

TEST_CASE(
    "sweep folders: a row of another sweep is refused by merge, plot and select-lambda, never counted") {
  const std::string a = SmallSweep("trust_a"), b = SmallSweep("trust_b", "--seed 7");
  const std::string foreign = Lines(b + "/results.jsonl").front();
  // Appended: 5 rows of a 4-cell sweep (merge said "5 of 4"); in place of a real row: merge
  // said the sweep was complete.
  const std::string extra = test::Scratch("trust_extra"), replaced = test::Scratch("trust_replaced");
  RunCommand(
      Cat("rm -rf ", extra, " ", replaced, " && cp -r ", a, " ", extra, " && cp -r ", a, " ", replaced));
  auto lines = Lines(a + "/results.jsonl");
  REQUIRE(lines.size() == 4);
  lines.push_back(foreign);
  WriteLines(extra + "/results.jsonl", lines);
  lines.pop_back();
  lines[2] = foreign;
  WriteLines(replaced + "/results.jsonl", lines);
  for (const auto& [dir, line] : {std::pair{extra, 5}, std::pair{replaced, 3}}) {
    const std::string needle = Cat(dir, "/results.jsonl:", line, ": cell ");
    const std::string out = test::Scratch("trust_merge_out");
    RunCommand("rm -rf " + out);
    const auto merged = RunRdfl(Cat("merge ", out, " ", dir));
    CheckOneLineInputError(merged, needle);
    CHECK(merged.err.find("is not a cell of the sweep's definition") != std::string::npos);
    CHECK(!test::Exists(out + "/results.jsonl"));
    CheckOneLineInputError(RunRdfl(Cat("select-lambda ", dir, " --delta 1")), needle);
    CheckOneLineInputError(RunRdfl(Cat("plot ", dir)), needle);
  }
  // The same row twice is one cell, said as such.
  auto twice = Lines(a + "/results.jsonl");
  twice.push_back(twice.front());
  const std::string dup = test::Scratch("trust_dup");
  RunCommand(Cat("rm -rf ", dup, " && cp -r ", a, " ", dup));
  WriteLines(dup + "/results.jsonl", twice);
  CheckOneLineInputError(RunRdfl(Cat("select-lambda ", dup, " --delta 1")), "results.jsonl:5: cell ");
  for (const char* p :
       {"trust_a", "trust_b", "trust_extra", "trust_replaced", "trust_dup", "trust_merge_out"})
    CleanUp(p);
}

TEST_CASE(
    "sweep rows: every field the reports read is checked against its cell, naming file, line and field") {
  const std::string a = SmallSweep("trust_rows");
  struct Case {
    const char* name;
    std::function<void(nlohmann::json&)> edit;
    const char* field;
  };
  const std::vector<Case> cases = {
      // per_w of the wrong length: the hypervolume was computed over it (4x off).
      {"short_per_w", [](nlohmann::json& r) { r["per_w"].erase(r["per_w"].size() - 1); }, "field 'per_w'"},
      {"long_per_w", [](nlohmann::json& r) { r["per_w"].push_back(r["per_w"][0]); }, "field 'per_w'"},
      {"per_w_w_size",
       [](nlohmann::json& r) {
         r["per_w"][0]["w"] = {0.5, 0.25, 0.25};
       },
       "field 'per_w[0].w'"},
      {"per_w_moved", [](nlohmann::json& r) { r["per_w"][1]["w"] = 0.123; }, "field 'per_w[1].w'"},
      {"V_size", [](nlohmann::json& r) { r["per_w"][0]["V"] = {1.0}; }, "field 'per_w[0].V'"},
      // JSON has no inf: written by a program, it is null (refused by the row schema).
      {"J_inf", [](nlohmann::json& r) { r["per_w"][0]["J"] = 1e308 * 10; }, "field 'per_w'"},
      {"method", [](nlohmann::json& r) { r["method"] = r["method"] == "df" ? "mle" : "df"; },
       "field 'method'"},
      {"w_train", [](nlohmann::json& r) { r["w_train"] = 0.25; }, "field 'w_train'"},
      {"pw", [](nlohmann::json& r) { r["pw"] = "uniform:0:1"; }, "field 'pw'"},
      {"seed_index", [](nlohmann::json& r) { r["seed_index"] = 7; }, "field 'seed_index'"},
      {"regions", [](nlohmann::json& r) { r["regions"] = 5; }, "field 'regions'"},
      {"history",
       [](nlohmann::json& r) {
         r["history"] = {1.0, 1e308 * 10};
       },
       "field 'history'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!test::InSanitizedSample(static_cast<int>(i))) continue;  // each case runs the same readers
    const auto& c = cases[i];
    CAPTURE(c.name);
    const std::string dir = Edited(a, Cat("trust_rows_", c.name), 2, c.edit);
    const auto r = RunRdfl(Cat("select-lambda ", dir, " --delta 1"));
    CheckOneLineInputError(r, Cat(dir, "/results.jsonl:2: ", c.field));
    CheckOneLineInputError(RunRdfl(Cat("merge ", test::Scratch("trust_rows_out_") + c.name, " ", dir)),
                           Cat("results.jsonl:2: ", c.field));
    // sweep --resume: refused, not skipped as finished (and then refused by plot).
    RunCommand("rm -rf " + test::Scratch("trust_rows_out_") + c.name);
    CheckOneLineInputError(RunRdfl("sweep --domain toy --methods df,rdf --lambda 1 --seeds 2" + kQuick +
                                   "--resume --out " + dir),
                           Cat("results.jsonl:2: ", c.field));
  }
  CleanUp("trust_rows");
}

TEST_CASE("sweep rows: a number beyond the largest double, written as text, is refused naming the line") {
  const std::string a = SmallSweep("trust_rows_text");
  auto lines = Lines(a + "/results.jsonl");
  nlohmann::json row = nlohmann::json::parse(lines[1]);
  row["J_train"] = 12345.678;
  lines[1] = row.dump();
  lines[1].replace(lines[1].find("12345.678"), 9, "-1e999");
  WriteLines(a + "/results.jsonl", lines);
  CheckOneLineInputError(RunRdfl(Cat("select-lambda ", a, " --delta 1")), Cat(a, "/results.jsonl:2: "));
  RunCommand("rm -rf " + a);
}

TEST_CASE(
    "sweep manifests: a definition field out of range or of the wrong kind is refused, naming the field") {
  const std::string a = SmallSweep("trust_manifest");
  struct Case {
    const char* name;
    std::function<void(nlohmann::json&)> edit;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"seeds_negative", [](nlohmann::json& d) { d["seeds"] = -5; },
       "field 'definition.seeds' must be an integer in [1, 200000] (got -5)"},
      {"seeds_text", [](nlohmann::json& d) { d["seeds"] = "2"; }, "field 'definition.seeds'"},
      {"seeds_huge", [](nlohmann::json& d) { d["seeds"] = 1e12; }, "field 'definition.seeds'"},
      {"method", [](nlohmann::json& d) { d["methods"] = {5}; }, "field 'definition.methods'"},
      {"lambda", [](nlohmann::json& d) { d["lambdas"] = {-1.0}; }, "field 'definition.lambdas'"},
      {"w_train", [](nlohmann::json& d) { d["w_trains"] = {1.5}; }, "field 'definition.w_trains[0]'"},
      {"pw", [](nlohmann::json& d) { d["pws"][0]["spec"] = "beta:0:1"; }, "field 'definition.pws[0]'"},
      {"pw_points", [](nlohmann::json& d) { d["pws"][0]["points"] = 0; }, "field 'definition.pws[0].points'"},
      {"root_seed", [](nlohmann::json& d) { d["root_seed"] = -1; }, "field 'definition.root_seed'"},
      {"no_methods", [](nlohmann::json& d) { d.erase("methods"); }, "field 'definition.methods' is missing"},
      {"not_object", [](nlohmann::json& d) { d = 5; }, "no readable sweep definition"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!test::InSanitizedSample(static_cast<int>(i))) continue;  // each case runs the same readers
    const auto& c = cases[i];
    CAPTURE(c.name);
    const std::string dir = Edited(a, Cat("trust_manifest_", c.name), 0, c.edit);
    CheckOneLineInputError(RunRdfl(Cat("select-lambda ", dir, " --delta 1")), c.message);
    CheckOneLineInputError(RunRdfl(Cat("plot ", dir)), c.message);
    const std::string out = test::Scratch(Cat("trust_manifest_out_", c.name));
    RunCommand("rm -rf " + out);
    const auto merged = RunRdfl(Cat("merge ", out, " ", dir));
    CheckOneLineInputError(merged, c.message);
    CHECK(!test::Exists(out + "/results.jsonl"));
  }
  // A manifest.json that is not JSON at all.
  const std::string junk = Edited(a, "trust_manifest_junk", 0, [](nlohmann::json&) {});
  std::ofstream(junk + "/manifest.json", std::ios::trunc) << "{not json";
  CheckOneLineInputError(RunRdfl(Cat("select-lambda ", junk, " --delta 1")), "manifest.json: not valid JSON");
  CleanUp("trust_manifest");
}

TEST_CASE("sweep manifests: the cells rebuilt from a manifest are exactly the cells the sweep ran") {
  // Every key a complete sweep wrote is a cell of its definition, and there are no others:
  // with axes, several domains, --eval-pw, K = 3, a root seed and several w_train.
  const std::vector<std::string> sweeps = {
      "--domain toy --methods mle,df,rdf --lambda 0.5,2 --w-train 0.25,0.75 --iterations 1",
      "--domain toy --methods mle --axis domain.spacing=0.5,1 --axis tau=0.2,0.3 --seeds 2 --seed 9",
      "--domain toy,slippery-ring --methods mle --eval-pw uniform:0:0.5 --pw uniform:0.5:1 --pw beta:2:3",
  };
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    CAPTURE(sweeps[i]);
    const std::string dir = test::Scratch(Cat("trust_cells_", i));
    RunCommand("rm -rf " + dir);
    const auto r = RunRdfl("sweep " + sweeps[i] + " --restarts 1 --pw-points 3 --jobs 1 --out " + dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto cells = DefinitionCells(ReadManifestDefinition(dir, true), dir + "/manifest.json");
    std::set<std::string> rebuilt, written;
    for (const auto& [key, cell] : cells) rebuilt.insert(key);
    for (const auto& row : ResultsStore::ReadRows(dir)) written.insert(row.at("key").get<std::string>());
    CHECK(rebuilt == written);
    CHECK(RunRdfl(Cat("select-lambda ", dir, " --delta 1")).err.find("missing") == std::string::npos);
  }
  CleanUp("trust_cells");
}

TEST_CASE("plot groups: two w_train that differ in the 13th digit are two groups, titled apart") {
  const std::string dir = test::Scratch("trust_wtrain");
  RunCommand("rm -rf " + dir);
  const auto r =
      RunRdfl("sweep --domain toy --methods mle --w-train 0.5,0.5000000000001" + kQuick + "--out " + dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto groups = Aggregate(ResultsStore::ReadRows(dir));
  REQUIRE(groups.size() == 2);
  std::set<std::string> titles;
  for (const auto& [key, methods] : groups) titles.insert(GroupTitle(key));
  CHECK(titles.size() == 2);
  CHECK(titles.count("w_train = 0.5000000000001, P(w) = uniform:0.5:1") == 1);
  CleanUp("trust_wtrain");
}

TEST_CASE(
    "aggregation: returns near the largest double give finite statistics or a numerical error, never inf") {
  Stat s;
  s.values = {-1e308, 0.5};
  CHECK(std::isfinite(s.mean()));
  CHECK(s.mean() == doctest::Approx(-5e307).epsilon(1e-12));
  CHECK(std::isfinite(s.stddev()));
  CHECK(s.stddev() == doctest::Approx(std::sqrt(2.0) * 0.5e308).epsilon(1e-12));
  s.values = {1e308, 1e308, 1e308};
  CHECK(s.mean() == 1e308);
  CHECK(s.stddev() == 0.0);
  // J = −1e308 in a row (the instance): metrics.md says the mean, with no "inf".
  const std::string dir = SmallSweep("trust_huge");
  const std::string huge_j = Edited(dir, "trust_huge_j", 1, [](nlohmann::json& r) { r["J_avg"] = -1e308; });
  const std::string text =
      MetricsMarkdown(Aggregate(ResultsStore::ReadRows(huge_j)), ResultsStore::ReadRows(huge_j));
  CHECK(text.find("inf") == std::string::npos);
  CHECK(text.find("-5e+307") != std::string::npos);
  // Per-basis returns of ±1e308: the hypervolume overflows, which plot refuses (exit 3).
  const std::string huge_v = Edited(dir, "trust_huge_v", 1, [](nlohmann::json& r) {
    r["per_w"][0]["V"] = {1e308, -1e308};
  });
  const auto plot = RunRdfl("plot " + huge_v);
  CHECK(plot.status == 3);
  CHECK(plot.err.find("not finite") != std::string::npos);
  CHECK(ReadText(huge_v + "/plots/metrics.md").empty());
  CleanUp("trust_huge");
}

TEST_CASE(
    "special files: a FIFO, a device or a folder where a file is expected is refused at once, never read") {
  const std::string d = test::Scratch("trust_special");
  RunCommand(Cat("rm -rf ", d, " && mkdir -p ", d, "/sweep ", d, "/mdp ", d, "/folder.ini && mkfifo ", d,
                 "/fifo ", d, "/sweep/results.jsonl ", d, "/sweep/manifest.json"));
  for (const char* name : {"problem.json", "rewards.mtx"}) RunCommand(Cat("mkfifo ", d, "/mdp/", name));
  const std::string rdfl = std::string("timeout 20 ") + RDFL_BINARY + " ";
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"train --config " + d + "/fifo", "not a regular file"},
      {"train --config /dev/zero", "not a regular file"},
      {"select-lambda " + d + "/sweep --delta 1", "a FIFO, not a regular file"},
      {"plot " + d + "/sweep", "a FIFO, not a regular file"},
      {"merge " + d + "/out " + d + "/sweep", "a FIFO, not a regular file"},
      {"train --domain file --domain-option dir=" + d + "/mdp --method mle", "a FIFO, not a regular file"},
      {"--plugin " + d + "/fifo domains", "a FIFO, not a shared library file"},
      {"--plugin /dev/zero domains", "a character device, not a shared library file"},
      {"train --config " + d + "/folder.ini", "directory"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    const auto r = RunCommand(rdfl + c.args);
    CHECK(r.status != 124);  // timeout(1): the read blocked
    CheckOneLineInputError(r, c.needle);
  }
  CleanUp("trust_special");
}

TEST_CASE(
    "P(w): every beta and Dirichlet spec the grammar accepts integrates exactly under gauss, the rest is "
    "refused naming --pw") {
  for (const char* spec : {"beta:1e308:1", "beta:1:1e308", "beta:500.5:1"}) {
    CAPTURE(spec);
    PwOptions o;
    o.spec = spec;
    o.rule = QuadratureRule::kGauss;
    o.points = 5;
    const std::string m = test::MessageOf<InputError>([&] { MakeQuadrature(o); });
    INFO(m);
    CHECK(m.rfind(Cat("--pw '", spec, "'"), 0) == 0);
  }
  CheckOneLineInputError(RunRdfl("evaluate --domain toy --true-model --pw beta:1e308:1 --pw-rule gauss"),
                         "--pw 'beta:1e308:1': beta needs A, B >= 1 and <= 500");
  // Every rule at the ends of the range: normalised weights, or a refusal naming --pw.
  for (const char* spec : {"beta:500:500", "beta:500:1", "beta:1:500", "beta:500:500:0.25:0.5", "beta:1:1"})
    for (auto rule : {QuadratureRule::kTrapezoid, QuadratureRule::kMean, QuadratureRule::kGauss,
                      QuadratureRule::kClenshawCurtis, QuadratureRule::kAdaptive})
      for (int n : {1, 3, 64}) {
        CAPTURE(spec);
        CAPTURE(ToString(rule));
        CAPTURE(n);
        PwOptions o;
        o.spec = spec;
        o.rule = rule;
        o.points = n;
        try {
          const Quadrature q = MakeQuadrature(o);
          double mass = 0;
          for (double c : q.weights) {
            CHECK((c > 0 && std::isfinite(c)));
            mass += c;
          }
          CHECK(mass == doctest::Approx(1.0).epsilon(1e-12));
        } catch (const InputError& e) {
          CHECK(std::string(e.what()).rfind(Cat("--pw '", spec, "'"), 0) == 0);
        }
      }
  // Inside the range: the Gauss–Jacobi rule reproduces the Beta mean and variance (degree
  // <= 2n − 1 is exact) at every parameter scale up to the bound and every node count.
  for (double a : {1.0, 1.5, 7.0, 123.0, 499.5, 500.0})
    for (double b : {1.0, 2.5, 250.0, 500.0})
      for (int n : {2, 5, 20, 64}) {
        CAPTURE(a);
        CAPTURE(b);
        CAPTURE(n);
        PwOptions o;
        o.spec = Cat("beta:", a, ":", b);
        o.rule = QuadratureRule::kGauss;
        o.points = n;
        const Quadrature q = MakeQuadrature(o);
        double mass = 0, mean = 0, second = 0;
        for (std::size_t i = 0; i < q.points.size(); ++i) {
          mass += q.weights[i];
          mean += q.weights[i] * q.points[i][0];
          second += q.weights[i] * q.points[i][0] * q.points[i][0];
        }
        const double m = a / (a + b), v = a * b / ((a + b) * (a + b) * (a + b + 1));
        CHECK(mass == doctest::Approx(1.0).epsilon(1e-12));
        CHECK(mean == doctest::Approx(m).epsilon(1e-9));
        CHECK(second - mean * mean == doctest::Approx(v).epsilon(1e-6));
      }
  // Dirichlet-gauss (Stroud, through Gauss–Jacobi too): the mean at the bound.
  PwOptions o;
  o.spec = "dirichlet-gauss:500/1/3:4";
  o.bases = 3;
  const Quadrature q = MakeQuadrature(o);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < q.points.size(); ++i) mean += q.weights[i] * q.points[i];
  CHECK(mean[0] == doctest::Approx(500.0 / 504.0).epsilon(1e-9));
  CHECK(mean[2] == doctest::Approx(3.0 / 504.0).epsilon(1e-9));
  o.spec = "dirichlet-gauss:1e308/1/1:4";
  CHECK(test::MessageOf<InputError>([&] { MakeQuadrature(o); }).find("and <= 500") != std::string::npos);
}

TEST_CASE("numeric flags: a refused value is shown with the digits that put it out of range") {
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"train --domain toy --method rdf --lambda 1000000.0000001",
       "--lambda: must be in [0, 1000000] (got 1000000.0000001)"},
      {"train --domain toy --method df --learning-rate 4.9e-324",
       "--learning-rate: '4.9e-324' is too small to represent"},
      {"train --domain toy --method df --learning-rate 4.9e-324", ">= 2.2250738585072014e-308"},
      {"train --domain toy --method df --tau 1e-400", "--tau: '1e-400' is too small to represent"},
      {"train --domain toy --method df --tau 1e309",
       "--tau: expected a finite number of magnitude at most 1.7976931348623157e+308"},
      {"train --domain toy --method df --tau 1000.0000000001", "(got 1000.0000000001)"},
      {"sweep --domain toy --lambda 1000000.0000001 --methods rdf --dry-run", "(got 1000000.0000001)"},
      {"train --domain toy --method df --domain-option spacing=4.9e-324", "too small to represent"},
  };
  for (const auto& c : cases) {
    CAPTURE(c.args);
    CheckOneLineInputError(RunRdfl(c.args), c.needle);
  }
}
