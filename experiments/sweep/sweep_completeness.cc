#include "experiments/sweep/sweep_completeness.h"

#include <set>

#include "core/error.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/results_store.h"

namespace rdfl {

SweepCompleteness CompletenessOf(const std::string& dir, const std::vector<nlohmann::json>& rows) {
  const nlohmann::json definition = ReadManifestDefinition(dir, /*required=*/true);
  const auto cells = DefinitionCells(definition, dir + "/manifest.json");
  const std::string path = dir + "/" + ResultsStore::kJsonl;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string where = Cat(path, ":", i + 1);
    CheckRowAgainstCells(rows[i], cells, where);
    if (!seen.insert(rows[i].at("key").get<std::string>()).second)
      throw InputError(Cat(where, ": cell ", rows[i].at("key").get<std::string>(),
                           " appears twice; remove one of its lines"));
  }
  SweepCompleteness c;
  c.total = static_cast<int>(cells.size());
  c.finished = static_cast<int>(seen.size());  // every row is a distinct cell of the definition
  return c;
}

std::string MissingCellsNote(const SweepCompleteness& c) {
  if (c.missing() == 0) return "";
  return Cat(c.finished, " of ", c.total, " cells are finished, ", c.missing(), " missing");
}

}  // namespace rdfl
