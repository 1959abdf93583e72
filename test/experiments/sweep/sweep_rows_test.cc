// What a sweep row keeps (schema 2: learning curve, restart objectives, per-basis returns,
// EUM), results.csv flat (one column per scalar, domain options and regions as columns),
// rows of the older schema read and of a newer one refused, and `plot` for every K: the w
// axis for K = 2, simplex figures for K = 3, per-basis slices for K > 3.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "experiments/report/simplex_plot.h"
#include "experiments/sweep/flat_row.h"
#include "experiments/sweep/row_schema.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunCommand;
using test::RunRdfl;

namespace {

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<nlohmann::json> Rows(const std::string& dir) {
  std::vector<nlohmann::json> rows;
  for (const auto& line : Lines(test::ReadText(dir + "/results.jsonl")))
    rows.push_back(nlohmann::json::parse(line));
  return rows;
}

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

// A file-domain MDP (the 3-state ring of file_domain_test.cc) with K reward bases.
std::string WriteRing(int K) {
  const std::string dir = test::Scratch(Cat("rows_ring_k", K));
  REQUIRE(RunCommand("rm -rf " + dir + " && mkdir -p " + dir).status == 0);
  std::ofstream(dir + "/problem.json")
      << R"({"n": 3, "m": 2, "gamma": 0.9, "tau": 0.3, "terminates": "any"})";
  std::ofstream(dir + "/P_true.mtx")
      << "%%MatrixMarket matrix coordinate real general\n6 3 9\n"
         "1 1 0.9\n2 2 0.7\n2 1 0.2\n3 2 0.9\n4 3 0.7\n4 2 0.2\n5 3 0.9\n6 1 0.7\n6 3 0.2\n";
  std::ofstream(dir + "/K_0.mtx") << "%%MatrixMarket matrix coordinate real general\n6 3 6\n"
                                     "1 1 0.95\n2 2 0.95\n3 2 0.95\n4 3 0.95\n5 3 0.95\n6 1 0.95\n";
  std::ofstream(dir + "/K_1.mtx") << "%%MatrixMarket matrix coordinate real general\n6 3 6\n"
                                     "1 2 0.95\n2 1 0.95\n3 3 0.95\n4 2 0.95\n5 1 0.95\n6 3 0.95\n";
  std::ostringstream rewards;
  rewards << "%%MatrixMarket matrix array real general\n6 " << K << "\n";
  for (int k = 0; k < K; ++k)
    for (int row = 0; row < 6; ++row) rewards << ((row + k) % 3 == 0 ? 1.0 : 0.25 * k) << "\n";
  std::ofstream(dir + "/rewards.mtx") << rewards.str();
  std::ofstream(dir + "/d0.mtx") << "%%MatrixMarket matrix array real general\n3 1\n1\n0\n0\n";
  return dir;
}

}  // namespace

TEST_CASE(
    "sweep rows: learning curve, restart objectives, per-basis returns and EUM, and a flat results.csv") {
  const std::string dir = test::Scratch("rows_flat");
  RunCommand("rm -rf " + dir);
  REQUIRE(RunRdfl("sweep --domain toy --domain-option spacing=1 --methods df,mle,rdf,true --lambda 0.5 "
                  "--seeds 2 --iterations 3 --restarts 2 --pw-points 3 --eval-pw uniform:0.9:1 --eval-pw "
                  "points:0.6@2,0.9@1 --jobs 1 --out " +
                  dir)
              .status == 0);
  const auto rows = Rows(dir);
  REQUIRE(rows.size() == 8);
  for (const auto& r : rows) {
    CAPTURE(r["method"]);
    CHECK(r["schema"] == kSweepRowSchema);
    const bool trains = r["method"] == "df" || r["method"] == "rdf";
    CHECK(r["history"].size() == (trains ? 4u : 0u));  // the start and 3 Adam steps
    CHECK(r["restart_objectives"].size() == (trains ? 2u : 0u));
    for (const auto& p : r["per_w"]) {
      REQUIRE(p["V"].size() == 2);
      const double w = p["w"];
      CHECK(w * p["V"][0].get<double>() + (1 - w) * p["V"][1].get<double>() ==
            doctest::Approx(p["J"].get<double>()));
    }
    CHECK(r["EUM"].get<double>() >= r["J_avg"].get<double>() - 1e-9);  // the best of the set at each w
    // Regret against the exact CCS (experiments/method/regret.h), on P(w) and each region.
    REQUIRE(r["regret"].is_object());
    CHECK(r["regret"]["per_w"].size() == r["per_w"].size());
    CHECK(r["regret"]["worst"]["regret"].get<double>() >= r["regret"]["expected"].get<double>() - 1e-9);
    for (const auto& region : r["regions"]) CHECK(std::isfinite(region["regret"]["expected"].get<double>()));
  }
  // Flat CSV: a header of scalars, the options and regions as columns, the same number of
  // fields in every line, and no JSON list or object in any field.
  const auto lines = Lines(test::ReadText(dir + "/results.csv"));
  REQUIRE(lines.size() == 9);
  const auto header = ParseCsvHeader(lines[0]);
  for (const char* column : {"domain", "domain.spacing", "method", "lambda", "w_train", "seed_index", "J_avg",
                             "J_avg[uniform:0.9:1]", "J_avg[points:0.6@2,0.9@1]", "EUM", "shared.iterations",
                             "health.min_rcond", "regret.expected", "regret.worst.regret", "regret.captured"})
    CHECK_MESSAGE(std::find(header.begin(), header.end(), column) != header.end(), column);
  for (const char* list : {"theta", "per_w", "history", "restart_objectives", "regions", "domain_options"})
    CHECK(std::find(header.begin(), header.end(), list) == header.end());
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto fields = ParseCsvHeader(lines[i]);
    CHECK(fields.size() == header.size());
    for (const auto& f : fields) CHECK((f.empty() || (f.front() != '[' && f.front() != '{')));
  }
  // A resumed store rebuilds the same CSV from the JSONL.
  const std::string before = test::ReadText(dir + "/results.csv");
  RunCommand("rm " + dir + "/results.csv");
  REQUIRE(RunRdfl("sweep --config " + dir + "/manifest.ini --resume").status == 0);
  CHECK(test::ReadText(dir + "/results.csv") == before);
}

TEST_CASE("sweep rows: rows of schema 1 are read (metrics left out, said so), a newer schema is refused") {
  const std::string dir = test::Scratch("rows_schema");
  RunCommand("rm -rf " + dir);
  REQUIRE(
      RunRdfl("sweep --domain slippery-ring --methods df,mle --seeds 2 --iterations 2 --restarts 1 --jobs 1 "
              "--out " +
              dir)
          .status == 0);
  auto rows = Rows(dir);
  const auto rewrite = [&](const std::vector<nlohmann::json>& new_rows) {
    std::ofstream out(dir + "/results.jsonl");
    for (const auto& r : new_rows) out << r.dump() << "\n";
  };
  std::vector<nlohmann::json> old = rows;
  for (auto& r : old) {  // as an rdfl before schema 2 wrote them
    for (const char* f : {"schema", "history", "restart_objectives", "EUM"}) r.erase(f);
    for (auto& p : r["per_w"]) p.erase("V");
  }
  rewrite(old);
  const auto plot = RunRdfl("plot " + dir);
  CHECK(plot.status == 0);
  const std::string metrics = test::ReadText(dir + "/plots/metrics.md");
  CHECK(metrics.find("schema 1") != std::string::npos);
  // A schema-2 row missing a field of schema 2 is refused naming the field.
  auto broken = rows;
  broken[1].erase("history");
  rewrite(broken);
  test::CheckOneLineInputError(RunRdfl("plot " + dir), "results.jsonl:2: field 'history' is missing");
  auto newer = rows;
  newer[0]["schema"] = kSweepRowSchema + 1;
  rewrite(newer);
  test::CheckOneLineInputError(RunRdfl("plot " + dir), "newer rdfl");
}

TEST_CASE("plot: K = 2 on the w axis, K = 3 simplex figures per method, K = 4 a slice per basis") {
  for (int K : {2, 3, 4}) {
    CAPTURE(K);
    const std::string ring = WriteRing(K), dir = test::Scratch(Cat("rows_plot_k", K));
    RunCommand("rm -rf " + dir);
    const std::string pw = K == 2 ? "uniform:0:1" : "simplex:2";
    REQUIRE(RunRdfl("sweep --domain file --domain-option dir=" + ring +
                    " --methods df,rdf,true --lambda 1 --pw " + pw +
                    " --iterations 2 --restarts 1 --jobs 1 --out " + dir)
                .status == 0);
    REQUIRE(RunRdfl("plot " + dir).status == 0);
    const std::string plots = dir + "/plots/";
    // File names say which group they hold: w_train (1/0/…) and P(w).
    const std::string tag =
        K == 2 ? "_wtrain1_pw-uniform-0-1" : Cat("_wtrain1", K == 3 ? "-0-0" : "-0-0-0", "_pw-simplex-2");
    CHECK(Exists(plots + "returns_vs_w" + tag + ".png") == (K == 2));
    CHECK(Exists(plots + "returns_simplex_df" + tag + ".png") == (K == 3));
    CHECK(Exists(plots + "returns_simplex_rdf_lambda1" + tag + ".png") == (K == 3));
    for (int k = 1; k <= 4; ++k) CHECK(Exists(Cat(plots, "returns_vs_w", k, tag, ".png")) == (K == 4));
    CHECK(Exists(plots + "eum" + tag + ".png"));
    CHECK(Exists(plots + "hypervolume" + tag + ".png"));  // K ≤ kMaxHypervolumeBases = 6
    CHECK(Exists(plots + "returns_simplex_rdf_lambda1_minus_df_" + tag.substr(1) + ".png") == (K == 3));
    CHECK(Exists(plots + "gap_to_true_simplex_df_" + tag.substr(1) + ".png") == (K == 3));
    CHECK(Exists(plots + "gap_to_true_simplex_rdf_lambda1_" + tag.substr(1) + ".png") == (K == 3));
    if (K == 3) {
      // The difference maps hold the differences of the per-method maps, preference by preference.
      const auto column = [&](const std::string& stem) {
        const std::string gp = test::ReadText(plots + stem + ".gp");
        const auto start = gp.find("$d << EOD\n") + 10;
        std::vector<double> values;
        for (const auto& line : Lines(gp.substr(start, gp.find("EOD", start) - start))) {
          std::istringstream in(line);
          double x = 0, y = 0, v = 0;
          in >> x >> y >> v;
          values.push_back(v);
        }
        return values;
      };
      const auto df = column("returns_simplex_df" + tag), rdf = column("returns_simplex_rdf_lambda1" + tag),
                 truth = column("returns_simplex_true" + tag),
                 minus = column("returns_simplex_rdf_lambda1_minus_df_" + tag.substr(1)),
                 gap = column("gap_to_true_simplex_df_" + tag.substr(1));
      REQUIRE(minus.size() == df.size());
      REQUIRE(gap.size() == df.size());
      for (std::size_t i = 0; i < df.size(); ++i) {
        CHECK(minus[i] == doctest::Approx(rdf[i] - df[i]).epsilon(1e-9).scale(std::abs(df[i])));
        CHECK(gap[i] == doctest::Approx(truth[i] - df[i]).epsilon(1e-9).scale(std::abs(df[i])));
      }
    }
    if (K == 3) {
      // Every test preference at its own place in the triangle (before: all at x = 0).
      const std::string gp = test::ReadText(plots + "returns_simplex_df" + tag + ".gp");
      const auto start = gp.find("$d << EOD\n") + 10;
      std::set<std::string> positions;
      for (const auto& line : Lines(gp.substr(start, gp.find("EOD", start) - start))) {
        std::istringstream in(line);
        double x = 0, y = 0;
        in >> x >> y;
        positions.insert(Cat(x, ",", y));
      }
      CHECK(positions.size() == 6);  // simplex:2 has 6 points
    }
    // The domain's basis names label the axes or vertices (the file domain names its
    // columns "column k of rewards.mtx"): every figure over the preferences names them.
    const std::string over_w = K == 2   ? "returns_vs_w" + tag
                               : K == 3 ? "returns_simplex_df" + tag
                                        : Cat("returns_vs_w", 1, tag);
    const std::string script = test::ReadText(plots + over_w + ".gp");
    for (int k = 0; k < (K == 3 ? 3 : 1); ++k)
      CHECK(script.find(Cat("column ", k, " of rewards.mtx")) != std::string::npos);
    if (K == 3)
      for (const char* stem : {"returns_simplex_rdf_lambda1_minus_df_", "gap_to_true_simplex_df_"})
        CHECK(test::ReadText(plots + stem + tag.substr(1) + ".gp").find("column 2 of rewards.mtx") !=
              std::string::npos);
    const std::string metrics = test::ReadText(plots + "metrics.md");
    CHECK(metrics.find("Hypervolume reference point") != std::string::npos);
  }
}

TEST_CASE("sweep rows: the NumPy snippet of docs/sweeps.md reads results.jsonl into arrays") {
  if (RunCommand("/usr/bin/python3 -c 'import numpy'").status != 0) {
    MESSAGE("skipped: no /usr/bin/python3 with NumPy");
    return;
  }
  const std::string doc = test::ReadText(std::string(RDFL_TEST_SOURCE_DIR) + "/../docs/sweeps.md");
  const auto marker = doc.find("<!-- results.jsonl snippet");
  REQUIRE(marker != std::string::npos);
  const auto begin = doc.find("```python\n", marker) + 10;
  std::string code = doc.substr(begin, doc.find("```", begin) - begin);
  const std::string dir = test::Scratch("rows_snippet");
  RunCommand("rm -rf " + dir);
  REQUIRE(RunRdfl("sweep --domain slippery-ring --methods df,mle,rdf --lambda 1 --seeds 2 --iterations 2 "
                  "--restarts 1 --jobs 1 --out " +
                  dir)
              .status == 0);
  const std::string documented = "runs/toy-lambda/results.jsonl";
  REQUIRE(code.find(documented) != std::string::npos);
  code.replace(code.find(documented), documented.size(), dir + "/results.jsonl");
  std::ofstream(dir + "/snippet.py") << code;
  const auto r = RunCommand("/usr/bin/python3 " + dir + "/snippet.py");
  CHECK(r.status == 0);
  CHECK(r.err == "");
  const auto lines = Lines(r.out);
  REQUIRE(lines.size() == 3);  // df, mle, rdf
  CHECK(lines[0].rfind("df ", 0) == 0);
  CHECK(lines[2].rfind("rdf ", 0) == 0);
}

TEST_CASE(
    "plot: simplex vertices named by the rows' basis names, or by number when rows lack or disagree on "
    "them") {
  CHECK(SimplexVertexLabel({"gold", "gems", "enemy"}, 1) == "gems\nw = 0/1/0 (basis 2)");
  CHECK(SimplexVertexLabel({}, 2) == "w = 0/0/1 (basis 3)");
  const std::string ring = WriteRing(3), dir = test::Scratch("rows_plot_names");
  RunCommand("rm -rf " + dir);
  REQUIRE(
      RunRdfl("sweep --domain file --domain-option dir=" + ring +
              " --methods df,rdf --lambda 1 --pw simplex:2 --seeds 2 --iterations 2 --restarts 1 --jobs 1 "
              "--out " +
              dir)
          .status == 0);
  std::vector<nlohmann::json> rows;
  for (const auto& line : Lines(test::ReadText(dir + "/results.jsonl")))
    rows.push_back(nlohmann::json::parse(line));
  REQUIRE(rows.size() == 4);
  for (const auto& r : rows)
    CHECK(r.at("basis_names") ==
          nlohmann::json({"column 0 of rewards.mtx", "column 1 of rewards.mtx", "column 2 of rewards.mtx"}));
  const auto replot = [&](const std::vector<nlohmann::json>& edited) {
    std::ofstream out(dir + "/results.jsonl");
    for (const auto& r : edited) out << r.dump() << "\n";
    out.close();
    REQUIRE(RunRdfl("plot " + dir).status == 0);
    return test::ReadText(dir + "/plots/returns_simplex_df_wtrain1-0-0_pw-simplex-2.gp");
  };
  const auto strip = [](const nlohmann::json& r, bool disagree) {
    nlohmann::json e = r;
    if (disagree)
      e["basis_names"][0] = "renamed";
    else
      e.erase("basis_names");  // a row written before the field existed
    return e;
  };
  for (const bool disagree : {false, true}) {
    CAPTURE(disagree);
    std::vector<nlohmann::json> edited = rows;
    for (auto& r : edited)
      if (r.at("method") == "df" && (!disagree || r.at("seed_index") == 1)) r = strip(r, disagree);
    const std::string gp = replot(edited);
    CHECK(gp.find("rewards.mtx") == std::string::npos);
    CHECK(gp.find("w = 1/0/0 (basis 1)") != std::string::npos);
  }
  auto wrong = rows;
  wrong[0]["basis_names"] = {1, 2, 3};
  std::ofstream(dir + "/results.jsonl") << wrong[0].dump() << "\n";
  test::CheckOneLineInputError(RunRdfl("plot " + dir), "field 'basis_names' must be a list of strings");
}
