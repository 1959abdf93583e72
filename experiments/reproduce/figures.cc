#include "experiments/reproduce/figures.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/registry.h"
#include "experiments/method/deployment.h"
#include "experiments/method/training.h"
#include "experiments/report/figure_index.h"
#include "experiments/report/gnuplot.h"
#include "experiments/report/returns_figure.h"

namespace rdfl {

namespace {

const char* const kFiguresHeading = "Figures of docs/results.md";
const char* const kFiguresCommand = "build/rdfl reproduce figures";

std::string Fixed(double x, int digits = 1) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << x;
  return o.str();
}

std::string MeanStd(const Stat& s) { return Fixed(s.mean()) + " ± " + Fixed(s.stddev()); }
std::string MeanSe(const Stat& s) { return Fixed(s.mean(), 2) + " ± " + Fixed(s.stderror(), 2); }

void Index(const std::string& figures, const std::string& stem, const std::string& what,
           const std::string& command = kFiguresCommand) {
  FigureIndex index;
  index.Add(stem, what);
  index.Write(figures, kFiguresHeading, command);
}

// A method's statistic against λ as a series with a ± s.e. band: RDF's points, or a flat
// line across the λ range for a method without λ.
Series AgainstLambda(const std::vector<const MethodStats*>& rdf, const MethodStats& m,
                     Stat MethodStats::*quantity) {
  Series s{m.label(), {}, {}, {}, false, MethodStyle(m.method, m.lambda), true};
  if (m.method == "rdf") {
    s.name = "rdf";
    for (const auto* r : rdf)
      s.x.push_back(r->lambda), s.y.push_back((r->*quantity).mean()),
          s.err.push_back((r->*quantity).stderror());
  } else {
    const Stat& stat = m.*quantity;
    s.x = {rdf.front()->lambda, rdf.back()->lambda};
    s.y = {stat.mean(), stat.mean()};
    s.err = {stat.stderror(), stat.stderror()};
  }
  return s;
}

}  // namespace

std::string ReturnsFigure(const std::vector<const MethodStats*>& methods, const GroupKey& key,
                          const std::string& title, const std::string& command, const std::string& figures,
                          const std::string& stem) {
  RenderPlot(ReturnsVsW(methods, key, title + ": deployed return vs test preference"), figures + "/" + stem);
  Index(figures, stem,
        Cat(title, ": deployed return against w per method (RDF at the table's λ), mean ± s.e. band over ",
            SeedCount(methods), " seeds; training P(w), --eval-pw regions and w_train marked"),
        command);
  return Cat("\n![", title, "](figures/", stem, ".png)\n\n");
}

std::string PercentileFigure(const std::vector<nlohmann::json>& rows, const std::string& figures) {
  const auto groups = Aggregate(rows);
  const auto& methods = groups.begin()->second;
  const MethodStats* rdf = BestRdf(methods);
  std::map<double, std::vector<std::pair<std::string, double>>> at_w;
  for (const auto& r : rows) {
    const std::string m = r["method"];
    if (m == "rdf" && (!rdf || r["lambda"].get<double>() != rdf->lambda)) continue;
    for (const auto& p : r["per_w"]) at_w[p["w"].get<double>()].push_back({m, p["J"].get<double>()});
  }
  std::vector<const MethodStats*> shown;  // df, mle, true, the best rdf: Aggregate's order
  for (const auto& m : methods)
    if (m.method != "rdf" || &m == rdf) shown.push_back(&m);
  std::map<std::string, std::vector<double>> hist;
  for (const auto* m : shown) hist[m->method].assign(10, 0.0);
  for (const auto& [w, list] : at_w) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [m, J] : list) lo = std::min(lo, J), hi = std::max(hi, J);
    for (const auto& [m, J] : list) {
      const double pct = hi > lo ? 100.0 * (J - lo) / (hi - lo) : 100.0;
      hist[m][std::min(9, static_cast<int>(pct / 10.0))] += 1.0;
    }
  }
  Plot plot{
      "Toy: percentile of each method's return within the range of all methods at each w (paper Fig 5)"
      "\nw over the quadrature points of uniform:0.5:1, every seed; bars side by side per bin",
      "percentile of return (bin of 10 points)",
      "count of (w, seed) pairs",
      {},
      false,
      "histogram"};
  for (const auto* m : shown) {
    Series s{m->label(), {}, {}, {}, false, MethodStyle(m->method, m->lambda)};
    for (int b = 0; b < 10; ++b) {
      s.x.push_back(10.0 * b + 5.0);
      s.y.push_back(hist[m->method][b]);
    }
    plot.series.push_back(s);
  }
  RenderPlot(plot, figures + "/fig5_percentile_toy");
  Index(figures, "fig5_percentile_toy",
        "toy: histogram (bars per method) of each method's percentile within the range of all methods' "
        "returns at each w and seed (paper Fig 5)");
  return "![Fig 5](figures/fig5_percentile_toy.png)\n\n";
}

std::string NonIdentifiabilityFigure(const std::string& figures, nlohmann::json* json, double c_step) {
  auto toy = DomainRegistry::Global().Create("toy");
  const TrainSettings s = DefaultSettings(*toy, Method::kDf);
  const Quadrature q = MakeQuadrature(s.pw, &s.w_train);
  Series train{"J(w_train = 1)", {}, {}, {}, false, QuantityStyle(0)};
  Series test{"J(avg) over uniform:0.5:1", {}, {}, {}, false, QuantityStyle(1)};
  for (double c = 0.5; c <= 6.0 + 1e-9; c += c_step) {
    const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, c);
    train.x.push_back(c);
    train.y.push_back(DeployedReturn(*toy, theta, s.w_train, s.evaluation));
    test.x.push_back(c);
    test.y.push_back(EvaluateDeployed(*toy, theta, q, s.evaluation).J_avg);
  }
  const double best = *std::max_element(train.y.begin(), train.y.end());
  const auto is_max = [&](std::size_t i) { return train.y[i] >= best - 1e-9; };
  int lo = -1, hi = -1;  // the maximisers of J_train with the lowest and highest test return
  std::size_t best_test = 0;
  for (std::size_t i = 0; i < train.y.size(); ++i) {
    if (test.y[i] > test.y[best_test]) best_test = i;
    if (!is_max(i)) continue;
    if (lo < 0 || test.y[i] < test.y[lo]) lo = static_cast<int>(i);
    if (hi < 0 || test.y[i] > test.y[hi]) hi = static_cast<int>(i);
  }
  // The maximisers of J(w_train) as runs of the c grid: what DF may return.
  Plot plot{
      "Toy: returns of the policy planned with c (paper Fig 3)\nshaded: the c that maximise J(w_train), "
      "every one a DF solution",
      "model parameter c", "true return"};
  double c_min = 1e300, c_max = -1e300;
  for (std::size_t i = 0; i < train.y.size(); ++i) {
    if (!is_max(i)) continue;
    c_min = std::min(c_min, train.x[i]), c_max = std::max(c_max, train.x[i]);
    if (i > 0 && is_max(i - 1)) continue;
    std::size_t end = i;
    while (end + 1 < train.y.size() && is_max(end + 1)) ++end;
    plot.regions.push_back({train.x[i], train.x[end],
                            plot.regions.empty() ? Cat("argmax of J(w_train) = ", Fixed(best)) : "",
                            "#D55E00"});
  }
  const bool spread = std::abs(test.y[hi] - test.y[lo]) > 1e-6;
  plot.series = {train, test};
  if (spread)  // two DF solutions with different test returns: mark both
    plot.series.push_back({"DF solutions with the lowest and highest J(avg)",
                           {train.x[lo], train.x[hi]},
                           {test.y[lo], test.y[hi]},
                           {},
                           true,
                           {"#D55E00", 1, 7, 1.6}});
  plot.series.push_back({Cat("best J(avg), at c = ", Fixed(train.x[best_test], 2), " (J(w_train) ",
                             Fixed(train.y[best_test]), ")"),
                         {train.x[best_test]},
                         {test.y[best_test]},
                         {},
                         true,
                         {"#009E73", 1, 9, 1.8}});
  RenderPlot(plot, figures + "/fig3_nonidentifiability_toy");
  Index(figures, "fig3_nonidentifiability_toy",
        spread
            ? "toy: J(w_train) and J(avg) against c; the maximisers of J(w_train) shaded, the two with the "
              "lowest and highest J(avg) marked, and the best J(avg) (paper Fig 3)"
            : "toy: J(w_train) and J(avg) against c; the maximisers of J(w_train) shaded (all with the same "
              "J(avg) here) and the c of the best J(avg) marked (paper Fig 3)");
  (*json) = {{"J_train_max", best},
             {"c_low", train.x[lo]},
             {"J_avg_low", test.y[lo]},
             {"c_high", train.x[hi]},
             {"J_avg_high", test.y[hi]},
             {"c_max_min", c_min},
             {"c_max_max", c_max},
             {"c_best_avg", train.x[best_test]},
             {"J_avg_best", test.y[best_test]}};
  std::ostringstream md;
  md << "### Non-identifiability of DF (paper Fig 3)\n\n    build/rdfl reproduce figures\n\n"
     << "J(w_train = 1) and J(avg over [0.5, 1]) of the deployed greedy policy for c from 0.5 to 6 in steps "
     << "of " << c_step << ". "
     << "The training return's maximum " << Fixed(best) << " is reached for every c from " << Fixed(c_min, 2)
     << " to " << Fixed(c_max, 2) << " on this grid (shaded): DF's solution is not identifiable. ";
  if (spread)
    md << "Among those maximisers the test return ranges from " << Fixed(test.y[lo])
       << " (c = " << Fixed(train.x[lo], 2) << ") to " << Fixed(test.y[hi])
       << " (c = " << Fixed(train.x[hi], 2) << "), both marked.";
  else
    md << "Unlike the paper's Fig 3, all of them have the same test return here (" << Fixed(test.y[lo])
       << "): in our discretisation the maximisers give one policy. The best test return, "
       << Fixed(test.y[best_test]) << " (marked), needs c = " << Fixed(train.x[best_test], 2)
       << ", whose training return is " << Fixed(train.y[best_test]) << ": the trade RDF makes.";
  md << "\n\n![Fig 3](figures/fig3_nonidentifiability_toy.png)\n\n";
  return md.str();
}

std::string LambdaFigures(const std::vector<nlohmann::json>& rows, const std::string& figures) {
  const auto groups = Aggregate(rows);
  const auto& [key, methods] = *groups.begin();
  std::vector<const MethodStats*> rdf;
  for (const auto& m : methods)
    if (m.method == "rdf") rdf.push_back(&m);
  if (rdf.empty()) throw InputError("reproduce: the λ figures need rdf cells");
  const MethodStats* df = Find(methods, "df");
  const int seeds = SeedCount(rdf);
  const std::string where = Cat("w_train ", DisplayPreference(key.w_train), ", P(w) ", key.pw);
  std::vector<Plot> panels;
  for (const bool avg : {false, true}) {
    Plot p{avg ? "J(avg) over P(w)" : "J(w_train)", "lambda", "true return", {}, true};
    for (const auto& m : methods)
      if (m.method != "rdf" || &m == rdf.front())
        p.series.push_back(AgainstLambda(rdf, m, avg ? &MethodStats::J_avg : &MethodStats::J_train));
    panels.push_back(p);
  }
  if (df) {
    Plot paired{"RDF - DF, paired by seed: mean ± s.e. of the per-seed difference",
                "lambda",
                "RDF - DF (return)",
                {},
                true};
    paired.zero_line = true;
    for (const bool avg : {true, false}) {
      LineStyle style = MethodStyle("rdf", 1.0);
      if (!avg) style.dash = 1, style.point = 4;
      Series d{avg ? "on J(avg)" : "on J(w_train)", {}, {}, {}, false, style};
      for (const auto* m : rdf) {
        const Stat diff = PairedDifference(*m, *df, avg ? &MethodStats::J_avg : &MethodStats::J_train);
        d.x.push_back(m->lambda), d.y.push_back(diff.mean()), d.err.push_back(diff.stderror());
      }
      paired.series.push_back(d);
    }
    panels.push_back(paired);
  }
  RenderPanels(panels,
               Cat("Cancer (", where, "): RDF against lambda, DF and MLE for reference (paper Figs 7, 10)\n",
                   "mean ± s.e. bands over ", seeds, " seeds"),
               figures + "/fig7_lambda_cancer");
  Index(figures, "fig7_lambda_cancer",
        "cancer: RDF's J(w_train) and J(avg) against λ with DF and MLE as lines, ± s.e. bands; below, RDF − "
        "DF paired by seed ± s.e. (paper Figs 7 top, 10)");
  const auto curve = DeltaCurve(methods);
  Series delta{"delta(lambda) = J_train(DF) - J_train(RDF)", {}, {}, {}, false, MethodStyle("rdf", 1.0)};
  for (const auto& p : curve)
    delta.x.push_back(p.lambda), delta.y.push_back(p.delta), delta.err.push_back(p.delta_stderror);
  Plot fig6{"Cancer: training-return loss delta against lambda (paper Fig 6)\npaired by seed, ± s.e.",
            "lambda",
            "delta",
            {delta},
            true};
  fig6.zero_line = true;
  RenderPlot(fig6, figures + "/fig6_delta_cancer");
  Index(figures, "fig6_delta_cancer",
        "cancer: δ(λ) = J_train(DF) − J_train(RDF λ), paired by seed, ± s.e. (paper Fig 6)");
  std::ostringstream md;
  md << "### λ sensitivity and δ against λ (paper Figs 6, 7 top, 10)\n\n    build/rdfl reproduce figures\n\n"
     << "| λ | RDF J(w_train) | RDF J(avg) | δ = J_train(DF) − J_train(RDF) |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < curve.size() && i < rdf.size(); ++i)
    md << "| " << curve[i].lambda << " | " << Fixed(rdf[i]->J_train.mean()) << " | "
       << Fixed(rdf[i]->J_avg.mean()) << " | " << Fixed(curve[i].delta, 2) << " ± "
       << Fixed(curve[i].delta_stderror, 2) << " |\n";
  md << "\nA practitioner picks δ and takes the smallest λ whose δ(λ) is within it (paper Fig 6): "
        "`build/rdfl "
        "select-lambda DIR --delta D` "
        "on a sweep folder, which also prints Eq 6's choice (the best J(avg) among the λ within δ) and says "
        "when the two differ.\n\n![Fig 7](figures/fig7_lambda_cancer.png)\n![Fig "
        "6](figures/fig6_delta_cancer.png)\n\n";
  return md.str();
}

std::string VariantFigure(const std::vector<nlohmann::json>& rows, const std::string& figures,
                          const std::string& stem, const std::string& title, const std::string& xlabel,
                          bool by_points) {
  // Each variant aggregated on its own (the points variants share one P(w) spec), so that
  // Aggregate pairs DF and RDF of a variant by seed.
  std::vector<std::string> order;
  std::map<std::string, std::vector<nlohmann::json>> by;
  for (const auto& r : rows) {
    const std::string variant = by_points ? Cat(r["pw_points"].get<int>()) : r["pw"].get<std::string>();
    if (!by.count(variant)) order.push_back(variant);
    by[variant].push_back(r);
  }
  if (by_points)
    std::sort(order.begin(), order.end(),
              [](const std::string& a, const std::string& b) { return std::stoi(a) < std::stoi(b); });
  Plot means{"J(avg) over P(w): mean ± s.e. over seeds", xlabel, "J(avg)", {}, false, "categories"};
  Plot paired{"RDF - DF on J(avg), paired by seed: mean ± s.e. of the per-seed difference",
              xlabel,
              "RDF - DF (return)",
              {},
              false,
              "categories"};
  means.xtic_labels = paired.xtic_labels = order;
  paired.zero_line = true;
  Series df_s{"df", {}, {}, {}, false, MethodStyle("df")},
      rdf_s{"rdf", {}, {}, {}, false, MethodStyle("rdf", 1.0)};
  Series diff_s{"rdf - df", {}, {}, {}, false, MethodStyle("rdf", 1.0)};
  std::ostringstream md;
  md << "| " << xlabel << " | DF J(avg) | RDF J(avg) | RDF − DF, paired (mean ± s.e.) |\n|---|---|---|---|\n";
  int seeds = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto groups = Aggregate(by[order[i]]);
    const auto& methods = groups.begin()->second;
    const MethodStats *df = Find(methods, "df"), *rdf = Find(methods, "rdf");
    if (!df || !rdf) throw InputError(Cat("reproduce: variant ", order[i], " needs df and rdf cells"));
    const Stat diff = PairedDifference(*rdf, *df, &MethodStats::J_avg);
    seeds = std::max(seeds, SeedCount({df, rdf}));
    const double x = static_cast<double>(i);
    for (auto [series, m] : {std::pair<Series*, const MethodStats*>{&df_s, df}, {&rdf_s, rdf}})
      series->x.push_back(x), series->y.push_back(m->J_avg.mean()),
          series->err.push_back(m->J_avg.stderror());
    diff_s.x.push_back(x), diff_s.y.push_back(diff.mean()), diff_s.err.push_back(diff.stderror());
    md << "| " << order[i] << " | " << MeanStd(df->J_avg) << " | " << MeanStd(rdf->J_avg) << " | "
       << MeanSe(diff) << " |\n";
  }
  means.series = {df_s, rdf_s};
  paired.series = {diff_s};
  RenderPanels({means, paired}, Cat(title, "\n", seeds, " seeds; a seed is the same patient for DF and RDF"),
               figures + "/" + stem);
  Index(figures, stem,
        Cat(title, ": DF and RDF J(avg) per ", xlabel,
            " (categories, mean ± s.e.); below, RDF − DF paired by "
            "seed ± s.e."));
  md << "\n![" << stem << "](figures/" << stem << ".png)\n\n";
  return md.str();
}

}  // namespace rdfl
