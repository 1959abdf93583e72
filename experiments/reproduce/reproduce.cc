#include "experiments/reproduce/reproduce.h"

#include "experiments/reproduce/lqr_rows.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/registry.h"
#include "experiments/file_output.h"
#include "experiments/json_io.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/gnuplot.h"
#include "experiments/reproduce/figures.h"
#include "experiments/reproduce/paper_numbers.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/run_sweep.h"

namespace rdfl {

void ReproduceOptions::Validate() const {
  static const char* kWhat[] = {"table1", "table2", "table3", "table3-classes", "table4", "figures", "all"};
  bool ok = false;
  for (const char* w : kWhat) ok = ok || what == w;
  if (!ok)
    throw InputError(Cat("--what: unknown target '", what,
                         "' (accepted: table1, table2, table3, table3-classes, table4, figures, all)"));
  if (seeds < 2) throw InputError(Cat("--seeds: must be >= 2 for standard deviations (got ", seeds, ")"));
  if (figure_seeds < 1) throw InputError(Cat("--figure-seeds: must be >= 1 (got ", figure_seeds, ")"));
  if (jobs < 1) throw InputError(Cat("--jobs: must be >= 1 (got ", jobs, ")"));
}

std::vector<nlohmann::json> RowsInCellOrder(std::vector<nlohmann::json> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("index").get<long long>() < b.at("index").get<long long>();
  });
  return rows;
}

namespace {

// δ of the verdict "RDF's J(w_train) within δ of DF's", as a fraction of |DF's mean
// J(w_train)|: the paper's own RDF gives up to 11% of DF's training return (Table 1,
// w_train 0.75: 12.4 -> 11.0) and calls that loss minimal (docs/reproducing.md).
constexpr double kDeltaFraction = 0.10;

struct Experiment {
  std::string name;  // cache folder stem
  SweepDefinition definition;
};

std::string Fixed(double x, int digits = 1) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << x;
  return o.str();
}

std::string MeanStd(const Stat& s) { return Fixed(s.mean()) + " ± " + Fixed(s.stddev()); }

SweepDefinition Definition(const std::string& domain_name, std::vector<Method> methods,
                           std::vector<double> lambdas, const std::string& w_train,
                           std::vector<std::string> pws, std::vector<std::string> eval_pws, int seeds,
                           int points = 0, std::vector<std::string> domain_options = {}) {
  DomainConfig config;  // the defaults below are those of the domain with these options
  for (const auto& kv : domain_options) config.Set(kv);
  auto domain = CreateDecisionDomain(domain_name, config);  // either planner family
  SweepDefinition d;
  d.domain = domain_name;
  d.domain_options = std::move(domain_options);
  d.base = DefaultSettings(*domain, Method::kDf);
  d.base.w_train = ParsePreference(w_train, domain->num_bases(), "w_train");
  d.methods = std::move(methods);
  d.lambdas = std::move(lambdas);
  d.w_trains = {d.base.w_train};
  for (const auto& spec : pws) {
    PwOptions o = d.base.pw;
    o.spec = spec;
    if (points > 0) o.points = points;
    d.pws.push_back(o);
  }
  for (const auto& spec : eval_pws) {
    PwOptions o = d.base.pw;
    o.spec = spec;
    d.eval_pws.push_back(o);
  }
  d.seeds = seeds;
  d.root_seed = 2023;
  return d;
}

std::vector<nlohmann::json> RunCached(const Experiment& e, const ReproduceOptions& o) {
  const std::string key = HashKey(e.definition.ToJson().dump() + GitCommit()).substr(0, 10);
  const std::string dir = Cat(o.cache_dir, "/", e.name, "-", key);
  std::cerr << "reproduce: " << e.name << " -> " << dir << "\n";
  SweepRunOptions run;
  run.out_dir = dir;
  run.jobs = o.jobs;
  run.resume = true;
  run.manifest_ini = "# written by rdfl reproduce\n";
  RunSweep(e.definition, run);  // creates the cache folder and its parents
  // results.jsonl holds rows in completion order, which --jobs > 1 varies from run to
  // run; every table and figure below reads them in cell order (seed order within a
  // method), so per-seed lists and sums are the same whatever the order cells finished.
  return RowsInCellOrder(ResultsStore::ReadRows(dir));
}

nlohmann::json StatJson(const Stat& s) {
  return {{"mean", s.mean()}, {"std", s.stddev()}, {"values", s.values}};
}

const PaperEntry* Paper(const std::string& table, const std::string& setting, const std::string& method) {
  for (const auto& p : PaperNumbers())
    if (p.table == table && p.setting == setting && p.method == method) return &p;
  return nullptr;
}

std::string PaperCell(const PaperEntry* p, bool avg) {
  if (!p) return "—";
  const double v = avg ? p->J_avg : p->J_train, s = avg ? p->J_avg_std : p->J_train_std;
  return s < 0 ? Fixed(v) : Fixed(v) + " ± " + Fixed(s);
}

struct TableOutput {
  std::string markdown;
  nlohmann::json json;
  std::vector<std::string> verdicts;
};

// One table setting: rows per method, significance, figures of J vs w.
TableOutput WriteSetting(const std::string& table, const std::string& title,
                         const std::vector<nlohmann::json>& rows, const std::string& command,
                         const ReproduceOptions& o, const std::string& figure) {
  TableOutput out;
  const auto groups = Aggregate(rows);
  if (groups.size() != 1)
    throw NumericalError(Cat("reproduce ", table, ": expected one group, got ", groups.size()));
  const auto& [key, methods] = *groups.begin();
  const MethodStats* rdf = BestRdf(methods);
  const MethodStats* df = Find(methods, "df");
  const MethodStats* mle = Find(methods, "mle");
  std::ostringstream md;
  md << "### " << title << "\n\n    " << command << "\n\n";
  md << "w_train = " << key.w_train << ", P(w) = " << key.pw << ", " << o.seeds
     << " seeds, mean ± std over seeds.";
  if (rdf) md << " RDF's λ = " << rdf->lambda << ".";
  md << "\n\n| method | J(w_train) | J(avg) |";
  const bool extra = rows.front().contains("regions");
  std::string extra_pw;
  if (extra) {
    extra_pw = rows.front()["regions"][0]["pw"];
    md << " J(avg) " << extra_pw << " |";
  }
  md << " paper J(w_train) | paper J(avg) |" << (extra ? " paper J(avg) " + extra_pw + " |" : "")
     << "\n|---|---|---|" << (extra ? "---|" : "") << "---|---|" << (extra ? "---|" : "") << "\n";
  // Extra-region J(avg) per method (mean, std over seeds), in seed order like the main
  // region (Aggregate sorts both), so per-seed lists pair the same seeds.
  std::map<std::string, Stat> extra_stats;
  for (const auto& m : methods)
    if (extra && !m.J_avg_regions.empty()) extra_stats[m.label()] = m.J_avg_regions.front();
  nlohmann::json methods_json;
  for (const auto& m : methods) {
    if (m.method == "rdf" && &m != rdf) continue;
    const PaperEntry* p = Paper(table, key.w_train, m.method);
    md << "| "
       << (m.method == "rdf"   ? "RDF"
           : m.method == "df"  ? "DF"
           : m.method == "mle" ? "MLE"
                               : "True")
       << " | " << MeanStd(m.J_train) << " | " << MeanStd(m.J_avg) << " |";
    if (extra) md << " " << MeanStd(extra_stats[m.label()]) << " |";
    md << " " << PaperCell(p, false) << " | " << PaperCell(p, true) << " |";
    if (extra) md << " " << (p ? Fixed(p->J_avg_extra) : "—") << " |";
    md << "\n";
    nlohmann::json mj{{"J_train", StatJson(m.J_train)}, {"J_avg", StatJson(m.J_avg)}, {"lambda", m.lambda}};
    if (extra) mj["J_avg_" + extra_pw] = StatJson(extra_stats[m.label()]);
    methods_json[m.method] = mj;
  }
  if (rdf && df) {
    const Stat d_avg = PairedDifference(*rdf, *df, &MethodStats::J_avg),
               d_train = PairedDifference(*rdf, *df, &MethodStats::J_train);
    const bool significant = d_avg.mean() > 2.0 * d_avg.stderror();
    // DF is best or tied on J(w_train) when no other learned model beats it by more than
    // two standard errors of the paired (by seed) difference (docs/reproducing.md).
    const auto tied_or_worse = [](const Stat& x_minus_df) {
      return x_minus_df.mean() <= 2.0 * x_minus_df.stderror();
    };
    const Stat d_train_mle = mle ? PairedDifference(*mle, *df, &MethodStats::J_train) : Stat{};
    const bool df_best_train = tied_or_worse(d_train) && (!mle || tied_or_worse(d_train_mle));
    // RDF may give up at most δ of DF's training return: δ = kDeltaFraction · |mean J_DF(w_train)|.
    const double delta = kDeltaFraction * std::abs(df->J_train.mean());
    const double rdf_loss = -d_train.mean();
    const bool rdf_within_delta = rdf_loss <= delta;
    const bool rdf_best_avg =
        rdf->J_avg.mean() >= df->J_avg.mean() && (!mle || rdf->J_avg.mean() >= mle->J_avg.mean());
    md << "\nPaired over seeds: RDF − DF on J(avg) = " << Fixed(d_avg.mean(), 3) << " ± "
       << Fixed(d_avg.stderror(), 3) << " (s.e.); on J(w_train) = " << Fixed(d_train.mean(), 3) << " ± "
       << Fixed(d_train.stderror(), 3);
    if (mle)
      md << "; MLE − DF on J(w_train) = " << Fixed(d_train_mle.mean(), 3) << " ± "
         << Fixed(d_train_mle.stderror(), 3);
    md << ". Pattern: DF best or tied on J(w_train) among DF/MLE/RDF (no X − DF above 2 s.e.): **"
       << (df_best_train ? "yes" : "no") << "**; RDF best J(avg): **" << (rdf_best_avg ? "yes" : "no")
       << "**; RDF − DF > 2 s.e.: **" << (significant ? "yes" : "no")
       << "**; RDF's J(w_train) within δ = " << Fixed(delta, 2) << " (" << Fixed(100.0 * kDeltaFraction, 0)
       << "% of |DF's J(w_train)|) of DF's, loss " << Fixed(rdf_loss, 3) << ": **"
       << (rdf_within_delta ? "yes" : "no") << "**.\n";
    out.json["rdf_minus_df"] = {{"J_avg", StatJson(d_avg)},
                                {"J_avg_stderror", d_avg.stderror()},
                                {"J_train", StatJson(d_train)},
                                {"J_train_stderror", d_train.stderror()},
                                {"significant", significant},
                                {"df_best_train", df_best_train},
                                {"rdf_best_avg", rdf_best_avg},
                                {"delta", delta},
                                {"rdf_within_delta", rdf_within_delta}};
    if (mle)
      out.json["mle_minus_df"] = {{"J_train", StatJson(d_train_mle)},
                                  {"J_train_stderror", d_train_mle.stderror()}};
    out.verdicts.push_back(Cat(
        table, " w_train ", key.w_train, ": DF best or tied J(w_train) ", df_best_train ? "yes" : "no",
        ", RDF best J(avg) ", rdf_best_avg ? "yes" : "no", ", RDF-DF > 2 s.e. ", significant ? "yes" : "no",
        ", RDF J(w_train) within delta = ", Fixed(delta, 2), " ", rdf_within_delta ? "yes" : "no"));
  }
  std::vector<const MethodStats*> shown;  // every method, RDF at the table's λ
  for (const auto& m : methods)
    if (m.method != "rdf" || &m == rdf) shown.push_back(&m);
  md << ReturnsFigure(shown, key, title, command, o.docs_dir + "/figures", figure);
  out.json["w_train"] = key.w_train;
  out.json["pw"] = key.pw;
  out.json["methods"] = methods_json;
  out.json["command"] = command;
  out.markdown = md.str();
  return out;
}

// The room above DF: the True method (planned on the fine grid of the true physics)
// minus DF, paired by seed, on J(w_train) and J(avg).
std::string RoomAboveDf(const std::vector<nlohmann::json>& rows, nlohmann::json* json) {
  const auto groups = Aggregate(rows);
  const MethodStats* truth = Find(groups.begin()->second, "true");
  const MethodStats* df = Find(groups.begin()->second, "df");
  if (!truth || !df) return "";
  const Stat avg = PairedDifference(*truth, *df, &MethodStats::J_avg),
             train = PairedDifference(*truth, *df, &MethodStats::J_train);
  (*json) = {{"J_avg", StatJson(avg)},
             {"J_avg_stderror", avg.stderror()},
             {"J_train", StatJson(train)},
             {"J_train_stderror", train.stderror()}};
  return Cat("Room above DF (True − DF, paired): J(avg) ", Fixed(avg.mean(), 3), " ± ",
             Fixed(avg.stderror(), 3), ", J(w_train) ", Fixed(train.mean(), 3), " ± ",
             Fixed(train.stderror(), 3), " (s.e.).\n\n");
}

}  // namespace

int Reproduce(const ReproduceOptions& o) {
  o.Validate();
  const auto start = std::chrono::steady_clock::now();
  CreateFolders(o.docs_dir + "/figures", "--docs");
  const bool all = o.what == "all";
  const std::string seeds_flag = Cat(" --seeds ", o.seeds);
  std::ostringstream md;
  nlohmann::json json;
  std::vector<std::string> verdicts;
  auto add = [&](const std::string& id, TableOutput t) {
    md << t.markdown;
    json["tables"][id] = t.json;
    verdicts.insert(verdicts.end(), t.verdicts.begin(), t.verdicts.end());
  };
  const std::vector<Method> kAll{Method::kDf, Method::kMle, Method::kRdf, Method::kTrue};
  std::vector<nlohmann::json> toy_rows;
  if (all || o.what == "table2" || o.what == "figures") {
    toy_rows = RunCached({"table2-toy", Definition("toy", kAll, {0, 1, 10}, "1", {"uniform:0.5:1"},
                                                   {"uniform:0.75:1"}, o.seeds)},
                         o);
  }
  if (all || o.what == "table2") {
    md << "## Table 2: synthetic toy\n\n";
    add("table2",
        WriteSetting("table2", "Toy, w_train = 1 (RDF trained on [0.5, 1], λ from {0, 1, 10})", toy_rows,
                     "build/rdfl reproduce table2" + seeds_flag, o, "fig4_returns_vs_w_toy"));
  }
  if (all || o.what == "table1") {
    md << "## Table 1: cancer\n\n";
    for (const auto& [w, pw] : std::vector<std::pair<std::string, std::string>>{{"0.25", "uniform:0:0.5"},
                                                                                {"0.75", "uniform:0.5:1"}}) {
      const auto rows =
          RunCached({"table1-cancer-" + w, Definition("cancer", kAll, {1}, w, {pw}, {}, o.seeds)}, o);
      add("table1_" + w,
          WriteSetting("table1", "Cancer, w_train = " + w, rows, "build/rdfl reproduce table1" + seeds_flag,
                       o, "fig4_returns_vs_w_cancer_" + w));
    }
    for (const LqrTableSetting& s : LqrTable1Settings()) {  // the soft-LQR rows (lqr_rows.h)
      const auto rows = RunCached({"table1-" + s.domain + "-" + s.w_train,
                                   Definition(s.domain, s.methods, {1}, s.w_train, {s.pw}, {}, o.seeds)},
                                  o);
      add("table1_" + s.domain + "_" + s.w_train,
          WriteSetting("table1", "Cancer planned by soft LQR (" + s.domain + "), w_train = " + s.w_train,
                       rows, "build/rdfl reproduce table1" + seeds_flag, o,
                       "fig4_returns_vs_w_" + s.domain + "_" + s.w_train));
    }
  }
  if ((all || o.what == "table3") && DomainRegistry::Global().Contains("mountain-car")) {
    md << "## Table 3: mountain car\n\n";
    const auto rows = RunCached({"table3-mountain-car", Definition("mountain-car", kAll, {1}, "0.95",
                                                                   {"uniform:0.75:1"}, {}, o.seeds)},
                                o);
    add("table3",
        WriteSetting("table3", "Mountain car, w_train = 0.95", rows,
                     "build/rdfl reproduce table3" + seeds_flag, o, "fig4_returns_vs_w_mountain_car"));
  }
  if ((all || o.what == "table4") && DomainRegistry::Global().Contains("point-mass")) {
    // The nonlinear continuous-control domain planned by soft LQR (docs/domains/point-mass.md).
    // True is left out: the truth is a simulator, with no linear model to plan with.
    md << "## Table 4: point mass, planned by soft LQR\n\n";
    const auto rows =
        RunCached({"table4-point-mass", Definition("point-mass", {Method::kDf, Method::kMle, Method::kRdf},
                                                   {1}, "0.75", {"uniform:0:1"}, {}, o.seeds)},
                  o);
    add("table4",
        WriteSetting("table4", "Point mass, w_train = 0.75 (towards target A)", rows,
                     "build/rdfl reproduce table4" + seeds_flag, o, "fig4_returns_vs_w_point_mass"));
  }
  if ((all || o.what == "table3-classes") && DomainRegistry::Global().Contains("mountain-car")) {
    // Model classes that cannot represent the physics (docs/domains/mountain-car.md,
    // "Misspecified model classes"), each with the domain's defaults for that class.
    md << "## Table 3 with misspecified model classes: mountain car\n\n";
    struct ModelClassRun {
      std::string id, title;
      std::vector<std::string> options;
    };
    for (const auto& c : std::vector<ModelClassRun>{
             {"physics", "linearised physics, 3 parameters (model=physics)", {"model=physics"}},
             {"coarse", "7 × 7 tabular, 1215 logits (model_nodes=7)", {"model_nodes=7"}},
             {"tied", "15 × 15, 9 tied logits (model=tied)", {"model=tied"}}}) {
      const auto rows = RunCached(
          {"table3-mc-" + c.id,
           Definition("mountain-car", kAll, {1}, "0.95", {"uniform:0.75:1"}, {}, o.seeds, 0, c.options)},
          o);
      TableOutput t = WriteSetting("table3-" + c.id, "Mountain car, w_train = 0.95, " + c.title, rows,
                                   "build/rdfl reproduce table3-classes" + seeds_flag, o,
                                   "fig4_returns_vs_w_mountain_car_" + c.id);
      t.markdown += RoomAboveDf(rows, &t.json["true_minus_df"]);
      add("table3_" + c.id, t);
    }
  }
  if (all || o.what == "figures") {
    md << "## Figures\n\n### Percentile of return (paper Fig 5)\n\n    build/rdfl reproduce figures\n\n"
       << PercentileFigure(toy_rows, o.docs_dir + "/figures");
    nlohmann::json fig3;
    md << NonIdentifiabilityFigure(o.docs_dir + "/figures", &fig3);
    json["figures"]["fig3"] = fig3;
    const auto lambda_rows = RunCached(
        {"fig7-cancer-lambda", Definition("cancer", {Method::kDf, Method::kMle, Method::kRdf},
                                          {0.1, 1, 10, 100}, "0.75", {"uniform:0.5:1"}, {}, o.figure_seeds)},
        o);
    md << LambdaFigures(lambda_rows, o.docs_dir + "/figures");
    const auto pw_rows =
        RunCached({"fig7-cancer-pw", Definition("cancer", {Method::kDf, Method::kRdf}, {1}, "0.75",
                                                {"uniform:0.5:1", "uniform:0.75:1", "uniform:0.5:0.75",
                                                 "beta:2:2:0.5:1", "uniform:0.5:0.7+uniform:0.8:1"},
                                                {}, o.figure_seeds)},
                  o);
    md << "### P(w) variants (paper Fig 7 bottom; λ = 1)\n\n    build/rdfl reproduce figures\n\n"
       << VariantFigure(pw_rows, o.docs_dir + "/figures", "fig7_pw_variants_cancer",
                        "Cancer (w_train 0.75): RDF and DF for several P(w), λ = 1", "P(w)", false);
    std::vector<nlohmann::json> point_rows;
    for (int points : {2, 4, 6, 11}) {
      const auto rows = RunCached(
          {Cat("fig11-cancer-points-", points), Definition("cancer", {Method::kDf, Method::kRdf}, {1}, "0.75",
                                                           {"uniform:0.5:1"}, {}, o.figure_seeds, points)},
          o);
      point_rows.insert(point_rows.end(), rows.begin(), rows.end());
    }
    md << "### Number of quadrature points (paper Fig 11; λ = 1)\n\n    build/rdfl reproduce figures\n\n"
       << VariantFigure(point_rows, o.docs_dir + "/figures", "fig11_points_cancer",
                        "Cancer (w_train 0.75, uniform:0.5:1): J(avg) vs |W|, λ = 1", "points in W", true);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream head;
  const std::time_t now = std::time(nullptr);
  head << "# Results\n\nGenerated by `build/rdfl reproduce " << o.what << " --seeds " << o.seeds
       << " --figure-seeds " << o.figure_seeds << " --jobs " << o.jobs << "` at commit " << GitCommit()
       << " on " << std::put_time(std::gmtime(&now), "%Y-%m-%d") << " in " << Fixed(seconds / 60.0)
       << " minutes"
       << " (sweeps cached and resumable under " << o.cache_dir
       << "). Every number below is what that command measured; "
       << "the paper's numbers (Sharma et al. 2023) are beside ours for comparison only. Returns are those "
          "of the "
       << "deployed greedy policy in each domain's true environment; per-domain choices are in "
          "docs/domains/, and "
       << "why our numbers differ from the paper's is in docs/reproducing.md (\"Differences from the "
          "paper\"). "
       << "A seed varies the domain instance (cancer: the patient), the MLE samples and the optimiser's "
          "starting points "
       << "(restart 0: the default θ jittered by ±5% of the box, docs/reproducing.md); "
       << "RDF − DF is paired by seed.\n\n";
  if (!verdicts.empty()) {
    head << "## Summary of the paper's pattern\n\n";
    for (const auto& v : verdicts) head << "- " << v << "\n";
    head << "\nDefinitions (docs/reproducing.md, \"Verdicts\"); differences are paired by seed over the "
         << o.seeds
         << " seeds, s.e. = std / √seeds of the paired difference. *DF best or tied on J(w_train)*: for each "
            "other "
         << "learned model X ∈ {RDF, MLE}, mean(X − DF) on J(w_train) ≤ 2 s.e. of that difference. *RDF best "
            "J(avg)*: "
         << "RDF's mean J(avg) ≥ DF's and MLE's. *RDF − DF > 2 s.e.*: mean(RDF − DF) on J(avg) > 2 s.e. "
            "*RDF's "
         << "J(w_train) within δ*: mean(DF − RDF) on J(w_train) ≤ δ = " << Fixed(100.0 * kDeltaFraction, 0)
         << "% of |DF's mean J(w_train)| in that setting.\n\n";
  }
  json["generated"] = {{"command", Cat("build/rdfl reproduce ", o.what)},
                       {"seeds", o.seeds},
                       {"figure_seeds", o.figure_seeds},
                       {"git_commit", GitCommit()},
                       {"seconds", seconds}};
  const std::string results_md =
      o.docs_dir + (o.what == "all" ? "/results.md" : "/results-" + o.what + ".md");
  const std::string results_json =
      o.docs_dir + (o.what == "all" ? "/results.json" : "/results-" + o.what + ".json");
  WriteFileAtomic(results_md, head.str() + md.str());
  WriteFileAtomic(results_json, json.dump(2) + "\n");
  std::cerr << "reproduce: wrote " << results_md << ", " << results_json << " and figures in "
            << Fixed(seconds / 60.0) << " minutes\n";
  return 0;
}

}  // namespace rdfl
