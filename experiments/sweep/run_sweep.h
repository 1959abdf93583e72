#pragma once
// Runs the cells of a sweep that are not yet in its folder, `jobs` at a time, appending
// each finished cell at once. The folder holds manifest.json (the definition, checked
// on --resume), manifest.ini (a --config file that re-runs the sweep), results.jsonl and
// results.csv.
#include <string>

#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

struct SweepRunOptions {
  std::string out_dir;
  int jobs = 1;
  bool resume = false;
  int shard_index = 0;  // --shard I/N runs the cells with index % N == I
  int shard_count = 1;
  std::string manifest_ini;  // the flags of this run, written as manifest.ini
};

struct SweepSummary {
  int total = 0;    // cells in this shard
  int skipped = 0;  // already finished
  int ran = 0;
};

SweepSummary RunSweep(const SweepDefinition& definition, const SweepRunOptions& options);

std::string GitCommit();  // the commit rdfl was configured at

}  // namespace rdfl
