#include "experiments/cli/regret_table.h"

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/report/separating_digits.h"

namespace rdfl::cli {

namespace {

std::string Pad(const std::string& text, std::size_t width) {
  return text + std::string(width > text.size() ? width - text.size() : 1, ' ');
}

std::string Percent(const nlohmann::json& captured) {
  if (!captured.is_number()) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * captured.get<double>() << "%";
  return s.str();
}

const nlohmann::json* RegretOf(const nlohmann::json& result, std::size_t region) {
  if (!result.contains("regions") || region >= result["regions"].size()) return nullptr;
  const nlohmann::json& r = result["regions"][region];
  return r.contains("regret") && r["regret"].value("available", false) ? &r["regret"] : nullptr;
}

}  // namespace

void PrintRegretTable(const nlohmann::json& results, std::ostream& out) {
  if (results.empty() || !RegretOf(results[0], 0)) return;
  const std::size_t regions = results[0]["regions"].size();
  out << "\nregret against V*(w), the best return of any policy in the true MDP (its exact CCS, or exact "
         "policy iteration at each w; each method's exact return there; "
         "docs/cli.md, Regret):\n";
  out << Pad("method", 8);
  for (std::size_t k = 0; k < regions; ++k) {
    const std::string pw = results[0]["regions"][k]["pw"];
    out << Pad("E[regret] " + pw, 22 + pw.size() / 2) << Pad("worst", 10) << Pad("captured", 10);
  }
  out << "\n";
  // Each column with the decimals that tell its rows apart.
  std::vector<std::vector<std::string>> expected(regions), worst(regions);
  for (std::size_t k = 0; k < regions; ++k) {
    std::vector<double> e, w;
    for (const auto& result : results) {
      const nlohmann::json* r = RegretOf(result, k);
      e.push_back(r ? r->at("expected").get<double>() : 0.0);
      w.push_back(r ? r->at("worst").at("regret").get<double>() : 0.0);
    }
    expected[k] = FormatSeparating(e);
    worst[k] = FormatSeparating(w);
  }
  for (std::size_t i = 0; i < results.size(); ++i) {
    out << Pad(results[i]["method"].get<std::string>(), 8);
    for (std::size_t k = 0; k < regions; ++k) {
      const nlohmann::json* r = RegretOf(results[i], k);
      const std::string pw = results[0]["regions"][k]["pw"];
      out << Pad(r ? expected[k][i] : "-", 22 + pw.size() / 2) << Pad(r ? worst[k][i] : "-", 10)
          << Pad(r ? Percent(r->at("captured")) : "-", 10);
    }
    out << "\n";
  }
  const nlohmann::json *df = nullptr, *rdf = nullptr;
  for (const auto& result : results) {
    if (result["method"] == "df") df = &result;
    if (result["method"] == "rdf") rdf = &result;
  }
  if (!df || !rdf) return;
  out << "rdf - df, E[regret]:";
  for (std::size_t k = 0; k < regions; ++k) {
    const nlohmann::json *a = RegretOf(*rdf, k), *b = RegretOf(*df, k);
    if (!a || !b) continue;
    out << " " << a->at("expected").get<double>() - b->at("expected").get<double>() << " on "
        << results[0]["regions"][k]["pw"].get<std::string>() << ";";
  }
  out << " one seed (negative: RDF closer to V*; the paired s.e. over seeds: rdfl sweep --seeds N, rdfl "
         "plot)\n";
}

}  // namespace rdfl::cli
