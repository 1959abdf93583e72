#pragma once
// The "regret" object of train, evaluate, compare and sweep rows (docs/cli.md "Regret"),
// and its one-line summary for the text outputs.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "experiments/method/regret.h"

namespace rdfl {

nlohmann::json ToJson(const RegretReport& r);

// The object for a row whose returns are over `pw`'s quadrature (MakeQuadrature(pw,
// &w_train), the rule of its J(avg)); nullopt for an LQR domain, whose rows carry no key.
// A NumericalError of the regret (the exact CCS could not be computed) becomes
// {"available": false, "reason": …}: the row's returns stand without it.
std::optional<nlohmann::json> RegretJson(const DecisionDomain& domain,
                                         const std::optional<Eigen::VectorXd>& theta, const PwOptions& pw,
                                         const Preference& w_train, const EvaluationOptions& evaluation);
// The same over a given quadrature; `pw` null when its nodes are the distribution (--w).
std::optional<nlohmann::json> RegretJson(const DecisionDomain& domain,
                                         const std::optional<Eigen::VectorXd>& theta,
                                         const Quadrature& quadrature, const PwOptions* pw,
                                         const EvaluationOptions& evaluation);

// "E[regret] = 0.0123 (exact 0.0121), worst 0.081 at w = 0.61, captured 97.1 %".
std::string RegretSummary(const nlohmann::json& regret);

}  // namespace rdfl
