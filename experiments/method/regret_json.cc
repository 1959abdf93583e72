#include "experiments/method/regret_json.h"

#include <sstream>

#include "core/error.h"
#include "experiments/io/json_io.h"

namespace rdfl {

namespace {

nlohmann::json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json ToJson(const RegretReport& r) {
  const WorstRegret& worst = r.worst;
  return {{"available", true},
          {"reference", r.reference},
          {"ccs_entries", r.ccs_entries},
          {"ccs_epsilon", r.ccs_epsilon},
          {"evaluated_in", "true MDP (exact)"},
          {"simulated_headline", r.simulated_headline},
          {"per_w", r.per_w},
          {"J_exact", r.J_exact},
          {"expected", r.expected},
          {"J_avg_exact", r.J_avg_exact},
          {"V_star_avg", r.V_star_avg},
          {"expected_exact", OrNull(r.expected_exact)},
          {"quadrature_error", OrNull(r.quadrature_error)},
          {"V_star_exact", OrNull(r.V_star_exact)},
          {"V_star_reference_error", OrNull(r.V_star_reference_error)},
          {"V_star_quadrature_error", OrNull(r.V_star_quadrature_error)},
          {"V_star_integral",
           r.V_star_integral.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.V_star_integral)},
          {"worst",
           {{"regret", worst.regret},
            {"w", PreferenceJson(worst.w)},
            {"sampled", worst.sampled},
            {"method", worst.method},
            {"probes", worst.probes},
            {"budget_reached", worst.budget_reached}}},
          {"captured", OrNull(r.captured)},
          {"uniform_random_avg", OrNull(r.uniform_random_avg)},
          {"soft_optimal_avg", OrNull(r.soft_optimal_avg)},
          {"soft_gap", OrNull(r.soft_gap)}};  // no wall time: two runs of a sweep cell must agree
}

std::optional<nlohmann::json> RegretJson(const DecisionDomain& domain,
                                         const std::optional<Eigen::VectorXd>& theta, const PwOptions& pw,
                                         const Preference& w_train, const EvaluationOptions& evaluation) {
  return RegretJson(domain, theta, MakeQuadrature(pw, &w_train), &pw, evaluation);
}

std::optional<nlohmann::json> RegretJson(const DecisionDomain& domain,
                                         const std::optional<Eigen::VectorXd>& theta,
                                         const Quadrature& quadrature, const PwOptions* pw,
                                         const EvaluationOptions& evaluation) {
  try {
    const std::optional<RegretReport> report = EvaluateRegret(domain, theta, quadrature, pw, evaluation);
    if (!report) return std::nullopt;
    return ToJson(*report);
  } catch (const NumericalError& e) {
    // The row's returns stand without it: say why there is no regret instead of failing them.
    return nlohmann::json{{"available", false}, {"reason", e.what()}};
  }
}

std::string RegretSummary(const nlohmann::json& r) {
  if (!r.value("available", false))
    return "regret: unavailable (" + r.value("reason", std::string("?")) + ")";
  std::ostringstream out;
  out.precision(4);
  out << "E[regret] = " << r.at("expected").get<double>();
  if (r.at("expected_exact").is_number()) out << " (exact " << r.at("expected_exact").get<double>() << ")";
  const nlohmann::json& worst = r.at("worst");
  out << ", worst " << worst.at("regret").get<double>() << " at w = ";
  if (worst.at("w").is_number())
    out << worst.at("w").get<double>();
  else
    out << worst.at("w").dump();
  if (r.at("captured").is_number()) out << ", captured " << 100.0 * r.at("captured").get<double>() << " %";
  if (r.at("soft_gap").is_number()) out << ", soft-optimal gap " << r.at("soft_gap").get<double>();
  return out.str();
}

}  // namespace rdfl
