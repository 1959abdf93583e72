#pragma once
// Runs the cells of a sweep that are not yet in its folder, `jobs` at a time, appending
// each finished cell at once. The folder holds manifest.json (the definition, checked
// on --resume), manifest.ini (a --config file that re-runs the sweep), results.jsonl and
// results.csv.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_definition.h"
#include "experiments/version.h"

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

// The two halves of RunSweep, for runners that schedule cells themselves (the MPI
// runner, experiments/sweep/mpi_sweep.h). PrepareSweep validates the options and the
// domain, writes or checks the manifest (--resume rules), opens the results store and
// lists the cells of this shard that are not in it yet. RunSweepCell trains one cell and
// returns its results.jsonl row; it touches no file, so it may run on any process.
struct SweepPlan {
  std::vector<SweepCell> cells;     // every cell, canonical order
  std::vector<int> todo;            // indices into cells: this shard's missing cells
  SweepSummary summary;             // total and skipped filled in
  std::unique_ptr<ResultsStore> store;
};
SweepPlan PrepareSweep(const SweepDefinition& definition, const SweepRunOptions& options);
nlohmann::json RunSweepCell(const SweepDefinition& definition, const SweepCell& cell);


}  // namespace rdfl
