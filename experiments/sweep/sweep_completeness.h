#pragma once
// How much of a sweep a folder holds: the cells its manifest defines against the rows in
// results.jsonl, for `plot`, `select-lambda` and `merge` to say what is missing (an
// unfinished sweep, a shard folder, a merge that lacks a shard).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rdfl {

struct SweepCompleteness {
  int total = 0;     // cells of the definition
  int finished = 0;  // rows
  int missing() const { return total > finished ? total - finished : 0; }
};

// Reads DIR/manifest.json and checks every row of DIR/results.jsonl (`rows`, in file order)
// against the cells of its definition (definition_cells.h): InputError naming the file, the
// line and the field for a row of another sweep, a repeated cell or a row whose values do
// not fit its cell, and naming the manifest's field for a definition that cannot be read.
// `finished` counts the definition's cells that have a row, never more than `total`.
SweepCompleteness CompletenessOf(const std::string& dir, const std::vector<nlohmann::json>& rows);

// "12 of 16 cells are finished, 4 missing" (for a note on stderr), or "" when none is missing.
std::string MissingCellsNote(const SweepCompleteness& c);

}  // namespace rdfl
