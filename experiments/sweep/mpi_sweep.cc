#include "experiments/sweep/mpi_sweep.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/error.h"
#include "experiments/sweep/progress.h"

namespace rdfl {

namespace {

// Messages between the ranks and rank 0.
constexpr int kTagReady = 1;   // rank -> 0, empty: the first request for a cell
constexpr int kTagRow = 2;     // rank -> 0, a finished row as JSON text; also asks for the next cell
constexpr int kTagAssign = 3;  // 0 -> rank, one int: the cell's position in EnumerateCells, or -1: stop

std::string HostName() {
  char name[MPI_MAX_PROCESSOR_NAME] = {};
  int length = 0;
  MPI_Get_processor_name(name, &length);
  return std::string(name, static_cast<std::size_t>(length));
}

// One line on stderr with the single-process tool's wording and exit status, then the
// whole job ends. `rank` >= 0 names the rank and its host (errors in a cell); -1 does
// not (rank 0's own checks, worded as without MPI). Never returns.
[[noreturn]] void AbortJob(int rank, std::exception_ptr error) {
  std::string kind = "internal error", message = "unknown exception";
  int code = 4;
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    kind = "error", message = e.what(), code = 2;
  } catch (const NumericalError& e) {
    kind = "numerical failure", message = e.what(), code = 3;
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
  }
  const std::string where = rank < 0 ? "" : Cat("MPI rank ", rank, " (", HostName(), "): ");
  std::fprintf(stderr, "rdfl sweep: %s: %s%s\n", kind.c_str(), where.c_str(), message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this is for the compiler
}

// Waits for a non-blocking operation by polling with short sleeps. Blocking MPI calls
// busy-wait, which on oversubscribed or shared nodes takes CPU from the ranks that are
// training cells; a rank waits for rank 0 at most a few milliseconds per cell.
void WaitLazily(MPI_Request* request) {
  for (;;) {
    int done = 0;
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

void BroadcastString(std::string* text) {
  unsigned long long size = text->size();
  MPI_Request request;
  MPI_Ibcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD, &request);
  WaitLazily(&request);
  text->resize(static_cast<std::size_t>(size));
  if (size == 0) return;
  MPI_Ibcast(text->data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD, &request);
  WaitLazily(&request);
}

// Rank 0: the coordinator (this thread) and one local worker (a second thread).
int Coordinate(const MpiSession& session, const MpiSweepCallbacks& callbacks) {
  SweepDefinition definition;
  SweepRunOptions options;
  SweepPlan plan;
  std::string text;  // the definition the other ranks must have parsed too; empty: --help only
  try {
    if (callbacks.prepare(&definition, &options)) {
      plan = PrepareSweep(definition, options);
      text = definition.ToJson().dump();
    }
  } catch (...) {
    AbortJob(-1, std::current_exception());
  }
  BroadcastString(&text);
  if (text.empty()) return 0;

  const std::vector<int>& todo = plan.todo;
  Progress progress("sweep", plan.summary.total, plan.summary.skipped);
  // The next cell to hand out: the next missing one that no other process on the folder
  // (another sweep, shard or MPI job) has claimed meanwhile; -1 when none is left.
  std::mutex next_mutex;
  std::size_t next = 0;
  std::atomic<int> ran{0};
  const auto claim_next = [&]() -> int {
    std::lock_guard<std::mutex> guard(next_mutex);
    while (next < todo.size()) {
      const int cell = todo[next++];
      if (plan.store->Claim(plan.cells[static_cast<std::size_t>(cell)].key)) return cell;
    }
    return -1;
  };
  std::atomic<bool> local_done{false}, local_failed{false};
  std::exception_ptr local_error;
  std::thread local([&] {
    try {
      for (int i; (i = claim_next()) >= 0;) {
        const SweepCell& c = plan.cells[static_cast<std::size_t>(i)];
        if (plan.store->Append(RunSweepCell(definition, c))) ++ran;
        progress.Tick(Cat(ToString(c.method), " cell ", c.index, " on rank 0"));
      }
    } catch (...) {
      local_error = std::current_exception();
      local_failed = true;
    }
    local_done = true;
  });

  std::vector<int> assigned(static_cast<std::size_t>(session.size()), -1);
  int active = session.size() - 1;  // ranks not yet told to stop
  try {
    while (active > 0 || !local_done) {
      if (local_failed) AbortJob(0, local_error);  // a cell of rank 0's own
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        continue;
      }
      const int source = status.MPI_SOURCE;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      std::string message(static_cast<std::size_t>(count), '\0');
      MPI_Recv(message.data(), count, MPI_CHAR, source, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      int& cell = assigned[static_cast<std::size_t>(source)];
      const SweepCell* finished = nullptr;
      nlohmann::json row;
      if (status.MPI_TAG == kTagRow) {
        row = nlohmann::json::parse(message);
        finished = &plan.cells.at(static_cast<std::size_t>(cell));
        if (row.value("key", "") != finished->key)
          throw std::runtime_error(Cat("MPI rank ", source, " sent a row for key ", row.value("key", "?"),
                                       " but was given cell ", finished->index, " (key ", finished->key,
                                       ")"));
      } else if (status.MPI_TAG != kTagReady) {
        throw std::runtime_error(Cat("unexpected MPI message tag ", status.MPI_TAG, " from rank ", source));
      }
      // The next cell first, so that the rank trains while rank 0 writes and fsyncs.
      cell = claim_next();
      if (cell < 0) --active;
      MPI_Send(&cell, 1, MPI_INT, source, kTagAssign, MPI_COMM_WORLD);
      if (finished != nullptr) {
        if (plan.store->Append(row)) ++ran;
        progress.Tick(Cat(ToString(finished->method), " cell ", finished->index, " on rank ", source));
      }
    }
  } catch (...) {
    AbortJob(-1, std::current_exception());  // writing a row, or a broken message
  }
  local.join();
  if (local_failed) AbortJob(0, local_error);
  progress.Finish();
  SweepSummary summary = plan.summary;
  summary.ran = ran;
  plan.store->Reload();
  for (int i : todo)
    if (plan.store->Has(plan.cells[static_cast<std::size_t>(i)].key)) ++summary.elsewhere;
  summary.elsewhere -= summary.ran;
  summary.running_elsewhere = static_cast<int>(todo.size()) - summary.ran - summary.elsewhere;
  callbacks.report(summary, session.size());
  return 0;
}

// Ranks 1 … R−1: ask for a cell, train it, send the row, ask again.
int Work(const MpiSession& session, const MpiSweepCallbacks& callbacks) {
  std::string expected;
  BroadcastString(&expected);
  if (expected.empty()) return 0;  // rank 0 only printed --help
  SweepDefinition definition;
  std::vector<SweepCell> cells;
  try {
    SweepRunOptions options;
    if (!callbacks.prepare(&definition, &options) || definition.ToJson().dump() != expected)
      throw InputError(
          "this rank parsed another sweep definition than rank 0 (a different rdfl build, plugin or "
          "RDFL_PLUGIN_PATH on this host?)");
    cells = EnumerateCells(definition);
  } catch (...) {
    AbortJob(session.rank(), std::current_exception());
  }
  MPI_Request request;
  MPI_Isend(nullptr, 0, MPI_CHAR, 0, kTagReady, MPI_COMM_WORLD, &request);
  WaitLazily(&request);
  for (;;) {
    int cell = -1;
    MPI_Irecv(&cell, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, &request);
    WaitLazily(&request);
    if (cell < 0) return 0;
    std::string row;
    try {
      row = RunSweepCell(definition, cells.at(static_cast<std::size_t>(cell))).dump();
    } catch (...) {
      AbortJob(session.rank(), std::current_exception());
    }
    MPI_Isend(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, kTagRow, MPI_COMM_WORLD, &request);
    WaitLazily(&request);
  }
}

}  // namespace

bool StartedByMpiLauncher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (provided < MPI_THREAD_FUNNELED && size_ > 1) {
    std::fprintf(stderr,
                 "rdfl sweep: internal error: the MPI library does not support MPI_THREAD_FUNNELED\n");
    MPI_Abort(MPI_COMM_WORLD, 4);
  }
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int RunSweepOverMpi(const MpiSession& session, const MpiSweepCallbacks& callbacks) {
  return session.rank() == 0 ? Coordinate(session, callbacks) : Work(session, callbacks);
}

}  // namespace rdfl
