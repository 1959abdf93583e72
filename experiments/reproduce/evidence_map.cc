#include "experiments/reproduce/evidence_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/error.h"

namespace rdfl {

namespace {

struct VerdictName {
  const char* key;    // in the JSON
  const char* label;  // in the Markdown
};
const VerdictName kVerdicts[] = {{"df_best_train", "DF best or tied J(w_train)"},
                                 {"rdf_best_avg", "RDF best J(avg)"},
                                 {"rdf_above_df", "RDF − DF clear gain"},
                                 {"rdf_within_delta", "RDF within δ"}};

std::string Fixed(double x, int digits = 3) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << x;
  return o.str();
}

nlohmann::json Difference(const Stat& d) {
  return {{"mean", d.mean()}, {"stderror", d.stderror()}, {"values", d.values}};
}

// Three decimals, or two significant digits below 0.01 (point mass's differences are
// ~1e-4: "0.000 ± 0.000" would hide what the practical floor decided on).
std::string Short(double x) {
  if (x == 0.0 || std::abs(x) >= 0.01) return Fixed(x);
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", x);
  return text;
}

std::string MeanSe(const nlohmann::json& d) {
  return Short(d.at("mean").get<double>()) + " ± " + Short(d.at("stderror").get<double>());
}

std::string Mark(const nlohmann::json& verdicts, const char* key) {
  return verdicts.at(key).get<bool>() ? "yes" : "no";
}

// The rows with J_train and J_avg of the `deployment` policy (deployed.greedy / .soft);
// false if a row does not carry it. Regions are dropped: they hold the headline policy only;
// so is the regret of another policy than the headline (the rows' shared.policy).
bool RowsDeployedAs(const std::vector<nlohmann::json>& rows, const std::string& deployment,
                    std::vector<nlohmann::json>* out) {
  out->clear();
  for (const auto& r : rows) {
    if (!r.contains("deployed") || !r.at("deployed").contains(deployment)) return false;
    nlohmann::json x = r;
    x["J_train"] = r.at("deployed").at(deployment).at("J_train");
    x["J_avg"] = r.at("deployed").at(deployment).at("J_avg");
    x.erase("regions");
    const std::string headline = r.contains("shared") && r.at("shared").contains("policy")
                                     ? r.at("shared").at("policy").get<std::string>()
                                     : "greedy";
    if (headline != deployment) x.erase("regret");
    out->push_back(std::move(x));
  }
  return !out->empty();
}

// "0…9": the seed indices of a set, as a range when they are one.
std::string SeedRange(const std::vector<int>& seeds) {
  if (seeds.empty()) return "none";
  const auto [lo, hi] = std::minmax_element(seeds.begin(), seeds.end());
  if (static_cast<int>(seeds.size()) == *hi - *lo + 1) return Cat(*lo, "…", *hi);
  std::string text;
  for (int s : seeds) text += (text.empty() ? "" : ",") + std::to_string(s);
  return text;
}

std::string VerdictCells(const nlohmann::json& v) {
  std::string cells;
  for (const auto& n : kVerdicts) cells += " " + Mark(v.at("verdicts"), n.key) + " |";
  return cells;
}

}  // namespace

nlohmann::json VerdictJson(const std::vector<nlohmann::json>& rows, const VerdictThresholds& t,
                           const std::string& where, const double* lambda) {
  const auto groups = Aggregate(rows);
  if (groups.size() != 1) throw NumericalError(Cat(where, ": expected one group, got ", groups.size()));
  const auto& methods = groups.begin()->second;
  const MethodStats* rdf = BestRdf(methods);
  if (lambda) {
    rdf = nullptr;
    for (const auto& m : methods)
      if (m.method == "rdf" && m.lambda == *lambda) rdf = &m;
  }
  const MethodStats* df = Find(methods, "df");
  if (!rdf || !df) throw NumericalError(Cat(where, ": the rows hold no DF or no RDF (at the table's λ)"));
  const MethodStats* mle = Find(methods, "mle");
  const MethodStats* truth = Find(methods, "true");
  const SettingVerdicts v = JudgeSetting(*rdf, *df, mle, t);
  nlohmann::json j;
  j["lambda"] = rdf->lambda;
  j["seeds"] = SeedRange(df->seed_index);
  j["seed_count"] = df->seed_index.size();
  j["rdf_minus_df"] = {{"J_avg", Difference(v.rdf_minus_df_avg)},
                       {"J_train", Difference(v.rdf_minus_df_train)}};
  if (mle) j["mle_minus_df"] = {{"J_train", Difference(v.mle_minus_df_train)}};
  if (truth)
    j["true_minus_df"] = {{"J_avg", Difference(PairedDifference(*truth, *df, &MethodStats::J_avg))},
                          {"J_train", Difference(PairedDifference(*truth, *df, &MethodStats::J_train))}};
  // Regret against the exact CCS (tabular rows that carry it): a tie where both methods
  // capture 99 % reads differently from one where both capture 10 %.
  if (!df->regret.values.empty() && !rdf->regret.values.empty()) {
    j["rdf_minus_df"]["regret"] = Difference(PairedDifference(*rdf, *df, &MethodStats::regret));
    j["rdf_minus_df"]["worst_regret"] = Difference(PairedDifference(*rdf, *df, &MethodStats::worst_regret));
    if (!df->captured.values.empty() && !rdf->captured.values.empty())
      j["captured"] = {{"df", df->captured.mean()}, {"rdf", rdf->captured.mean()}};
  }
  j["df"] = {{"J_avg", df->J_avg.mean()}, {"J_train", df->J_train.mean()}};
  j["min_effect"] = {{"J_avg", v.min_effect_avg}, {"J_train", v.min_effect_train}};
  j["delta"] = v.delta;
  // Above 2 s.e. but below the practical floor: said, so that such a row is not read as a tie
  // of noise alone nor as a gain.
  j["above_2se_below_floor"] =
      v.rdf_minus_df_avg.mean() > 2.0 * v.rdf_minus_df_avg.stderror() && !v.rdf_above_df;
  j["verdicts"] = {{"df_best_train", v.df_best_train},
                   {"rdf_best_avg", v.rdf_best_avg},
                   {"rdf_above_df", v.rdf_above_df},
                   {"rdf_within_delta", v.rdf_within_delta}};
  return j;
}

bool EvidenceRow(const SettingRows& s, const std::string& deployment, const VerdictThresholds& t,
                 nlohmann::json* json) {
  const TableSetting& setting = *s.setting;
  // RDF at the table's λ: the best mean J(avg) of the headline rows, as the table keeps it.
  const double lambda = VerdictJson(s.rows, t, setting.id).at("lambda").get<double>();
  std::vector<nlohmann::json> rows;
  if (!RowsDeployedAs(s.rows, deployment, &rows)) return false;
  *json = VerdictJson(rows, t, Cat(setting.id, " (", deployment, ")"), &lambda);
  (*json)["table"] = setting.id;
  (*json)["target"] = setting.target;
  (*json)["domain"] = setting.domain;
  (*json)["model_class"] = setting.model_class;
  (*json)["deployment"] = deployment;
  (*json)["cache"] = setting.experiment.name;
  (*json)["replication"] = ReplicationText(setting.replication);
  return true;
}

std::string EvidenceMapMarkdown(const std::vector<SettingRows>& settings, const VerdictThresholds& t,
                                const std::string& command, nlohmann::json* json) {
  *json = nlohmann::json::array();
  for (const auto& s : settings)
    for (const char* deployment : {"greedy", "soft"}) {
      nlohmann::json row;
      if (EvidenceRow(s, deployment, t, &row)) json->push_back(row);
    }
  std::ostringstream md;
  md << "## Where RDF helps\n\n    " << command << "\n\n"
     << "One row per domain (setting), model class and deployed policy, from the rows of the tables' sweeps "
        "(the same cache folders; greedy is what the tables print, soft reads the same cells' soft-policy "
        "returns). RDF is at the λ its table kept. Differences are paired by seed, mean ± s.e.; the s.e. "
        "measures what the seeds replicate (column replication: the problem instance, the patient, or "
        "only the optimiser's starts and the MLE's samples; docs/reproducing.md, \"Replication\"). "
        "True − DF is the room above DF, where a True row exists. E[regret] is against V*(w), the exact CCS "
        "of the "
        "true MDP (negative: RDF nearer V*), and captured = 1 − E[regret] / E[V* − J_uniform-random], "
        "both for the headline (greedy) policy on tabular domains whose rows carry them (docs/cli.md, "
        "\"Regret\"; — otherwise). A gain is *clear* when its mean is above 2 s.e. "
        "and at least "
     << Fixed(100.0 * t.min_effect_fraction, 0)
     << " % of |DF's mean| on that return (docs/reproducing.md, \"Verdicts\").\n\n"
     << "| domain | model class | deployed | seeds | replication | RDF − DF J(avg) | RDF − DF J(w_train) | "
        "True − DF "
        "J(avg) | RDF − DF E[regret] | captured DF / RDF "
        "|";
  for (const auto& n : kVerdicts) md << " " << n.label << " |";
  md << "\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> helps, below_floor, none;
  for (const auto& r : *json) {
    const std::string name =
        Cat(r.at("domain").get<std::string>(), ", ", r.at("model_class").get<std::string>(), ", ",
            r.at("deployment").get<std::string>());
    md << "| " << r.at("domain").get<std::string>() << " | " << r.at("model_class").get<std::string>()
       << " | " << r.at("deployment").get<std::string>() << " | " << r.at("seed_count").get<int>() << " | "
       << r.at("replication").get<std::string>() << " | " << MeanSe(r.at("rdf_minus_df").at("J_avg")) << " | "
       << MeanSe(r.at("rdf_minus_df").at("J_train")) << " | "
       << (r.contains("true_minus_df") ? MeanSe(r.at("true_minus_df").at("J_avg")) : "—") << " | "
       << (r.at("rdf_minus_df").contains("regret") ? MeanSe(r.at("rdf_minus_df").at("regret")) : "—") << " | "
       << (r.contains("captured") ? Cat(Fixed(100.0 * r.at("captured").at("df").get<double>(), 1), " % / ",
                                        Fixed(100.0 * r.at("captured").at("rdf").get<double>(), 1), " %")
                                  : "—")
       << " |" << VerdictCells(r) << "\n";
    if (r.at("verdicts").at("rdf_above_df").get<bool>())
      helps.push_back(name);
    else if (r.at("above_2se_below_floor").get<bool>())
      below_floor.push_back(Cat(name, " (",
                                Fixed(r.at("rdf_minus_df").at("J_avg").at("mean").get<double>(), 4), " < ",
                                Fixed(r.at("min_effect").at("J_avg").get<double>(), 4), ")"));
    else
      none.push_back(name);
  }
  const auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (const auto& n : names) text += (text.empty() ? "" : "; ") + n;
    return names.empty() ? std::string("none") : text;
  };
  md << "\nRDF − DF on J(avg) is a clear gain in: " << list(helps)
     << ".\n\nAbove 2 s.e. but below the practical floor (mean < floor): " << list(below_floor)
     << ".\n\nNo gain above 2 s.e.: " << list(none) << ".\n\n";
  return md.str();
}

std::string SeedSetsMarkdown(const std::vector<SettingRows>& settings, const VerdictThresholds& t,
                             const std::string& command, nlohmann::json* json) {
  *json = nlohmann::json::object();
  if (std::none_of(settings.begin(), settings.end(),
                   [](const SettingRows& s) { return !s.second_rows.empty(); }))
    return "";  // --only left out every setting with a second set
  std::ostringstream md;
  md << "## Disjoint seed sets\n\n    " << command << "\n\n"
     << "Each cancer setting of Table 1 on two disjoint sets of seeds (seed indices of the same root "
        "seed, so the pooled set is a table of twice the seeds) and on both pooled; the first set is "
        "the table's. Paired RDF − DF, mean ± s.e.; verdicts as in the tables.\n\n";
  for (const auto& s : settings) {
    if (s.second_rows.empty()) continue;
    const TableSetting& setting = *s.setting;
    std::vector<nlohmann::json> pooled = s.rows;
    pooled.insert(pooled.end(), s.second_rows.begin(), s.second_rows.end());
    const nlohmann::json first = VerdictJson(s.rows, t, setting.id),
                         second = VerdictJson(s.second_rows, t, setting.id + " (second seed set)"),
                         both = VerdictJson(pooled, t, setting.id + " (pooled seed sets)");
    md << "### " << setting.title << "\n\nReplication: " << ReplicationText(setting.replication)
       << ".\n\n| seeds | RDF − DF J(avg) | RDF − DF J(w_train) |";
    for (const auto& n : kVerdicts) md << " " << n.label << " |";
    md << "\n|---|---|---|---|---|---|---|\n";
    using Line = std::pair<const nlohmann::json*, const char*>;
    for (const auto& [v, what] :
         {Line{&first, " (the table's)"}, Line{&second, ""}, Line{&both, " (pooled)"}})
      md << "| " << v->at("seeds").get<std::string>() << what << " | "
         << MeanSe(v->at("rdf_minus_df").at("J_avg")) << " | " << MeanSe(v->at("rdf_minus_df").at("J_train"))
         << " |" << VerdictCells(*v) << "\n";
    std::vector<std::string> disagree;
    for (const auto& n : kVerdicts)
      if (first.at("verdicts").at(n.key) != second.at("verdicts").at(n.key)) disagree.push_back(n.key);
    std::string line;
    for (const auto& n : kVerdicts)
      if (std::find(disagree.begin(), disagree.end(), n.key) != disagree.end())
        line += Cat(line.empty() ? "" : "; ", n.label, ": ", Mark(first.at("verdicts"), n.key), " on ",
                    first.at("seeds").get<std::string>(), ", ", Mark(second.at("verdicts"), n.key), " on ",
                    second.at("seeds").get<std::string>());
    md << "\n"
       << (disagree.empty() ? std::string("The two sets agree on every verdict.")
                            : "The two sets disagree on " + line + ".")
       << " Pooled (" << both.at("seed_count").get<int>() << " seeds): RDF − DF clear gain **"
       << Mark(both.at("verdicts"), "rdf_above_df") << "**.\n\n";
    (*json)[setting.id] = {{"first", first},
                           {"second", second},
                           {"pooled", both},
                           {"disagree", disagree},
                           {"replication", ReplicationText(setting.replication)}};
  }
  return md.str();
}

}  // namespace rdfl
