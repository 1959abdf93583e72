#include "experiments/cli/front_output.h"

#include <filesystem>
#include <iomanip>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "core/stopwatch.h"
#include "experiments/io/json_io.h"
#include "experiments/method/mo_metrics.h"
#include "experiments/report/gnuplot.h"
#include "experiments/report/simplex_plot.h"

namespace rdfl::cli {

namespace {

nlohmann::json Vector(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

std::vector<Eigen::VectorXd> EntryValues(const ExactFront& front) {
  std::vector<Eigen::VectorXd> values;
  for (const CcsEntry& e : front.ccs.entries) values.push_back(e.value);
  return values;
}

}  // namespace

std::string TabularDomainNames() {
  std::string names;
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular))
    names += (names.empty() ? "" : ", ") + info.name;
  return names;
}

nlohmann::json FrontJson(const ExactFront& front, const Problem& truth, const std::string& domain,
                         const std::vector<std::string>& domain_options) {
  const CcsResult& ccs = front.ccs;
  const int K = truth.num_bases();
  nlohmann::json j;
  j["command"] = "front";
  j["domain"] = domain;
  j["domain_options"] = domain_options;
  j["bases"] = K;
  j["basis_names"] = truth.basis_names;
  j["gamma"] = truth.gamma;
  j["states"] = truth.num_states;
  j["actions"] = truth.num_actions;
  j["epsilon"] = ccs.epsilon;
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& e : ccs.entries) {
    nlohmann::json entry;
    entry["value"] = Vector(e.value);
    nlohmann::json corners = nlohmann::json::array();
    for (const auto& c : e.corners) corners.push_back(Vector(c));
    entry["corners"] = corners;
    if (K == 2) entry["w_interval"] = {e.w_low, e.w_high};
    entries.push_back(entry);
  }
  j["entries"] = entries;
  if (K == 2) {
    nlohmann::json breaks = nlohmann::json::array();
    for (std::size_t i = 1; i < ccs.entries.size(); ++i) breaks.push_back(ccs.entries[i].w_low);
    j["breakpoints"] = breaks;
  }
  nlohmann::json visited = nlohmann::json::array();
  for (const auto& v : ccs.visited)
    visited.push_back(
        {{"w", Vector(v.w)},
         {"surface", std::isfinite(v.surface) ? nlohmann::json(v.surface) : nlohmann::json(nullptr)},
         {"planner", v.planner},
         {"improved", v.improved}});
  j["corner_weights_visited"] = visited;
  j["planner_calls"] = ccs.planner_calls;
  j["policy_evaluations"] = front.policy_evaluations;
  j["policy_iteration_steps"] = front.policy_iteration_steps;
  j["max_bellman_residual"] = front.max_bellman_residual;
  j["seconds"] = ccs.seconds;
  return j;
}

nlohmann::json PoliciesJson(const ExactFront& front, const Problem& truth) {
  nlohmann::json entries = nlohmann::json::array();
  for (const auto& e : front.ccs.entries)
    entries.push_back({{"value", Vector(e.value)}, {"action", e.policy}});
  return {{"states", truth.num_states}, {"actions", truth.num_actions}, {"entries", entries}};
}

void PrintFrontTable(const ExactFront& front, const Problem& truth, const std::string& domain,
                     std::ostream& out) {
  const CcsResult& ccs = front.ccs;
  const int K = truth.num_bases();
  out << domain << ": exact CCS of the true MDP, " << ccs.entries.size() << " entries, K = " << K
      << ", gamma = " << truth.gamma << ", epsilon = " << ccs.epsilon << "\n";
  out << "  bases:";
  for (int k = 0; k < K; ++k) out << (k ? "; " : " ") << "V[" << k << "] " << truth.basis_names[k];
  out << "\n";
  out << std::setprecision(10);
  for (std::size_t i = 0; i < ccs.entries.size(); ++i) {
    const auto& e = ccs.entries[i];
    out << "  " << std::setw(3) << i + 1 << "  V = (";
    for (int k = 0; k < K; ++k) out << (k ? ", " : "") << e.value[k];
    out << ")";
    if (K == 2)
      out << "  optimal for w in [" << e.w_low << ", " << e.w_high << "]";
    else
      out << "  " << e.corners.size() << " corner weights";
    out << "\n";
  }
  out << "  planner calls " << ccs.planner_calls << " (corner weights visited " << ccs.visited.size()
      << "), policy evaluations " << front.policy_evaluations << ", " << ccs.seconds << " s\n";
}

FrontHypervolume CcsHypervolume(const ExactFront& front, const Eigen::VectorXd& reference) {
  const std::vector<Eigen::VectorXd> values = EntryValues(front);
  Stopwatch watch;
  FrontHypervolume hv;
  hv.value = Hypervolume(values, reference);
  hv.seconds = watch.Seconds();
  return hv;
}

Eigen::VectorXd DefaultHypervolumeReference(const ExactFront& front) {
  if (front.ccs.entries.empty()) throw NumericalError("front: the CCS has no entries");
  return ReferenceBelow(EntryValues(front));
}

Eigen::VectorXd ParseHypervolumeReference(const std::string& text, const Problem& truth) {
  const std::vector<std::string> parts = Split(text, '/');
  const int K = truth.num_bases();
  if (static_cast<int>(parts.size()) != K)
    throw InputError(Cat("--hv-reference: expected ", K,
                         " numbers separated by '/' (one per reward basis), got ", Quoted(text)));
  Eigen::VectorXd reference(K);
  for (int k = 0; k < K; ++k) reference[k] = ParseDouble(Trim(parts[k]), "--hv-reference");
  return reference;
}

nlohmann::json RenderFrontFigure(const ExactFront& front, const Problem& truth, const std::string& domain,
                                 const std::string& stem) {
  const CcsResult& ccs = front.ccs;
  const int K = truth.num_bases();
  const std::string name = std::filesystem::path(stem).filename().string() + ".png";
  if (K == 2) {
    Plot plot(Cat(domain, ": the envelope V*(w) = max over the CCS of w V1 + (1 - w) V0, ",
                  ccs.entries.size(), " pieces"),
              Cat("w (weight of ", truth.basis_names[0], ")"), "V*(w)");
    for (std::size_t i = 0; i < ccs.entries.size(); ++i) {
      const auto& e = ccs.entries[i];
      const auto at = [&](double w) { return w * e.value[0] + (1.0 - w) * e.value[1]; };
      Series s;
      s.name = Cat("entry ", i + 1, ": V = (", e.value[0], ", ", e.value[1], ")");
      s.x = {e.w_low, e.w_high};
      s.y = {at(e.w_low), at(e.w_high)};
      plot.series.push_back(s);
    }
    Series visited;
    visited.name = "corner weights visited (planner value)";
    visited.points_only = true;
    for (const auto& v : ccs.visited) {
      visited.x.push_back(v.w[0]);
      visited.y.push_back(v.planner);
    }
    plot.series.push_back(visited);
    RenderPlot(plot, stem);
    return name;
  }
  if (K == 3) {
    SimplexFigure figure;
    figure.title = Cat(domain, ": the simplex partitioned by CCS entry (", ccs.entries.size(), " entries)");
    figure.colour_label = "CCS entry (1-based)";
    constexpr int kSteps = 90;
    for (int a = 0; a <= kSteps; ++a)
      for (int b = 0; a + b <= kSteps; ++b) {
        Eigen::VectorXd w(3);
        w << a, b, kSteps - a - b;
        w /= kSteps;
        int best = 0;
        for (std::size_t i = 1; i < ccs.entries.size(); ++i)
          if (w.dot(ccs.entries[i].value) > w.dot(ccs.entries[best].value)) best = static_cast<int>(i);
        figure.w.push_back(w);
        figure.J.push_back(best + 1);
      }
    figure.colour_min = 1;
    figure.colour_max = std::max<double>(2, static_cast<double>(ccs.entries.size()));
    RenderSimplex(figure, stem);
    return name;
  }
  return nullptr;
}

}  // namespace rdfl::cli
