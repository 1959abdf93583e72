// Figures a reviewer accepts (docs/sweeps.md "Plots and choosing λ", docs/figures/figures.md):
// one style per method in every figure, bands and paired intervals, categorical and bar
// kinds, readable ranges, marked P(w) regions, named files and an index — checked on the
// gnuplot text and the rendered files of `rdfl plot` and of reproduce's figure functions
// run on a small sweep.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "domains/builtin.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/figure_index.h"
#include "experiments/report/gnuplot.h"
#include "experiments/report/method_style.h"
#include "experiments/report/returns_figure.h"
#include "experiments/reproduce/figures.h"
#include "experiments/sweep/results_store.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunCommand;
using test::RunRdfl;

namespace {

long SizeOf(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// STEM.png, .svg and .gp exist and are more than an empty frame; returns the .gp text.
std::string CheckRendered(const std::string& stem) {
  CAPTURE(stem);
  CHECK(SizeOf(stem + ".png") > 8000);
  CHECK(SizeOf(stem + ".svg") > 4000);
  const std::string gp = test::ReadText(stem + ".gp");
  CHECK(Contains(gp, "plot $"));
  return gp;
}

// The plot clause of the series titled `title` (or "title (identical to …)") in a .gp text.
std::string ClauseOf(const std::string& gp, const std::string& title) {
  for (const std::string end : {"\"", " ("}) {
    const auto at = gp.find("title \"" + title + end);
    if (at != std::string::npos) return gp.substr(gp.rfind('$', at), at - gp.rfind('$', at));
  }
  return "";
}

// The small sweep every figure test draws: four methods, two λ, two P(w), an --eval-pw.
const std::string& SmallSweep() {
  static const std::string dir = [] {
    const std::string d = test::Scratch("figures_sweep");
    RunCommand("rm -rf " + d);
    const auto r = RunRdfl(
        "sweep --domain slippery-ring --methods df,mle,rdf,true --lambda 0.1,1 "
        "--pw uniform:0.5:1 --pw uniform:0.75:1 --eval-pw uniform:0.75:1 --seeds 3 "
        "--iterations 2 --restarts 1 --jobs 1 --out " +
        d);
    INFO(r.err);
    REQUIRE(r.status == 0);
    return d;
  }();
  return dir;
}

Series Line(const std::string& name, std::vector<double> x, std::vector<double> y,
            std::vector<double> err = {}) {
  return {name, std::move(x), std::move(y), std::move(err)};
}

nlohmann::json Row(const std::string& method, double lambda, int seed, double J_avg) {
  return {{"method", method},   {"lambda", lambda},
          {"w_train", 1.0},     {"pw", "uniform:0.5:1"},
          {"seed_index", seed}, {"J_train", J_avg / 2},
          {"J_avg", J_avg},     {"per_w", nlohmann::json::array({{{"w", 0.5}, {"J", J_avg}}})}};
}

}  // namespace

TEST_CASE("figures: a method's style is fixed by its name, distinct from every other method's") {
  std::set<std::string> colours;
  for (const std::string m : {"df", "mle", "true", "rdf"}) {
    CHECK(GnuplotStyle(MethodStyle(m)) == GnuplotStyle(MethodStyle(m)));
    colours.insert(MethodStyle(m, 1.0).colour);
  }
  CHECK(colours.size() == 4);
  std::set<std::string> rdf;  // λ of one sweep: one style each, none a colour of df, mle, true
  for (double lambda : {0.0, 0.1, 1.0, 10.0, 100.0}) {
    rdf.insert(GnuplotStyle(MethodStyle("rdf", lambda)));
    for (const std::string m : {"df", "mle", "true"})
      CHECK(MethodStyle("rdf", lambda).colour != MethodStyle(m).colour);
  }
  CHECK(rdf.size() == 5);
  CHECK(GnuplotStyle(MethodStyle("lqr-certainty")) == GnuplotStyle(MethodStyle("lqr-certainty")));
  for (int i = 0; i < 3; ++i)
    for (const std::string m : {"df", "mle", "true", "rdf"})
      CHECK(QuantityStyle(i).colour != MethodStyle(m).colour);
}

TEST_CASE("figures: the paired difference pairs by seed, whatever the order of the rows") {
  // RDF = DF + 1 seed by seed, with seeds far apart: pairing by position would mix seeds.
  std::vector<nlohmann::json> rows;
  const double df_J[] = {10.0, 40.0, 20.0, 80.0, 30.0};
  for (int seed = 0; seed < 5; ++seed) {
    rows.push_back(Row("df", 0.0, seed, df_J[seed]));
    rows.push_back(Row("rdf", 1.0, seed, df_J[seed] + 1.0));
  }
  rows.push_back(Row("rdf", 1.0, 7, 999.0));  // a seed DF lacks: left out of the pairs
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    std::shuffle(rows.begin(), rows.end(), rng);
    const auto groups = Aggregate(rows);
    const auto& methods = groups.begin()->second;
    const MethodStats *df = nullptr, *rdf = nullptr;
    for (const auto& m : methods) (m.method == "df" ? df : rdf) = &m;
    REQUIRE((df && rdf));
    const Stat d = PairedDifference(*rdf, *df, &MethodStats::J_avg);
    REQUIRE(d.values.size() == 5);
    CHECK(d.mean() == doctest::Approx(1.0));
    CHECK(d.stderror() == doctest::Approx(0.0));
    CHECK(PairedDifference(*df, *rdf, &MethodStats::J_train).mean() == doctest::Approx(-0.5));
  }
}

TEST_CASE("gnuplot: constant series, coinciding curves, categories and bars") {
  Plot flat{"t", "x", "y", {Line("a", {0, 1, 2}, {-98.0, -98.0, -98.0})}};
  const std::string gp = PlotCommands(flat);
  // Not gnuplot's ±1 % widening: at least ±10 % of the value, at least ±1.
  CHECK(Contains(gp, "set yrange [-107.8:-88.2]"));
  Plot zero{"t", "x", "y", {Line("a", {0, 1}, {0.0, 0.0})}};
  CHECK(Contains(PlotCommands(zero), "set yrange [-1:1]"));
  Plot slope{"t", "x", "y", {Line("a", {0, 1}, {0.0, 5.0})}};
  CHECK(!Contains(PlotCommands(slope), "set yrange"));

  Plot same{"t",
            "x",
            "y",
            {Line("df", {0, 1, 2}, {1, 5, 9}), Line("rdf", {0, 1, 2}, {1, 5 + 1e-6, 9}),
             Line("mle", {0, 1, 2}, {1, 6, 9})}};
  const std::string twins = PlotCommands(same);
  CHECK(Contains(twins, "title \"rdf (identical to df)\""));
  CHECK(Contains(twins, "title \"mle\""));

  Plot categories{"t", "variant", "y", {}, false, "categories"};
  categories.xtic_labels = {"a", "b", "c"};
  categories.series = {{"df", {0, 1, 2}, {1, 2, 3}, {0.1, 0.1, 0.1}},
                       {"rdf", {0, 1, 2}, {1, 2, 3}, {0.1, 0.1, 0.1}}};
  const std::string cat = PlotCommands(categories);
  CHECK(!Contains(cat, "lines"));  // no line joins two categories
  CHECK(Contains(cat, "with yerrorbars"));
  CHECK(Contains(cat, "-0.075 1 0.1\n"));  // df and rdf side by side around x = 0
  CHECK(Contains(cat, "0.075 1 0.1\n"));

  Plot alone{"t", "method", "y", {}, false, "categories"};  // one series per category (EUM per method)
  alone.xtic_labels = {"df", "mle"};
  alone.series = {Line("df", {0}, {1}, {0.1}), Line("mle", {1}, {2}, {0.1})};
  CHECK(Contains(PlotCommands(alone), "$d1 << EOD\n1 2 0.1\n"));  // at its category's centre

  Plot bars{"t", "bin", "count", {}, false, "histogram"};
  bars.series = {Line("df", {5, 15}, {3, 4}), Line("rdf", {5, 15}, {3, 4})};
  const std::string hist = PlotCommands(bars);
  CHECK(Contains(hist, "with boxes"));
  CHECK(Contains(hist, "set boxwidth 4 absolute"));
  CHECK(Contains(hist, "\n3 3\n"));  // bars of one bin side by side: 5 − 2, 5 + 2
  CHECK(Contains(hist, "\n7 3\n"));
  CHECK(Contains(hist, "set yrange [0:*]"));
}

TEST_CASE("figures: the P(w) regions of the w axis") {
  const auto two = PwIntervals("uniform:0.5:0.6+beta:2:2:0.8:1;exclude=train");
  REQUIRE(two.size() == 2);
  CHECK(two[0].first == doctest::Approx(0.5));
  CHECK(two[0].second == doctest::Approx(0.6));
  CHECK(two[1].first == doctest::Approx(0.8));
  CHECK(two[1].second == doctest::Approx(1.0));
  CHECK(PwIntervals("simplex:4").empty());
  const auto regions = PreferenceRegions("uniform:0.5:1", {"uniform:0.75:1"}, "0.9");
  REQUIRE(regions.size() == 3);
  CHECK(regions[1].label == "--eval-pw uniform:0.75:1");
  CHECK(regions[2].x0 == regions[2].x1);  // w_train: a line
  CHECK(FileTag("uniform:0.5:1;exclude=train") == "uniform-0.5-1-exclude-train");
}

TEST_CASE("plot: every figure kind of a sweep, named by group, styled by method, listed in figures.md") {
  const std::string dir = SmallSweep();
  RunCommand("rm -rf " + dir + "/plots");
  const auto r = RunRdfl("plot " + dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string plots = dir + "/plots/";
  const std::string index = test::ReadText(plots + "figures.md");
  std::map<std::string, std::string> gp;  // kind -> script of the first group
  for (const std::string group : {"wtrain0.7_pw-uniform-0.5-1", "wtrain0.7_pw-uniform-0.75-1"})
    for (const std::string kind :
         {"returns_vs_w", "javg_vs_lambda", "delta_vs_lambda", "eum", "hypervolume"}) {
      const std::string stem = kind + "_" + group;
      const std::string text = CheckRendered(plots + stem);
      if (!gp.count(kind)) gp[kind] = text;
      CHECK(Contains(index, "[" + stem + ".png](" + stem + ".png)"));
    }
  CHECK(RunCommand("ls " + plots + " | grep -c '_[0-9]\\.png'").out == "0\n");  // no _0, _1 names
  // The same method, the same style, in every figure it appears in.
  for (const std::string method : {"df", "mle", "true"}) {
    const LineStyle style = MethodStyle(method);
    for (const std::string kind : {"returns_vs_w", "javg_vs_lambda", "eum"}) {
      CAPTURE(method);
      CAPTURE(kind);
      const std::string clause = ClauseOf(gp[kind], method);
      CHECK(Contains(clause, Cat("lc rgb '", style.colour, "'")));
      CHECK(Contains(clause, Cat(" pt ", style.point, " ")));
    }
  }
  CHECK(Contains(ClauseOf(gp["returns_vs_w"], "rdf λ=0.1"), GnuplotStyle(MethodStyle("rdf", 0.1))));
  // Bands of ± s.e. and the marked regions on the returns figure; paired RDF − DF below J(avg).
  CHECK(Contains(gp["returns_vs_w"], "with filledcurves"));
  CHECK(Contains(gp["returns_vs_w"], "band: ± s.e."));
  CHECK(Contains(gp["returns_vs_w"], "\"--eval-pw uniform:0.75:1\""));
  CHECK(Contains(gp["returns_vs_w"], "\"training P(w) uniform:0.5:1\""));
  CHECK(Contains(gp["returns_vs_w"], "\"w_train\""));
  CHECK(Contains(gp["javg_vs_lambda"], "paired by seed"));
  CHECK(Contains(gp["javg_vs_lambda"], "set multiplot"));
  CHECK(!Contains(gp["eum"], "lines"));  // methods are categories
  CHECK(Contains(gp["returns_vs_w"], "set key outside below"));
}

TEST_CASE("reproduce: every figure kind renders from a small sweep and is indexed in figures.md") {
  RegisterBuiltinDomains();  // Fig 3 evaluates the toy itself
  const auto rows = ResultsStore::ReadRows(SmallSweep());
  const std::string docs = test::Scratch("figures_docs");
  RunCommand("rm -rf " + docs + " && mkdir -p " + docs);
  std::vector<nlohmann::json> one_pw;
  for (const auto& row : rows)
    if (row["pw"] == "uniform:0.5:1") one_pw.push_back(row);
  const auto groups = Aggregate(one_pw);
  const auto& [key, methods] = *groups.begin();
  std::vector<const MethodStats*> shown;
  for (const auto& m : methods) shown.push_back(&m);
  ReturnsFigure(shown, key, "Ring", "build/rdfl reproduce table2", docs, "fig4_returns_vs_w_ring");
  const std::string fig4 = CheckRendered(docs + "/fig4_returns_vs_w_ring");
  CHECK(Contains(fig4, "with filledcurves"));
  CHECK(Contains(ClauseOf(fig4, "df"), GnuplotStyle(MethodStyle("df"))));

  PercentileFigure(one_pw, docs);
  const std::string fig5 = CheckRendered(docs + "/fig5_percentile_toy");
  CHECK(Contains(fig5, "with boxes"));
  CHECK(!Contains(fig5, "lines"));
  CHECK(Contains(ClauseOf(fig5, "df"), "fc rgb '" + MethodStyle("df").colour + "'"));

  nlohmann::json fig3_json;
  const std::string fig3_md = NonIdentifiabilityFigure(docs, &fig3_json, 0.5);
  const std::string fig3 = CheckRendered(docs + "/fig3_nonidentifiability_toy");
  CHECK(Contains(fig3, "argmax of J(w_train)"));
  CHECK(!Contains(fig3, "two DF solutions"));
  // Two DF solutions are marked only when they differ in J(avg), and never as one point twice.
  const bool spread = fig3_json["J_avg_low"] != fig3_json["J_avg_high"];
  CHECK(Contains(fig3, "lowest and highest J(avg)") == spread);
  CHECK(Contains(fig3_md, "ranges from") == spread);

  LambdaFigures(one_pw, docs);
  const std::string fig7 = CheckRendered(docs + "/fig7_lambda_cancer");
  CHECK(Contains(fig7, "paired by seed"));
  CHECK(Contains(fig7, "with filledcurves"));
  CheckRendered(docs + "/fig6_delta_cancer");

  const std::string md =
      VariantFigure(rows, docs, "fig7_pw_variants_ring", "Ring: P(w) variants", "P(w)", false);
  const std::string variants = CheckRendered(docs + "/fig7_pw_variants_ring");
  CHECK(!Contains(variants, "lines"));  // P(w) variants are categories, not joined
  CHECK(Contains(variants, "\"uniform:0.75:1\" 1"));
  CHECK(Contains(variants, "paired by seed"));
  CHECK(Contains(md, "RDF − DF, paired"));

  const std::string index = test::ReadText(docs + "/figures.md");
  for (const std::string stem :
       {"fig4_returns_vs_w_ring", "fig5_percentile_toy", "fig3_nonidentifiability_toy", "fig7_lambda_cancer",
        "fig6_delta_cancer", "fig7_pw_variants_ring"})
    CHECK(Contains(index, "[" + stem + ".png]"));
  CHECK(Contains(index, "`build/rdfl reproduce table2`"));  // each entry keeps its own command
  CHECK(Contains(index, "`build/rdfl reproduce figures`"));
}
