#pragma once
// How much of a sweep a folder holds: the cells its manifest defines against the rows in
// results.jsonl, for `plot`, `select-lambda` and `merge` to say what is missing (an
// unfinished sweep, a shard folder, a merge that lacks a shard).
#include <nlohmann/json.hpp>
#include <string>

namespace rdfl {

struct SweepCompleteness {
  int total = 0;     // cells of the definition (CountCells); 0 when the folder has no manifest
  int finished = 0;  // rows
  int missing() const { return total > finished ? total - finished : 0; }
};

// Reads DIR/manifest.json (if present); InputError naming the file if it is not a manifest.
SweepCompleteness CompletenessOf(const std::string& dir, int rows);

// "12 of 16 cells are finished, 4 missing" (for a note on stderr), or "" when none is missing.
std::string MissingCellsNote(const SweepCompleteness& c);

}  // namespace rdfl
