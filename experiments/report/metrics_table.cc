#include "experiments/report/metrics_table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"

namespace rdfl {

namespace {

// A statistic that is not finite (a hypervolume of returns near the largest double
// overflows) is refused, never printed as "inf" in a table that otherwise looks fine.
std::string MeanStd(const Stat& s, const std::string& where) {
  if (s.values.empty()) return "–";
  if (!std::isfinite(s.mean()) || !std::isfinite(s.stddev()))
    throw NumericalError(Cat(where, ": the mean or standard deviation is not finite (", s.mean(), " ± ",
                             s.stddev(), "); the rows hold numbers too large to aggregate"));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g ± %.2g", s.mean(), s.stddev());
  return buf;
}

std::string VectorText(const Eigen::VectorXd& v) {
  std::string text = "(";
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v[k]);
    text += (k ? ", " : "") + std::string(buf);
  }
  return text + ")";
}

}  // namespace

std::string MetricsMarkdown(const std::map<GroupKey, std::vector<MethodStats>>& groups,
                            const std::vector<nlohmann::json>& rows) {
  std::ostringstream md;
  md << "# Multi-objective metrics\n\nMean ± standard deviation over seeds. J(avg) = Σ c_w J(w) of the "
        "policy "
        "planned at each test preference; EUM = Σ c_w max over the cell's policies of w·V (docs/sweeps.md, "
        "\"Multi-objective metrics\"); hypervolume of the cell's deployed vector returns V, in (return "
        "units)^K, against the group's reference point. E[regret] and worst regret: against V*(w), the exact "
        "CCS of the true MDP, by the row's P(w) rule and over its support; captured = 1 − E[regret] / "
        "E[V* − J_uniform-random] (docs/cli.md, \"Regret\"; – where the domain has no CCS).\n";
  for (const auto& [key, methods] : groups) {
    std::vector<nlohmann::json> members;
    for (const auto& r : rows)
      if (GroupKeyOf(r) == key) members.push_back(r);
    const Eigen::VectorXd reference = HypervolumeReference(members);
    const int K = methods.empty() ? 2 : methods.front().num_bases;
    if (!reference.allFinite())
      throw NumericalError(Cat("plot: metrics.md, ", GroupTitle(key), ": the hypervolume reference point ",
                               VectorText(reference),
                               " is not finite; the rows hold returns too large to compare"));
    md << "\n## " << GroupTitle(key) << "\n\n";
    if (reference.size() == 0)
      md << "No row of this group has per-basis returns (rows of schema 1).\n\n";
    else if (K <= kMaxHypervolumeBases)
      md << "Hypervolume reference point: " << VectorText(reference) << ".\n\n";
    else
      md << "K = " << K << ": no hypervolume (computed for K <= " << kMaxHypervolumeBases << ").\n\n";
    md << "| method | seeds | J(avg) | EUM | hypervolume | E[regret] | worst regret | captured |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const auto& m : methods) {
      const std::string where = Cat("plot: metrics.md, ", GroupTitle(key), ", ", m.label());
      const std::string note = m.rows_without_returns > 0 ? Cat(" (", m.rows_without_returns,
                                                                " rows of schema 1: no EUM, hypervolume)")
                                                          : "";
      md << "| " << m.label() << note << " | " << m.J_avg.values.size() << " | "
         << MeanStd(m.J_avg, where + ", J(avg)") << " | " << MeanStd(m.EUM, where + ", EUM") << " | "
         << MeanStd(m.hypervolume, where + ", hypervolume") << " | "
         << MeanStd(m.regret, where + ", E[regret]") << " | "
         << MeanStd(m.worst_regret, where + ", worst regret") << " | "
         << MeanStd(m.captured, where + ", captured") << " |\n";
    }
    const MethodStats* df = Find(methods, "df");
    const MethodStats* rdf = BestRdf(methods);
    if (df && rdf && !df->regret.values.empty() && !rdf->regret.values.empty()) {
      const Stat d = PairedDifference(*rdf, *df, &MethodStats::regret);
      const Stat w = PairedDifference(*rdf, *df, &MethodStats::worst_regret);
      char buf[200];
      std::snprintf(
          buf, sizeof buf,
          "\nRDF (%s) − DF, paired by seed over %zu seeds: E[regret] %.4g ± %.2g (s.e.), worst regret "
          "%.4g ± %.2g (negative: RDF nearer V*).\n",
          rdf->label().c_str(), d.values.size(), d.mean(), d.stderror(), w.mean(), w.stderror());
      md << buf;
    }
  }
  return md.str();
}

}  // namespace rdfl
