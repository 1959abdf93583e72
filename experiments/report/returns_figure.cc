#include "experiments/report/returns_figure.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "core/pw_spec.h"

namespace rdfl {

std::vector<std::pair<double, double>> PwIntervals(const std::string& spec) {
  std::vector<std::pair<double, double>> out;
  const std::string body = spec.substr(0, spec.find(';'));
  std::istringstream terms(body);
  for (std::string term; std::getline(terms, term, '+');) {
    if (term.rfind("simplex:", 0) == 0 || term.rfind("dirichlet:", 0) == 0) return {};
    try {
      PwOptions options;
      options.spec = term;
      const Quadrature q = MakeQuadrature(options);  // refuses a term that is not K = 2
      std::vector<std::string> parts;
      std::istringstream fields(term);
      for (std::string f; std::getline(fields, f, ':');) parts.push_back(f);
      // The interval the term names (its quadrature nodes may stop short of the ends).
      if (parts[0] == "uniform" && parts.size() == 3)
        out.push_back({std::stod(parts[1]), std::stod(parts[2])});
      else if ((parts[0] == "beta" || parts[0] == "normal") && parts.size() == 5)
        out.push_back({std::stod(parts[3]), std::stod(parts[4])});
      else if (parts[0] == "beta")
        out.push_back({0.0, 1.0});
      else {  // points: their span
        double lo = 1.0, hi = 0.0;
        for (const auto& w : q.points) lo = std::min(lo, w[0]), hi = std::max(hi, w[0]);
        if (lo <= hi) out.push_back({lo, hi});
      }
    } catch (const InputError&) {
      return {};  // not a K = 2 spec this function can place on the w axis
    }
  }
  return out;
}

std::vector<Region> PreferenceRegions(const std::string& pw, const std::vector<std::string>& eval_pws,
                                      const std::string& w_train_json) {
  std::vector<Region> regions;
  for (const auto& [lo, hi] : PwIntervals(pw)) regions.push_back({lo, hi, "training P(w) " + pw, "#777777"});
  static const char* const kEvalColours[] = {"#0072B2", "#CC79A7", "#E69F00"};
  for (std::size_t k = 0; k < eval_pws.size(); ++k)
    for (const auto& [lo, hi] : PwIntervals(eval_pws[k]))
      regions.push_back({lo, hi, "--eval-pw " + eval_pws[k], kEvalColours[k % 3]});
  const nlohmann::json w = nlohmann::json::parse(w_train_json, nullptr, false);
  if (w.is_number()) regions.push_back({w.get<double>(), w.get<double>(), "w_train", "#222222"});
  return regions;
}

int SeedCount(const std::vector<const MethodStats*>& methods) {
  std::size_t n = 0;
  for (const auto* m : methods) n = std::max(n, m->J_avg.values.size());
  return static_cast<int>(n);
}

Plot ReturnsVsW(const std::vector<const MethodStats*>& methods, const GroupKey& key,
                const std::string& title) {
  const int seeds = SeedCount(methods);
  Plot plot{
      Cat(title, "\n", seeds > 1 ? Cat("mean over ", seeds, " seeds, band: ± s.e.") : "one seed"),
      Cat("test preference w (weight of ",
          methods.empty() || methods.front()->basis_names.empty() ? "r1" : methods.front()->basis_names[0],
          ")"),
      "true return J(w)"};
  std::vector<std::string> eval_pws;
  for (const auto* m : methods)
    for (const auto& pw : m->region_pw)
      if (std::find(eval_pws.begin(), eval_pws.end(), pw) == eval_pws.end()) eval_pws.push_back(pw);
  plot.regions = PreferenceRegions(key.pw, eval_pws, key.w_train);
  for (const auto* m : methods) {
    Series s{m->label(), m->w, m->J_at_w, {}, false, MethodStyle(m->method, m->lambda), seeds > 1};
    if (seeds > 1)
      for (const auto& stat : m->J_w) s.err.push_back(stat.stderror());
    if (s.err.size() != s.y.size()) s.err.clear(), s.band = false;
    plot.series.push_back(s);
  }
  return plot;
}

}  // namespace rdfl
