#pragma once
// compare's second table: each method's regret against V*(w), the exact CCS of the true MDP
// (experiments/method/regret.h), per P(w) region — the expectation, the worst case over the
// region's support and the fraction of the achievable return captured — and RDF − DF.
#include <nlohmann/json.hpp>
#include <ostream>

namespace rdfl::cli {

// `results`: compare's "results" array (each with "method" and "regions", whose entries
// may hold "regret"). Prints nothing when no region has a regret (LQR domains).
void PrintRegretTable(const nlohmann::json& results, std::ostream& out);

}  // namespace rdfl::cli
