#pragma once
// `rdfl merge OUT SHARD_DIR...`: the folders of a sweep's shards (or of runs of the same
// sweep on several machines) merged into one sweep folder, as if one process had run
// them: one manifest, every cell's row once. Shards of different definitions are refused
// (one line naming both folders and the first differences), and so is a cell found in two
// shards with different results; the same cell with the same results is kept once.
#include <string>
#include <vector>

#include "experiments/sweep/sweep_completeness.h"

namespace rdfl {

struct MergeSummary {
  int shards = 0;
  int duplicates = 0;  // rows found in more than one shard (with the same results), kept once
  SweepCompleteness cells;
};

// `out` must be new or empty. Throws InputError naming the folder, file or cell at fault,
// before writing anything.
MergeSummary MergeShards(const std::string& out, const std::vector<std::string>& shards);

}  // namespace rdfl
