#include "experiments/report/aggregate.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/method/mo_metrics.h"

namespace rdfl {

namespace {
// The largest magnitude of the values: sums and squares are taken of values / scale, so
// that finite values near the largest double (a return of -1e308 in a hand-edited row)
// give a finite mean and standard deviation instead of ± inf.
double Scale(const std::vector<double>& values) {
  double scale = 0.0;
  for (double v : values) scale = std::max(scale, std::abs(v));
  return scale > 0.0 && std::isfinite(scale) ? scale : 1.0;
}
}  // namespace

double Stat::mean() const {
  if (values.empty()) return 0.0;
  const double scale = Scale(values);
  double s = 0.0;
  for (double v : values) s += v / scale;
  return s / static_cast<double>(values.size()) * scale;
}

double Stat::stddev() const {
  if (values.size() < 2) return 0.0;
  const double scale = Scale(values);
  double m = 0.0;
  for (double v : values) m += v / scale;
  m /= static_cast<double>(values.size());
  double s = 0.0;
  for (double v : values) s += (v / scale - m) * (v / scale - m);
  return std::sqrt(s / static_cast<double>(values.size() - 1)) * scale;
}

// λ in as many digits as tell two values apart (0.1 and 0.1000000000001 are two cells).
std::string MethodStats::label() const { return method == "rdf" ? "rdf λ=" + RoundTripText(lambda) : method; }

namespace {
int MethodOrder(const std::string& m) {
  if (m == "df") return 0;
  if (m == "mle") return 1;
  if (m == "true") return 2;
  return 3;
}
// Groups are keyed as cells are, exactly: a number in round-trip digits (0.5 and
// 0.5000000000001 are two cells, so two groups), a list as JSON writes it (also exact).
std::string WText(const nlohmann::json& w) {
  return w.is_number() ? RoundTripText(w.get<double>()) : w.dump();
}

Eigen::VectorXd PreferenceOf(const nlohmann::json& w) {
  if (w.is_number()) return Eigen::Vector2d(w.get<double>(), 1.0 - w.get<double>());
  Eigen::VectorXd v(static_cast<Eigen::Index>(w.size()));
  for (std::size_t k = 0; k < w.size(); ++k) v[static_cast<Eigen::Index>(k)] = w[k].get<double>();
  return v;
}

// The per-basis returns of a row's test preferences (empty for rows of schema 1).
std::vector<Eigen::VectorXd> ReturnsOf(const nlohmann::json& row) {
  std::vector<Eigen::VectorXd> out;
  for (const auto& p : row.at("per_w")) {
    if (!p.contains("V")) return {};
    out.push_back(PreferenceOf(p.at("V")));  // a list of numbers, read the same way
  }
  return out;
}
}  // namespace

std::string DisplayPreference(const std::string& w_train_json) {
  const nlohmann::json w = nlohmann::json::parse(w_train_json, nullptr, false);
  if (!w.is_array()) return w_train_json;
  std::string text;
  for (const auto& x : w) text += (text.empty() ? "" : "/") + RoundTripText(x.get<double>());
  return text;
}

Eigen::VectorXd HypervolumeReference(const std::vector<nlohmann::json>& group_rows) {
  std::vector<Eigen::VectorXd> points;
  for (const auto& r : group_rows)
    for (const auto& V : ReturnsOf(r)) points.push_back(V);
  return ReferenceBelow(points);
}

GroupKey GroupKeyOf(const nlohmann::json& row) {
  GroupKey key{WText(row.at("w_train")), row.at("pw").get<std::string>(), ""};
  if (row.contains("axes") && row.at("axes").is_object())
    for (const auto& [name, value] : row.at("axes").items())
      key.setting += (key.setting.empty() ? "" : ", ") + name + "=" +
                     (value.is_string() ? value.get<std::string>() : value.dump());
  return key;
}

std::string GroupTitle(const GroupKey& key) {
  return (key.setting.empty() ? "" : key.setting + ", ") + "w_train = " + DisplayPreference(key.w_train) +
         ", P(w) = " + key.pw;
}

std::map<GroupKey, std::vector<MethodStats>> Aggregate(const std::vector<nlohmann::json>& rows) {
  std::map<GroupKey, std::map<std::pair<std::string, double>, MethodStats>> groups;
  std::map<GroupKey, std::map<std::pair<std::string, double>, std::vector<std::vector<double>>>> per_w;
  std::map<GroupKey, std::vector<nlohmann::json>> group_rows;
  for (const auto& r : rows) group_rows[GroupKeyOf(r)].push_back(r);
  std::map<GroupKey, Eigen::VectorXd> references;
  for (const auto& [key, members] : group_rows) references[key] = HypervolumeReference(members);
  // EUM and hypervolume by seed index, sorted with the other stats below.
  std::map<GroupKey, std::map<std::pair<std::string, double>, std::vector<std::pair<int, double>>>> eum, hv,
      regret, worst, captured;
  for (const auto& r : rows) {
    const GroupKey key = GroupKeyOf(r);
    const std::string method = r.at("method");
    const double lambda = method == "rdf" ? r.at("lambda").get<double>() : 0.0;
    MethodStats& m = groups[key][{method, lambda}];
    m.method = method;
    m.lambda = lambda;
    m.J_train.values.push_back(r.at("J_train"));
    m.J_avg.values.push_back(r.at("J_avg"));
    if (r.contains("regions")) {
      const auto& regions = r.at("regions");
      m.J_avg_regions.resize(regions.size());
      m.region_pw.resize(regions.size());
      for (std::size_t k = 0; k < regions.size(); ++k) {
        m.J_avg_regions[k].values.push_back(regions[k].at("J_avg"));
        m.region_pw[k] = regions[k].at("pw").get<std::string>();
      }
    }
    m.seed_index.push_back(r.value("seed_index", 0));
    std::vector<double> js;
    m.w.clear();
    m.w_points.clear();
    for (const auto& p : r.at("per_w")) {
      m.w_points.push_back(PreferenceOf(p.at("w")));
      m.w.push_back(m.w_points.back()[0]);
      js.push_back(p.at("J"));
    }
    if (!m.w_points.empty()) m.num_bases = static_cast<int>(m.w_points.front().size());
    const std::vector<std::string> names = r.contains("basis_names") && r.at("basis_names").is_array()
                                               ? r.at("basis_names").get<std::vector<std::string>>()
                                               : std::vector<std::string>{};
    const bool first_row = m.J_avg.values.size() == 1;
    if (first_row)
      m.basis_names = names;
    else if (m.basis_names != names)
      m.basis_names.clear();
    if (static_cast<int>(m.basis_names.size()) != m.num_bases) m.basis_names.clear();
    const int seed = r.value("seed_index", 0);
    const auto returns = ReturnsOf(r);
    if (returns.empty() || !r.contains("EUM")) {
      ++m.rows_without_returns;
    } else {
      eum[key][{method, lambda}].emplace_back(seed, r.at("EUM").get<double>());
      if (returns.front().size() <= kMaxHypervolumeBases)
        hv[key][{method, lambda}].emplace_back(seed, Hypervolume(returns, references[key]));
    }
    if (r.contains("regret") && r.at("regret").is_object() && r.at("regret").contains("expected")) {
      const nlohmann::json& g = r.at("regret");
      regret[key][{method, lambda}].emplace_back(seed, g.at("expected").get<double>());
      worst[key][{method, lambda}].emplace_back(seed, g.at("worst").at("regret").get<double>());
      if (g.contains("captured") && g.at("captured").is_number())
        captured[key][{method, lambda}].emplace_back(seed, g.at("captured").get<double>());
    } else {
      ++m.rows_without_regret;
    }
    per_w[key][{method, lambda}].push_back(js);
  }
  std::map<GroupKey, std::vector<MethodStats>> out;
  for (auto& [key, methods] : groups) {
    for (auto& [id, m] : methods) {
      // Sort each method's seeds by seed index so paired differences line up.
      std::vector<std::size_t> order(m.seed_index.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(),
                [&seeds = m.seed_index](auto a, auto b) { return seeds[a] < seeds[b]; });
      MethodStats sorted = m;
      for (std::size_t i = 0; i < order.size(); ++i) {
        sorted.J_train.values[i] = m.J_train.values[order[i]];
        sorted.J_avg.values[i] = m.J_avg.values[order[i]];
        sorted.seed_index[i] = m.seed_index[order[i]];
        for (std::size_t k = 0; k < m.J_avg_regions.size(); ++k)
          if (order[i] < m.J_avg_regions[k].values.size())
            sorted.J_avg_regions[k].values[i] = m.J_avg_regions[k].values[order[i]];
      }
      const std::vector<std::pair<decltype(&eum), Stat*>> sources = {{&eum, &sorted.EUM},
                                                                     {&hv, &sorted.hypervolume},
                                                                     {&regret, &sorted.regret},
                                                                     {&worst, &sorted.worst_regret},
                                                                     {&captured, &sorted.captured}};
      for (const auto& [source, target] : sources) {
        auto values = (*source)[key][id];
        std::sort(values.begin(), values.end());
        target->values.clear();
        for (const auto& [seed, v] : values) target->values.push_back(v);
      }
      // Paired differences line regret up with seed_index: all rows or none.
      if (m.rows_without_regret > 0 || sorted.captured.values.size() != sorted.seed_index.size())
        sorted.captured.values.clear();
      if (m.rows_without_regret > 0) sorted.regret.values.clear(), sorted.worst_regret.values.clear();
      // Summed in seed order too: a floating-point sum in completion order differs in its
      // last bits from run to run (--jobs 2), and so would every figure drawn from it.
      const auto& curves = per_w[key][id];  // one per row, in the rows' order like m's stats
      sorted.J_at_w.assign(sorted.w.size(), 0.0);
      sorted.J_w.assign(sorted.w.size(), Stat{});
      for (std::size_t seed = 0; seed < order.size() && order[seed] < curves.size(); ++seed) {
        const auto& c = curves[order[seed]];
        for (std::size_t i = 0; i < c.size() && i < sorted.J_at_w.size(); ++i) {
          sorted.J_at_w[i] += c[i] / curves.size();
          sorted.J_w[i].values.push_back(c[i]);
        }
      }
      out[key].push_back(sorted);
    }
    std::sort(out[key].begin(), out[key].end(), [](const MethodStats& a, const MethodStats& b) {
      return std::make_pair(MethodOrder(a.method), a.lambda) <
             std::make_pair(MethodOrder(b.method), b.lambda);
    });
  }
  return out;
}

const MethodStats* Find(const std::vector<MethodStats>& group, const std::string& method) {
  for (const auto& m : group)
    if (m.method == method) return &m;
  return nullptr;
}

const MethodStats* BestRdf(const std::vector<MethodStats>& group) {
  const MethodStats* best = nullptr;
  for (const auto& m : group)
    if (m.method == "rdf" && (!best || m.J_avg.mean() > best->J_avg.mean())) best = &m;
  return best;
}

Stat PairedDifference(const MethodStats& a, const MethodStats& b, Stat MethodStats::*quantity) {
  Stat d;
  const Stat &x = a.*quantity, &y = b.*quantity;
  for (std::size_t i = 0; i < a.seed_index.size() && i < x.values.size(); ++i)
    for (std::size_t j = 0; j < b.seed_index.size() && j < y.values.size(); ++j)
      if (a.seed_index[i] == b.seed_index[j]) d.values.push_back(x.values[i] - y.values[j]);
  return d;
}

std::vector<DeltaPoint> DeltaCurve(const std::vector<MethodStats>& group) {
  const MethodStats* df = Find(group, "df");
  std::vector<DeltaPoint> out;
  if (!df) return out;
  for (const auto& m : group) {
    if (m.method != "rdf") continue;
    const Stat diff = PairedDifference(*df, m, &MethodStats::J_train);
    out.push_back({m.lambda, diff.mean(), diff.stderror(), m.J_avg.mean()});
  }
  return out;
}

}  // namespace rdfl
