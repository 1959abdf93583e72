#pragma once
// Runs the cells of a sweep that are not yet in its folder, `jobs` at a time, appending
// each finished cell at once. The folder holds manifest.json (the definition, checked
// on --resume), manifest.ini (a --config file that re-runs the sweep), results.jsonl and
// results.csv.
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/io/version.h"
#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

struct SweepRunOptions {
  std::string out_dir;
  int jobs = 1;
  bool resume = false;
  int shard_index = 0;  // --shard I/N runs the cells with index % N == I
  int shard_count = 1;
  std::string manifest_ini;  // the flags of this run, written as manifest.ini
  // If set, the cells of this shard finished so far (by any process), updated as cells
  // finish (for the interrupt message of `rdfl sweep`).
  std::atomic<int>* cells_done = nullptr;
  // A sweep folder joined by another process is resumed: --resume, or any --shard
  // (shards of a Slurm array start at once into one folder; docs/sweeps.md).
  bool joins_existing() const { return resume || shard_count > 1; }
};

struct SweepSummary {
  int total = 0;              // cells in this shard
  int skipped = 0;            // already finished
  int ran = 0;                // computed by this process (or MPI job)
  int elsewhere = 0;          // finished meanwhile by other processes on the same folder
  int running_elsewhere = 0;  // still being computed by other live processes at the end
};

SweepSummary RunSweep(const SweepDefinition& definition, const SweepRunOptions& options);

// The two halves of RunSweep, for runners that schedule cells themselves (the MPI
// runner, experiments/sweep/mpi_sweep.h). PrepareSweep validates the options and the
// domain, writes or checks the manifest (--resume rules), opens the results store and
// lists the cells of this shard that are not in it yet. A runner claims each cell
// through plan.store->Claim before computing it (ResultsStore: many processes may work
// on one folder), and counts what it ran in summary.ran. RunSweepCell trains one cell and
// returns its results.jsonl row; it touches no file, so it may run on any process.
struct SweepPlan {
  std::vector<SweepCell> cells;  // every cell, canonical order
  std::vector<int> todo;         // indices into cells: this shard's missing cells
  SweepSummary summary;          // total and skipped filled in
  std::unique_ptr<ResultsStore> store;
};
SweepPlan PrepareSweep(const SweepDefinition& definition, const SweepRunOptions& options);
nlohmann::json RunSweepCell(const SweepDefinition& definition, const SweepCell& cell);

}  // namespace rdfl
