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
// The hypervolume of the CCS's value vectors above `reference` (mo_metrics.h), and its time.
struct FrontHypervolume {
  double value = 0.0;
  double seconds = 0.0;
};
FrontHypervolume CcsHypervolume(const ExactFront& front, const Eigen::VectorXd& reference);
// Per basis: the lowest CCS entry minus a tenth of the entries' range (1 when the range is
// 0), so that every entry dominates it (the rule `rdfl plot` uses for a sweep's group).
Eigen::VectorXd DefaultHypervolumeReference(const ExactFront& front);
// "R1/R2/..." with one finite number per reward basis; InputError naming --hv-reference.
Eigen::VectorXd ParseHypervolumeReference(const std::string& text, const Problem& truth);
// The registered tabular domains, "a, b, c".
std::string TabularDomainNames();

}  // namespace rdfl::cli
