#include "experiments/sweep/sweep_completeness.h"

#include <fstream>

#include "core/error.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

SweepCompleteness CompletenessOf(const std::string& dir, int rows) {
  SweepCompleteness c;
  c.finished = rows;
  const std::string path = dir + "/manifest.json";
  std::ifstream in(path);
  if (!in) return c;
  try {
    c.total = CountCells(nlohmann::json::parse(in).at("definition"));
  } catch (const nlohmann::json::exception&) {
    throw InputError(Cat(path, ": not a valid manifest (its definition cannot be read)"));
  }
  return c;
}

std::string MissingCellsNote(const SweepCompleteness& c) {
  if (c.missing() == 0) return "";
  return Cat(c.finished, " of ", c.total, " cells are finished, ", c.missing(), " missing");
}

}  // namespace rdfl
