#pragma once
// `rdfl sweep` over MPI ranks (docs/distributed.md). Built only when CMake found MPI
// (RDFL_HAVE_MPI); this header does not include mpi.h.
//
// Rank 0 is the coordinator and the only writer: it parses the command line, checks
// the manifest (the --resume rules of the single-process sweep), opens the results
// store and lists the missing cells, then hands out cell indices one at a time to the
// ranks that ask (dynamic load balancing: a rank asks again as soon as its cell is
// done). Rank 0 also computes cells itself, on a second thread; its main thread only
// polls for messages (MPI_Iprobe, then a 1 ms sleep), so it costs almost no CPU. The
// other ranks train their cells and send each finished row to rank 0 as JSON text;
// rank 0 appends it through ResultsStore (one write + fsync per row), exactly as the
// single-process sweep does. Within a cell, --threads threads share the preference grid.
//
// Errors on any rank print one line on stderr ("rdfl sweep: error: MPI rank 2 (host):
// …", the exit status of the single-process tool: 2 input, 3 numerical, 4 internal)
// and end the whole job with MPI_Abort; rows already written stay, and --resume finishes
// the rest.
#include <functional>

#include "experiments/sweep/run_sweep.h"

namespace rdfl {

// True when an MPI launcher started this process: mpirun/mpiexec of Open MPI
// (OMPI_COMM_WORLD_SIZE), a PMIx launcher such as `srun --mpi=pmix` (PMIX_RANK), or a
// PMI-1/2 launcher such as MPICH's hydra or `srun --mpi=pmi2` (PMI_RANK / PMI_SIZE).
// rdfl never initialises MPI otherwise, so a plain `rdfl sweep` is the single-process
// tool, untouched.
bool StartedByMpiLauncher();

// MPI_Init_thread (MPI_THREAD_FUNNELED: only the main thread calls MPI) on
// construction, MPI_Finalize on destruction.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// What a rank needs to take part: `prepare` fills the definition and the run options
// from the command line and returns false if it only printed --help. It runs on rank 0
// first and on the other ranks only after rank 0 has checked the manifest, so a bad
// flag is reported once. `report` prints the summary on rank 0.
struct MpiSweepCallbacks {
  std::function<bool(SweepDefinition*, SweepRunOptions*)> prepare;
  std::function<void(const SweepSummary&, int ranks)> report;
};

// Runs the sweep over session.size() >= 2 ranks; returns the exit status (0) on every
// rank, or does not return (MPI_Abort) after an error on any rank.
int RunSweepOverMpi(const MpiSession& session, const MpiSweepCallbacks& callbacks);

}  // namespace rdfl
