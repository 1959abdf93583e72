#include "experiments/reproduce/reproduce.h"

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
#include "experiments/io/file_output.h"
#include "experiments/method/result_json.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/gnuplot.h"
#include "experiments/reproduce/evidence_map.h"
#include "experiments/reproduce/figures.h"
#include "experiments/reproduce/paper_numbers.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/run_sweep.h"

namespace rdfl {

void ReproduceOptions::Validate() const {
  static const char* kWhat[] = {"table1", "table2",  "table3", "table3-classes",
                                "table4", "figures", "map",    "all"};
  bool ok = false;
  for (const char* w : kWhat) ok = ok || what == w;
  if (!ok)
    throw InputError(Cat("--what: unknown target '", what,
                         "' (accepted: table1, table2, table3, table3-classes, table4, figures, map, all)"));
  if (seeds < 2) throw InputError(Cat("--seeds: must be >= 2 for standard deviations (got ", seeds, ")"));
  if (figure_seeds < 1) throw InputError(Cat("--figure-seeds: must be >= 1 (got ", figure_seeds, ")"));
  if (jobs < 1) throw InputError(Cat("--jobs: must be >= 1 (got ", jobs, ")"));
  for (std::size_t i = 0; i < only.size(); ++i) {
    if (only[i].empty()) throw InputError("--only: empty setting id (give ids such as table1_0.25,table2)");
    for (std::size_t j = 0; j < i; ++j)
      if (only[i] == only[j]) throw InputError(Cat("--only: '", only[i], "' is given twice"));
  }
  thresholds.Validate();
}

std::vector<nlohmann::json> RowsInCellOrder(std::vector<nlohmann::json> rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("index").get<long long>() < b.at("index").get<long long>();
  });
  return rows;
}

namespace {

std::string Fixed(double x, int digits = 1) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << x;
  return o.str();
}

std::string MeanStd(const Stat& s) { return Fixed(s.mean()) + " ± " + Fixed(s.stddev()); }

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
TableOutput WriteSetting(const TableSetting& setting, const std::vector<nlohmann::json>& rows,
                         const std::string& command, const ReproduceOptions& o) {
  const std::string &table = setting.table, &title = setting.title, &figure = setting.figure,
                    &id = setting.id;
  const VerdictThresholds& thresholds = o.thresholds;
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
     << " seeds, mean ± std over seeds. Replication: " << ReplicationText(setting.replication) << ".";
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
    const SettingVerdicts v = JudgeSetting(*rdf, *df, mle, thresholds);
    const Stat &d_avg = v.rdf_minus_df_avg, &d_train = v.rdf_minus_df_train,
               &d_train_mle = v.mle_minus_df_train;
    const double rdf_loss = -d_train.mean();
    const std::string floor = Fixed(100.0 * thresholds.min_effect_fraction, 0) + " %";
    md << "\nPaired over seeds: RDF − DF on J(avg) = " << Fixed(d_avg.mean(), 3) << " ± "
       << Fixed(d_avg.stderror(), 3) << " (s.e.); on J(w_train) = " << Fixed(d_train.mean(), 3) << " ± "
       << Fixed(d_train.stderror(), 3);
    if (mle)
      md << "; MLE − DF on J(w_train) = " << Fixed(d_train_mle.mean(), 3) << " ± "
         << Fixed(d_train_mle.stderror(), 3);
    md << ". Pattern: DF best or tied on J(w_train) among DF/MLE/RDF (no X − DF above 2 s.e. and "
       << Fixed(v.min_effect_train, 3) << " = " << floor
       << " of |DF's J(w_train)|): " << YesNo(v.df_best_train)
       << "; RDF best J(avg): " << YesNo(v.rdf_best_avg) << "; RDF − DF > 2 s.e. and ≥ "
       << Fixed(v.min_effect_avg, 3) << " (" << floor << " of |DF's J(avg)|): " << YesNo(v.rdf_above_df)
       << "; RDF's J(w_train) within δ = " << Fixed(v.delta, 2) << " ("
       << Fixed(100.0 * thresholds.delta_fraction, 0) << "% of |DF's J(w_train)|) of DF's, loss "
       << Fixed(rdf_loss, 3) << ": " << YesNo(v.rdf_within_delta) << ".\n";
    out.json["rdf_minus_df"] = {{"J_avg", StatJson(d_avg)},
                                {"J_avg_stderror", d_avg.stderror()},
                                {"J_train", StatJson(d_train)},
                                {"J_train_stderror", d_train.stderror()},
                                {"significant", v.rdf_above_df},
                                {"min_effect_J_avg", v.min_effect_avg},
                                {"min_effect_J_train", v.min_effect_train},
                                {"df_best_train", v.df_best_train},
                                {"rdf_best_avg", v.rdf_best_avg},
                                {"delta", v.delta},
                                {"rdf_within_delta", v.rdf_within_delta}};
    if (mle)
      out.json["mle_minus_df"] = {{"J_train", StatJson(d_train_mle)},
                                  {"J_train_stderror", d_train_mle.stderror()}};
    const auto yn = [](bool x) { return x ? "yes" : "no"; };
    out.verdicts.push_back(Cat(id, " w_train ", key.w_train, ": DF best or tied J(w_train) ",
                               yn(v.df_best_train), ", RDF best J(avg) ", yn(v.rdf_best_avg),
                               ", RDF-DF > 2 s.e. and >= ", Fixed(v.min_effect_avg, 3), " ",
                               yn(v.rdf_above_df), ", RDF J(w_train) within delta = ", Fixed(v.delta, 2), " ",
                               yn(v.rdf_within_delta)));
  }
  std::vector<const MethodStats*> shown;  // every method, RDF at the table's λ
  for (const auto& m : methods)
    if (m.method != "rdf" || &m == rdf) shown.push_back(&m);
  md << ReturnsFigure(shown, key, title, command, o.docs_dir + "/figures", figure);
  out.json["w_train"] = key.w_train;
  out.json["pw"] = key.pw;
  out.json["methods"] = methods_json;
  out.json["command"] = command;
  out.json["replication"] = ReplicationText(setting.replication);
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

int Reproduce(const ReproduceOptions& o) { return Reproduce(o, PaperTableSettings(o.seeds)); }

namespace {

// The settings --only names (all without --only); an unknown id is an InputError listing the ids.
std::vector<TableSetting> Selected(const std::vector<TableSetting>& settings,
                                   const std::vector<std::string>& only) {
  if (only.empty()) return settings;
  std::string ids;
  for (const auto& s : settings) ids += (ids.empty() ? "" : ", ") + s.id;
  std::vector<TableSetting> out;
  for (const auto& id : only) {
    const auto it =
        std::find_if(settings.begin(), settings.end(), [&](const TableSetting& s) { return s.id == id; });
    if (it == settings.end())
      throw InputError(Cat("--only: unknown table setting '", id, "' (accepted: ", ids, ")"));
    out.push_back(*it);
  }
  return out;
}

}  // namespace

void CheckOnlyIds(const ReproduceOptions& o) { Selected(PaperTableSettings(o.seeds), o.only); }

int Reproduce(const ReproduceOptions& o, const std::vector<TableSetting>& all_settings) {
  o.Validate();
  const std::vector<TableSetting> settings = Selected(all_settings, o.only);
  const auto start = std::chrono::steady_clock::now();
  CreateFolders(o.docs_dir + "/figures", "--docs");
  const bool all = o.what == "all", map = all || o.what == "map";
  const std::string seeds_flag = Cat(" --seeds ", o.seeds);
  std::string only_flag;
  for (const auto& id : o.only) only_flag += (only_flag.empty() ? " --only " : ",") + id;
  std::ostringstream md;
  nlohmann::json json;
  std::vector<std::string> verdicts;
  auto add = [&](const std::string& id, TableOutput t) {
    md << t.markdown;
    json["tables"][id] = t.json;
    verdicts.insert(verdicts.end(), t.verdicts.begin(), t.verdicts.end());
  };
  // Each setting's sweep runs once, for its table, for the map or (the toy) for the
  // figures: one cache folder whoever asks, so the map's numbers are the tables'.
  std::vector<nlohmann::json> toy_rows;
  std::vector<SettingRows> ran;
  std::string section;
  for (const TableSetting& s : settings) {
    const bool table = !s.map_only && (all || o.what == s.target);
    const bool for_figures = o.what == "figures" && s.id == "table2";
    if (!table && !map && !for_figures) continue;
    SettingRows r{&s, RunCached(s.experiment, o), {}};
    if (map && s.second_seed_set) r.second_rows = RunCached(SecondSeedSet(s.experiment), o);
    if (s.id == "table2") toy_rows = r.rows;
    if (table) {
      if (s.section != section) md << s.section << "\n\n";
      section = s.section;
      TableOutput t = WriteSetting(s, r.rows, "build/rdfl reproduce " + s.target + seeds_flag, o);
      if (s.room_above_df) t.markdown += RoomAboveDf(r.rows, &t.json["true_minus_df"]);
      add(s.id, t);
    }
    ran.push_back(std::move(r));
  }
  if (map) {
    const std::string command = "build/rdfl reproduce map" + only_flag + seeds_flag;
    md << SeedSetsMarkdown(ran, o.thresholds, command, &json["seed_sets"]);
    md << EvidenceMapMarkdown(ran, o.thresholds, command, &json["evidence_map"]);
  }
  if (all || o.what == "figures") {
    if (toy_rows.empty()) throw InputError("--only: the figures need the toy's sweep; add table2");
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
  head << "# Results\n\nGenerated by `build/rdfl reproduce " << o.what << only_flag << " --seeds " << o.seeds
       << " --figure-seeds " << o.figure_seeds << " --jobs " << o.jobs << "` at commit " << GitCommit()
       << " on " << std::put_time(std::gmtime(&now), "%Y-%m-%d") << " in " << Fixed(seconds / 60.0)
       << " minutes"
       << " (sweeps cached and resumable under " << o.cache_dir
       << "). Every number below is what that command measured; "
       << "the paper's numbers (Sharma et al. 2023) are beside ours for comparison only. Returns are those "
          "of the "
       << "deployed greedy policy in each domain's true environment (for the soft-LQR rows, the mean "
          "action) in every table (Tables 1-4, the misspecified model classes, the disjoint seed sets) and "
          "figure: the paper reports the greedy policy, and it is what a deployed controller does. Training "
          "maximises the soft policy's return (softmax(Q/τ), the smooth objective the gradient "
          "differentiates), so \"Where RDF helps\" gives both, one row per deployed policy, from the same "
          "cells (docs/reproducing.md, \"Soft or greedy\"). Per-domain choices are in "
          "docs/domains/, and "
       << "why our numbers differ from the paper's is in docs/reproducing.md (\"Differences from the "
          "paper\"). "
       << "A seed varies the MLE samples and the optimiser's starting points "
       << "(restart 0: the default θ jittered by ±5% of the box, docs/reproducing.md), and where the "
          "domain draws them, the true dynamics (cancer: the patient; the benchmark domains: the problem "
          "instance); every table and map row says which (\"Replication\", docs/reproducing.md), since "
          "that is what its s.e. measures. RDF − DF is paired by seed.\n\n";
  if (!verdicts.empty()) {
    head << "## Summary of the paper's pattern\n\n";
    for (const auto& v : verdicts) head << "- " << v << "\n";
    head
        << "\nDefinitions (docs/reproducing.md, \"Verdicts\"); differences are paired by seed over the "
        << o.seeds
        << " seeds, s.e. = std / √seeds of the paired difference. *DF best or tied on J(w_train)*: for each "
           "other "
        << "learned model X ∈ {RDF, MLE}, no clear gain of X − DF on J(w_train). *RDF best "
           "J(avg)*: "
        << "RDF's mean J(avg) ≥ DF's and MLE's. *RDF − DF > 2 s.e.*: mean(RDF − DF) on J(avg) > 2 s.e. "
           "*RDF's "
        << "J(w_train) within δ*: mean(DF − RDF) on J(w_train) ≤ δ = "
        << Fixed(100.0 * o.thresholds.delta_fraction, 0)
        << "% of |DF's mean J(w_train)| in that setting. Every \"above 2 s.e.\" also needs the mean to be at "
           "least "
        << Fixed(100.0 * o.thresholds.min_effect_fraction, 0)
        << " % of |DF's mean| on that return (the practical floor).\n\n";
  }
  json["generated"] = {{"command", Cat("build/rdfl reproduce ", o.what, only_flag)},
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
