// rdfl merge OUT SHARD_DIR...: a sweep's shard folders merged into one (docs/sweeps.md).
#include <iostream>

#include "core/error.h"
#include "experiments/cli/commands.h"
#include "experiments/sweep/merge_shards.h"

namespace rdfl::cli {

int RunMerge(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl merge: merge the folders of one sweep's shards into a new sweep folder (one manifest, every cell "
      "once)");
  std::vector<std::string> folders;
  desc.add_options()("folders", po::value(&folders)->composing(),
                     "OUT, then the shard folders; also positional (repeatable)");
  po::positional_options_description pos;
  pos.add("folders", -1);
  po::variables_map vm;
  if (!Parse("merge", "OUT SHARD_DIR...", desc, args, &vm, &pos)) return 0;
  if (folders.size() < 2)
    throw InputError("merge: expected OUT and at least one shard folder: rdfl merge OUT SHARD_DIR...");
  const std::string out = folders.front();
  const MergeSummary s = MergeShards(out, std::vector<std::string>(folders.begin() + 1, folders.end()));
  std::cout << "merge " << out << ": " << s.cells.finished << " cells from " << s.shards << " folders";
  if (s.duplicates > 0) std::cout << " (" << s.duplicates << " found twice, kept once)";
  if (const std::string missing = MissingCellsNote(s.cells); !missing.empty())
    std::cout << "; " << missing << " (`rdfl sweep --config " << out << "/manifest.ini --resume` runs them)";
  std::cout << "\n";
  return 0;
}

}  // namespace rdfl::cli
