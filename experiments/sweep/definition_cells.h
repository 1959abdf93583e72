#pragma once
// The cells a manifest's definition enumerates, rebuilt from its JSON alone (no domain is
// built), with each cell's key computed exactly as EnumerateCells computes it. `plot`,
// `select-lambda` and `merge` check every row they read against these cells: a row of
// another sweep, a hand-edited row or one whose vectors have the wrong size is refused
// with one line naming the file, the line and the field, and completeness is the number of
// the definition's cells that have a row, never the number of lines.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rdfl {

struct DefinitionCell {
  std::string method;      // "mle", "df", "rdf", "true"
  nlohmann::json lambda;   // the λ of an RDF cell, null for the others (as rows write it)
  nlohmann::json w_train;  // as the definition (and the rows) write it
  std::string pw_spec;
  int pw_points = 0;
  std::string pw_rule;
  int seed_index = 0;
  std::uint64_t seed = 0;
  nlohmann::json axes;  // the variant's axis values; null without axes
  int bases = 2;        // K
  // The test preferences of the cell's P(w) (MakeQuadrature), which its per_w lists in order.
  std::vector<std::vector<double>> test_points;
  std::vector<std::string> eval_pw_specs;  // the regions, in order
};

// key -> cell. Throws InputError "WHERE: field 'definition.F' …" when a field the cells
// depend on is missing, of the wrong type or out of range (seeds < 1, an unknown method, a
// λ outside [0, 1e6], a preference off the simplex, a P(w) spec the grammar refuses, more
// than kMaxSweepCells cells).
std::map<std::string, DefinitionCell> DefinitionCells(const nlohmann::json& definition,
                                                      const std::string& where);

// Checks a row (already through ValidateSweepRow) against the cells: its key is one of
// them, its method, λ, w_train, P(w), seed index and axes are that cell's, per_w lists the
// cell's test preferences (each w with K entries, V with K entries), regions are the
// definition's, and every number the reports read is finite. `where` is "FILE:LINE".
void CheckRowAgainstCells(const nlohmann::json& row, const std::map<std::string, DefinitionCell>& cells,
                          const std::string& where);

// Reads DIR/manifest.json: its "definition" object. InputError naming the file when it is
// missing (`required`), not JSON, or has no definition object; null when absent and not
// required.
nlohmann::json ReadManifestDefinition(const std::string& dir, bool required);

}  // namespace rdfl
