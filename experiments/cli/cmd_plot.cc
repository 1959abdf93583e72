// rdfl plot DIR: figures of a sweep folder (J over the test preferences per method, J(avg)
// vs λ, δ vs λ, EUM and hypervolume) and DIR/plots/metrics.md.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/commands.h"
#include "experiments/io/file_output.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/figure_index.h"
#include "experiments/report/gnuplot.h"
#include "experiments/report/lambda_selection.h"
#include "experiments/report/metrics_table.h"
#include "experiments/report/returns_figure.h"
#include "experiments/report/simplex_plot.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_completeness.h"

namespace rdfl::cli {

namespace {

// Why no λ of the sweep qualified, and what would help, from the shape of δ(λ). As λ
// grows RDF tends to DF (δ → 0), so larger λ always help in the end; what the sweep
// shows is whether its λ reach that regime. δ(λ) "does not move" when its range over
// the sweep is within twice its largest standard error (or 1e-9 relative, for one seed).
// Then the λ at which DF's θ would score higher in RDF's objective, by the deployed
// returns, is about ΔJ(avg)/δ: the sweep's λ are too small if they stay below it.
std::string Short(double x) {  // 3 significant digits, for advice (the numbers are printed in full above)
  std::ostringstream out;
  out.precision(3);
  out << x;
  return out.str();
}

const MethodStats& DfStats(const std::vector<MethodStats>& group) {
  for (const auto& m : group)
    if (m.method == "df") return m;
  throw InputError("select-lambda: a group without df cells");  // DeltaCurve is empty then
}

const MethodStats& RdfAt(const std::vector<MethodStats>& group, double lambda) {
  for (const auto& m : group)
    if (m.method == "rdf" && m.lambda == lambda) return m;
  throw InputError(Cat("select-lambda: no rdf cells at lambda ", lambda));  // DeltaCurve came from them
}

std::string NoLambdaAdvice(const std::vector<DeltaPoint>& curve, double df_J_avg) {
  const DeltaPoint *lo = &curve.front(), *hi = &curve.front();
  double noise = 0.0;
  for (const auto& p : curve) {
    if (p.delta < lo->delta) lo = &p;
    if (p.delta > hi->delta) hi = &p;
    noise = std::max(noise, p.delta_stderror);
  }
  const DeltaPoint &first = curve.front(), &last = curve.back();
  const std::string span = Cat("lambda ", first.lambda, " to ", last.lambda);
  const double range = hi->delta - lo->delta;
  if (curve.size() < 2 || range <= std::max(2.0 * noise, 1e-9 * std::max(1.0, std::abs(hi->delta)))) {
    const std::string low = Cat(lo->delta), high = Cat(hi->delta);
    const std::string flat =
        Cat("delta does not move with lambda (", low, low == high ? "" : " to " + high, " over ", span,
            "): RDF's solution is the same at every lambda of the sweep");
    const double gain = last.J_avg - df_J_avg;
    if (!(gain > 0.0) || !(last.delta > 0.0))
      return flat + "; RDF's J(avg) is not above DF's, so check the training (--iterations, --restarts)";
    return Cat(flat, "; DF's theta scores higher in RDF's objective once lambda exceeds about ",
               "dJ(avg)/delta = ", Short(gain), "/", Short(last.delta), " = ", Short(gain / last.delta),
               ": sweep lambdas up to and beyond that");
  }
  if (lo == &last && last.delta < first.delta)
    return Cat("delta falls from ", first.delta, " to ", last.delta, " over ", span,
               ": sweep larger lambdas");
  return Cat("the smallest delta is ", lo->delta, " at lambda ", lo->lambda,
             " and the larger lambdas of the sweep ", "do not lower it; try lambdas well beyond ",
             last.lambda,
             ", or check the training (--iterations, "
             "--restarts)");
}

// A file-name part from a method label ("rdf λ=1" -> "rdf_lambda1").
std::string FileLabel(const MethodStats& m) {
  return m.method == "rdf" ? Cat("rdf_lambda", m.lambda) : m.method;
}

std::vector<const MethodStats*> Pointers(const std::vector<MethodStats>& methods) {
  std::vector<const MethodStats*> out;
  for (const auto& m : methods) out.push_back(&m);
  return out;
}

// Draws `plot` into OUT/STEM and lists it in the index.
void Render(const Plot& plot, const std::string& out, const std::string& stem, const std::string& what,
            FigureIndex* index) {
  RenderPlot(plot, out + "/" + stem);
  index->Add(stem, what);
}

// Per test preference, the paired (by seed) difference a − b: its mean over seeds, and the
// largest standard error of it at any preference. False unless both have the same test
// preferences and seeds.
bool PairedDifference(const MethodStats& a, const MethodStats& b, std::vector<double>* mean,
                      double* largest_se) {
  if (a.w_points.size() != b.w_points.size() || a.seed_index != b.seed_index || a.J_w.size() != b.J_w.size())
    return false;
  mean->clear();
  *largest_se = 0.0;
  for (std::size_t i = 0; i < a.w_points.size(); ++i) {
    if (a.w_points[i] != b.w_points[i] || a.J_w[i].values.size() != b.J_w[i].values.size()) return false;
    Stat d;
    for (std::size_t s = 0; s < a.J_w[i].values.size(); ++s)
      d.values.push_back(a.J_w[i].values[s] - b.J_w[i].values[s]);
    mean->push_back(d.values.empty() ? a.J_at_w[i] - b.J_at_w[i] : d.mean());
    *largest_se = std::max(*largest_se, d.stderror());
  }
  return true;
}

// K = 3: raw J(w) mostly shows the reward scale (issue 31, class 7), so also the maps that
// answer the questions: RDF − DF for each λ (a colour range symmetric about 0), and each
// method's gap to True (True − method: what the misspecified model costs at each w).
void RenderSimplexDifferences(const std::vector<MethodStats>& methods, const std::string& where,
                              const std::string& out, const std::string& tag, FigureIndex* index) {
  const MethodStats* df = nullptr;
  const MethodStats* truth = nullptr;
  for (const auto& m : methods) {
    if (m.method == "df") df = &m;
    if (m.method == "true") truth = &m;
  }
  const int seeds = SeedCount(Pointers(methods));
  auto subtitle = [&](double se) {
    return seeds > 1 ? Cat("mean over ", seeds, " seeds, paired by seed; largest s.e. at any preference ",
                           Short(se))
                     : std::string("one seed");
  };
  std::vector<double> diff;
  double se = 0.0;
  for (const auto& m : methods) {
    if (m.method != "rdf" || !df || !PairedDifference(m, *df, &diff, &se)) continue;
    double a = 0.0;
    for (double x : diff) a = std::max(a, std::abs(x));
    const std::string stem = "returns_simplex_" + FileLabel(m) + "_minus_df_" + tag;
    RenderSimplex({Cat("RDF λ=", m.lambda, " − DF over the simplex (", where, ")\n", subtitle(se)),
                   m.w_points, diff, -a, a, "J_RDF(w) − J_DF(w)", /*diverging=*/true, m.basis_names},
                  out + "/" + stem);
    index->Add(stem, Cat("ternary map of ", m.label(), " − df at each test preference, paired by seed (",
                         where, ")"));
  }
  if (!truth) return;
  for (const auto& m : methods) {
    if (&m == truth || !PairedDifference(*truth, m, &diff, &se)) continue;
    const double lo = std::min(0.0, *std::min_element(diff.begin(), diff.end()));
    const double hi = std::max(0.0, *std::max_element(diff.begin(), diff.end()));
    const std::string stem = "gap_to_true_simplex_" + FileLabel(m) + "_" + tag;
    RenderSimplex({Cat("Gap to True, True − ", m.label(), " (", where, ")\n", subtitle(se)), m.w_points, diff,
                   lo, hi, "J_True(w) − J(w)", /*diverging=*/false, m.basis_names},
                  out + "/" + stem);
    index->Add(stem, Cat("ternary map of the true model's return minus ", m.label(),
                         "'s at each test preference, paired by seed (", where, ")"));
  }
}

// The deployed return over the test preferences, per method: against w for K = 2; a
// ternary heat map per method for K = 3 (one colour range for the group); for K > 3 one
// slice per basis k, the return against w_k.
void RenderReturnsOverPreferences(const std::vector<MethodStats>& methods, const GroupKey& key,
                                  const std::string& where, const std::string& out, const std::string& tag,
                                  FigureIndex* index) {
  const int K = methods.front().num_bases;
  const int seeds = SeedCount(Pointers(methods));
  if (K == 2) {
    Render(ReturnsVsW(Pointers(methods), key, Cat("Deployed return vs test preference (", where, ")")), out,
           "returns_vs_w_" + tag,
           Cat("deployed return against w per method, mean ± s.e. band over seeds; training P(w), --eval-pw "
               "regions and w_train marked (",
               where, ")"),
           index);
    return;
  }
  if (K == 3) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& m : methods)
      for (double J : m.J_at_w) lo = std::min(lo, J), hi = std::max(hi, J);
    for (const auto& m : methods) {
      double largest_se = 0.0;  // a heat map has no room for bands: the title says how large they would be
      for (const auto& stat : m.J_w) largest_se = std::max(largest_se, stat.stderror());
      const std::string stem = "returns_simplex_" + FileLabel(m) + "_" + tag;
      RenderSimplex(
          {Cat("Deployed return over the simplex, ", m.label(), " (", where, ")\n",
               seeds > 1
                   ? Cat("mean over ", seeds, " seeds; largest s.e. at any preference ", Short(largest_se))
                   : std::string("one seed")),
           m.w_points, m.J_at_w, lo, hi, "J(w), mean over seeds", /*diverging=*/false, m.basis_names},
          out + "/" + stem);
      index->Add(stem, Cat("ternary heat map of the deployed return of ", m.label(),
                           " over the test preferences, one colour range for the group (", where, ")"));
    }
    RenderSimplexDifferences(methods, where, out, tag, index);
    return;
  }
  for (int k = 0; k < K; ++k) {
    Plot slice{Cat("Deployed return vs the weight of basis ", k + 1, " (", where, ")\nmean ± s.e. over ",
                   seeds, " seeds"),
               Cat("w_", k + 1, " (weight of basis ", k + 1,
                   methods.front().basis_names.empty() ? "" : ": " + methods.front().basis_names[k], ")"),
               "true return J(w)"};
    for (const auto& m : methods) {
      Series s{m.label(), {}, m.J_at_w, {}, true, MethodStyle(m.method, m.lambda)};
      for (const auto& w : m.w_points) s.x.push_back(w[k]);
      for (const auto& stat : m.J_w) s.err.push_back(stat.stderror());
      if (s.err.size() != s.y.size()) s.err.clear();
      slice.series.push_back(s);
    }
    Render(
        slice, out, Cat("returns_vs_w", k + 1, "_", tag),
        Cat("deployed return against the weight of basis ", k + 1, ", per method, mean ± s.e. (", where, ")"),
        index);
  }
}

// EUM and (K <= 3) the hypervolume per method, mean ± std over seeds, methods as categories.
void RenderMetrics(const std::vector<MethodStats>& methods, const std::string& where, const std::string& out,
                   const std::string& tag, FigureIndex* index) {
  std::vector<std::string> labels;
  for (const auto& m : methods) labels.push_back(m.label());
  for (const bool is_eum : {true, false}) {
    Plot p{Cat(is_eum ? "Expected utility over P(w)" : "Hypervolume of the deployed returns", " per method (",
               where, ")\nmean ± std over seeds"),
           "method",
           is_eum ? "EUM (return units)" : "hypervolume ((return units)^K)",
           {},
           false,
           "categories"};
    p.xtic_labels = labels;
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const Stat& stat = is_eum ? methods[i].EUM : methods[i].hypervolume;
      if (stat.values.empty()) continue;
      p.series.push_back({methods[i].label(),
                          {static_cast<double>(i)},
                          {stat.mean()},
                          {stat.stddev()},
                          true,
                          MethodStyle(methods[i].method, methods[i].lambda)});
    }
    if (p.series.empty()) continue;
    Render(p, out, Cat(is_eum ? "eum_" : "hypervolume_", tag),
           Cat(is_eum ? "expected utility over P(w)" : "hypervolume of the deployed returns",
               " per method, mean ± std over seeds (", where, ")"),
           index);
  }
}

// J(avg) against λ (RDF; the other methods as flat lines), ± s.e. bands, and below it the
// paired difference RDF λ − DF on J(avg) seed by seed, ± s.e.; δ(λ) in its own figure.
void RenderLambdaFigures(const std::vector<MethodStats>& methods, const std::string& where,
                         const std::string& out, const std::string& tag, FigureIndex* index) {
  std::vector<const MethodStats*> rdf;
  const MethodStats* df = nullptr;
  for (const auto& m : methods) {
    if (m.method == "rdf") rdf.push_back(&m);
    if (m.method == "df") df = &m;
  }
  if (rdf.empty()) return;
  // λ = 0 rules out a log axis; then λ values are categories, evenly spaced.
  const bool log_x = rdf.front()->lambda > 0.0;
  std::vector<std::string> labels;
  std::vector<double> x;
  for (std::size_t i = 0; i < rdf.size(); ++i) {
    x.push_back(log_x ? rdf[i]->lambda : static_cast<double>(i));
    if (!log_x) labels.push_back(Cat(rdf[i]->lambda));
  }
  const int seeds = SeedCount(Pointers(methods));
  Plot javg{"J(avg) vs lambda, mean ± s.e. band over seeds",
            "lambda (weight of the training return)",
            "J(avg) over P(w)",
            {},
            log_x};
  javg.xtic_labels = labels;
  for (const auto& m : methods)
    if (m.method != "rdf")
      javg.series.push_back({m.label(),
                             {x.front(), x.back()},
                             {m.J_avg.mean(), m.J_avg.mean()},
                             {m.J_avg.stderror(), m.J_avg.stderror()},
                             false,
                             MethodStyle(m.method, m.lambda),
                             true});
  Series r{"rdf", x, {}, {}, false, MethodStyle("rdf", 1.0), true};
  for (const auto* m : rdf) r.y.push_back(m->J_avg.mean()), r.err.push_back(m->J_avg.stderror());
  javg.series.push_back(r);
  std::vector<Plot> panels{javg};  // RDF drawn last: on top where it meets another method
  if (df) {
    Plot paired{"RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference",
                "lambda (weight of the training return)",
                "J(avg) of RDF - J(avg) of DF",
                {},
                log_x};
    paired.xtic_labels = labels;
    paired.zero_line = true;
    Series d{"rdf - df", x, {}, {}, false, MethodStyle("rdf", 1.0)};
    for (const auto* m : rdf) {
      const Stat diff = PairedDifference(*m, *df, &MethodStats::J_avg);
      d.y.push_back(diff.mean());
      d.err.push_back(diff.stderror());
    }
    paired.series.push_back(d);
    panels.push_back(paired);
  }
  const std::string stem = "javg_vs_lambda_" + tag;
  RenderPanels(panels, Cat("J(avg) vs lambda (", where, "), ", seeds, " seeds"), out + "/" + stem);
  index->Add(stem, Cat("J(avg) against λ, RDF and the other methods, ± s.e. bands",
                       df ? "; below, RDF − DF paired by seed ± s.e." : "", " (", where, ")"));

  const auto curve = DeltaCurve(methods);
  if (curve.empty()) return;
  Plot delta{Cat("delta = J_train(DF) - J_train(RDF) vs lambda (", where, ")\npaired by seed, ± s.e."),
             "lambda (weight of the training return)",
             "delta (training-return loss against DF)",
             {},
             log_x};
  delta.xtic_labels = labels;
  delta.zero_line = true;
  Series s{"df - rdf on J(w_train)", {}, {}, {}, false, MethodStyle("rdf", 1.0)};
  for (std::size_t i = 0; i < curve.size(); ++i) {
    s.x.push_back(log_x ? curve[i].lambda : static_cast<double>(i));
    s.y.push_back(curve[i].delta);
    s.err.push_back(curve[i].delta_stderror);
  }
  delta.series.push_back(s);
  Render(delta, out, "delta_vs_lambda_" + tag,
         Cat("δ(λ) = J_train(DF) − J_train(RDF λ), paired by seed, ± s.e. (", where, ")"), index);
}

// The part of a figure's file name that names its group ("wtrain0.75_pw-uniform-0.5-1").
// The axis values (several groups may share w_train and P(w)) lead the name.
std::string GroupFileTag(const GroupKey& key) {
  return Cat(key.setting.empty() ? "" : FileTag(key.setting) + "_", "wtrain",
             FileTag(DisplayPreference(key.w_train)), "_pw-", FileTag(key.pw));
}

}  // namespace

int RunPlot(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl plot: render a sweep's figures with gnuplot (PNG and SVG) into DIR/plots");
  std::string dir;
  desc.add_options()("dir", po::value(&dir)->required(),
                     "the sweep folder (also the first positional argument)");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  if (!Parse("plot", "DIR", desc, args, &vm, &pos)) return 0;
  const auto rows = ResultsStore::ReadRows(dir);
  if (rows.empty()) throw InputError(Cat("plot: '", dir, "/results.jsonl' has no finished cells"));
  // An unfinished sweep (or one shard's folder) is plotted as far as it goes, with a note.
  const std::string missing = MissingCellsNote(CompletenessOf(dir, rows));
  if (!missing.empty()) std::cerr << "plot: " << dir << ": " << missing << "; plotting the finished ones\n";
  const std::string out = dir + "/plots";
  CreateFolders(out, "plot");
  RemoveStrayTemporaries(out, {}, /*only_dead_owners=*/true);  // left by a plot that was killed
  const auto groups = Aggregate(rows);
  // Before any figure: a statistic that is not finite stops the plot with nothing drawn.
  const std::string metrics = MetricsMarkdown(groups, rows);
  FigureIndex index;
  for (const auto& [key, methods] : groups) {
    const std::string tag = GroupFileTag(key);
    const std::string where = GroupTitle(key);
    RenderReturnsOverPreferences(methods, key, where, out, tag, &index);
    RenderMetrics(methods, where, out, tag, &index);
    RenderLambdaFigures(methods, where, out, tag, &index);
  }
  WriteFileAtomic(out + "/metrics.md", metrics);
  index.Write(out, "Figures of the sweep " + dir, "rdfl plot " + dir);
  std::cout << "plot: " << groups.size() << " group(s) of " << rows.size() << " cells rendered into " << out
            << "\n";
  std::cout << "plot: J(avg), EUM and hypervolume per method in " << out << "/metrics.md; the figures are "
            << "listed in " << out << "/figures.md\n";
  return 0;
}

int RunSelectLambda(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl select-lambda: the smallest λ whose training-return loss against DF is within δ (paper Fig 6), "
      "and the λ with the best J(avg) among those (paper Eq 6), saying when they differ");
  std::string dir, delta_text;
  desc.add_options()("dir", po::value(&dir)->required(),
                     "the sweep folder (also the first positional argument)")(
      "delta", po::value(&delta_text)->required(), "δ ≥ 0: allowed loss of J(w_train) against DF")(
      "json", po::bool_switch(), "print JSON");
  po::positional_options_description pos;
  pos.add("dir", 1);
  po::variables_map vm;
  if (!Parse("select-lambda", "DIR --delta D", desc, args, &vm, &pos)) return 0;
  const double delta = ParseDouble(delta_text, "--delta");
  if (delta < 0.0) throw InputError(Cat("--delta: must be >= 0 (got ", delta_text, ")"));
  const auto rows = ResultsStore::ReadRows(dir);
  const SweepCompleteness completeness = CompletenessOf(dir, rows);
  if (const std::string missing = MissingCellsNote(completeness); !missing.empty())
    std::cerr << "select-lambda: " << dir << ": " << missing << "; choosing from the finished ones\n";
  const auto groups = Aggregate(rows);
  nlohmann::json out = nlohmann::json::array();
  std::ostringstream text;  // printed after the finiteness check of the same numbers
  int found = 0;
  for (const auto& [key, methods] : groups) {
    const auto curve = DeltaCurve(methods);
    if (curve.empty()) continue;
    // w_train as the rows wrote it: a number for K = 2, a K-vector otherwise.
    nlohmann::json j{{"w_train", nlohmann::json::parse(key.w_train)}, {"pw", key.pw}, {"delta", delta}};
    if (!key.setting.empty()) j["setting"] = key.setting;
    // The paper's rule (Fig 6: the smallest feasible λ) and Eq 6's (the best J(avg) among
    // the feasible λ); both are reported, and whether they differ.
    const LambdaSelection selection = SelectLambda(curve, delta);
    const std::optional<DeltaPoint>& pick = selection.smallest_feasible;
    const std::optional<DeltaPoint>& best = selection.best_feasible;
    // Paired by seed: how much J(avg) Eq 6's λ gains over the paper's.
    Stat gain;
    if (selection.rules_differ())
      gain =
          PairedDifference(RdfAt(methods, best->lambda), RdfAt(methods, pick->lambda), &MethodStats::J_avg);
    if (pick) {
      ++found;
      j["lambda"] = pick->lambda;
      j["achieved_delta"] = pick->delta;
      j["J_avg"] = pick->J_avg;
      j["best_feasible"] = {{"lambda", best->lambda}, {"delta", best->delta}, {"J_avg", best->J_avg}};
      j["rules_differ"] = selection.rules_differ();
      if (selection.rules_differ())
        j["J_avg_gain"] = {
            {"mean", gain.mean()}, {"stderror", gain.stderror()}, {"seeds", gain.values.size()}};
    } else {
      j["lambda"] = nullptr;
      j["best_feasible"] = nullptr;
      j["rules_differ"] = false;
    }
    nlohmann::json all = nlohmann::json::array();
    for (const auto& p : curve) all.push_back({{"lambda", p.lambda}, {"delta", p.delta}, {"J_avg", p.J_avg}});
    j["curve"] = all;
    out.push_back(j);
    if (!vm["json"].as<bool>()) {
      text << (key.setting.empty() ? "" : key.setting + ", ") << "w_train = " << key.w_train
           << ", P(w) = " << key.pw << ": ";
      if (pick && !selection.rules_differ())
        text << "lambda = " << pick->lambda << " (delta " << pick->delta << " <= " << delta << ", J(avg) "
             << pick->J_avg << "; also Eq 6's choice, the best J(avg) with delta <= " << delta << ")\n";
      else if (pick)
        text << "lambda = " << pick->lambda << " (delta " << pick->delta << " <= " << delta << ", J(avg) "
             << pick->J_avg << "); the rules differ: Eq 6 (the best J(avg) with delta <= " << delta
             << ") takes lambda = " << best->lambda << " (delta " << best->delta << ", J(avg) " << best->J_avg
             << ", " << (gain.mean() >= 0 ? "+" : "") << gain.mean() << " paired over " << gain.values.size()
             << (gain.values.size() == 1 ? " seed, no s.e." : Cat(" seeds, s.e. ", gain.stderror())) << ")\n";
      else
        text << "no lambda in the sweep keeps delta <= " << delta << ": "
             << NoLambdaAdvice(curve, DfStats(methods).J_avg.mean()) << "\n";
    }
  }
  if (out.empty()) throw InputError(Cat("select-lambda: ", Quoted(dir), " needs both df and rdf cells"));
  nlohmann::json document{{"delta", delta}, {"groups", out}};
  if (completeness.total > 0)
    document["cells"] = {{"total", completeness.total}, {"missing", completeness.missing()}};
  Stamp(document);
  RequireFinite(document, "select-lambda");
  std::cout << (vm["json"].as<bool>() ? document.dump(2) + "\n" : text.str());
  return found > 0 ? 0 : 1;
}

}  // namespace rdfl::cli
