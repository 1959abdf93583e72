#pragma once
// The figures of `rdfl reproduce` (docs/figures), each from the rows of its sweep, each
// returning the Markdown that shows it in docs/results.md and listing itself in
// docs/figures/figures.md. Styles, bands and legends follow experiments/report (one style
// per method, mean ± s.e. bands, paired RDF − DF intervals wherever the two are compared).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/report/aggregate.h"

namespace rdfl {

// FIGURES is the folder (docs/figures); each figure is FIGURES/STEM.{png,svg,gp}.

// Paper Figs 2, 4, 8: the deployed return against w of `methods` (one group), for a table.
std::string ReturnsFigure(const std::vector<const MethodStats*>& methods, const GroupKey& key,
                          const std::string& title, const std::string& command, const std::string& figures,
                          const std::string& stem);

// Paper Fig 5: histogram of each method's percentile within the range of all methods'
// returns at each w and seed (RDF: the λ with the best mean J(avg)). Bars, per method.
std::string PercentileFigure(const std::vector<nlohmann::json>& rows, const std::string& figures);

// Paper Fig 3: the toy's J(w_train) and J(avg) of the policy planned with c, the set of
// c maximising J(w_train) shaded, on a grid of c from 0.5 to 6 in steps of `c_step`;
// fills `json` with the numbers the text quotes.
std::string NonIdentifiabilityFigure(const std::string& figures, nlohmann::json* json, double c_step = 0.05);

// Paper Figs 6, 7 (top), 10: J(w_train) and J(avg) against λ, the paired RDF − DF, and δ(λ).
std::string LambdaFigures(const std::vector<nlohmann::json>& rows, const std::string& figures);

// Paper Fig 7 (bottom), Fig 11: DF and RDF per variant (P(w) spec, or number of quadrature
// points if `by_points`) as categories, with the paired RDF − DF per variant below.
std::string VariantFigure(const std::vector<nlohmann::json>& rows, const std::string& figures,
                          const std::string& stem, const std::string& title, const std::string& xlabel,
                          bool by_points);

}  // namespace rdfl
