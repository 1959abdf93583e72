#pragma once
// What `rdfl front` writes: the JSON document, the policies file, the text table and the
// figure (K = 2: the envelope V*(w) with its pieces; K = 3: the simplex coloured by entry).
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "core/problem.h"
#include "solvers/exact_front.h"

namespace rdfl::cli {

nlohmann::json FrontJson(const ExactFront& front, const Problem& truth, const std::string& domain,
                         const std::vector<std::string>& domain_options);
// {"entries": [{"value": [...], "action": [one per state]}, ...]} in the order of FrontJson.
nlohmann::json PoliciesJson(const ExactFront& front, const Problem& truth);
void PrintFrontTable(const ExactFront& front, const Problem& truth, const std::string& domain,
                     std::ostream& out);
// Renders STEM.{gp,png,svg} for K = 2 and 3 and returns "STEM.png"'s file name; null for K ≥ 4.
nlohmann::json RenderFrontFigure(const ExactFront& front, const Problem& truth, const std::string& domain,
                                 const std::string& stem);
// The registered tabular domains, "a, b, c".
std::string TabularDomainNames();

}  // namespace rdfl::cli
