// rdfl sweep under mpirun (experiments/sweep/mpi_sweep.h): rows equal to the
// single-process sweep cell for cell, kill + resume with another rank count, and errors
// that end the job with one line instead of a hang. Built only when CMake found MPI;
// RDFL_MPIEXEC is FindMPI's MPIEXEC_EXECUTABLE.
#include <doctest/doctest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/sweep/results_store.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunCommand;
using test::RunRdfl;

namespace {

// Under ./setup.sh --sanitize the ranks keep AddressSanitizer but not LeakSanitizer:
// Open MPI keeps process-lifetime allocations past MPI_Finalize, in dlopen'ed components
// whose stacks the fast unwinder cannot name, so they cannot be suppressed selectively.
#ifdef RDFL_SANITIZED
constexpr const char* kRankEnvironment = " -x ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ";
#else
constexpr const char* kRankEnvironment = " ";
#endif

// `timeout` so that a hang fails the test instead of stalling ctest.
std::string Mpirun(int ranks, const std::string& mpi_flags = "") {
  return Cat("timeout -s KILL 120 ", RDFL_MPIEXEC, " -n ", ranks, " --oversubscribe --allow-run-as-root",
             kRankEnvironment, mpi_flags, " ", RDFL_BINARY, " ");
}

// key -> the whole row except its wall time.
std::map<std::string, std::string> Rows(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (nlohmann::json row : ResultsStore::ReadRows(dir)) {
    const std::string key = row["key"];
    CHECK_MESSAGE(out.count(key) == 0, "cell ", key, " appears twice");
    row.erase("wall_seconds");
    out[key] = row.dump();
  }
  return out;
}

// (1 + 2 + 1) × 2 × seeds cells of different cost (MLE is cheap, RDF with 5 preference
// points is not).
std::string Sweep(int seeds, int iterations = 4) {
  return Cat("sweep --domain toy --methods df,rdf,mle --lambda 0,1 --pw uniform:0.5:1 --pw uniform:0.75:1 ",
             "--pw-points 5 --seeds ", seeds, " --iterations ", iterations, " --restarts 1 ");
}
const std::string kSweep = Sweep(2);

int CountLines(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE(
    "mpi sweep: 3 ranks write the single-process rows, cell for cell, and --resume rules as without MPI" *
    doctest::test_suite("end_to_end")) {
  const std::string single = test::Scratch("mpi_test_single"), mpi = test::Scratch("mpi_test_three");
  RunCommand("rm -rf " + single + " " + mpi);
  REQUIRE(RunRdfl(kSweep + "--jobs 1 --out " + single).status == 0);
  const auto reference = Rows(single);
  REQUIRE(reference.size() == 16);

  // Ranks × threads: --threads 2 splits each cell's preference grid; the rows are the same.
  const auto run = RunCommand(Mpirun(3) + kSweep + "--threads 2 --out " + mpi);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.find("16 cells, 0 already done, 16 run now (3 MPI ranks)") != std::string::npos);
  CHECK(CountLines(run.out, "sweep " + mpi) == 1);  // one summary, from rank 0
  CHECK(Rows(mpi) == reference);
  CHECK(std::stoi(RunCommand("wc -l < " + mpi + "/results.csv").out) == 17);
  // Every rank took part: the progress lines name the rank that ran each cell.
  for (const char* rank : {"on rank 0)", "on rank 1)", "on rank 2)"})
    CHECK(run.err.find(rank) != std::string::npos);

  // An existing sweep is not overwritten without --resume: one line from rank 0, exit 2.
  const auto again = RunCommand(Mpirun(3) + kSweep + "--out " + mpi);
  CHECK(again.status == 2);
  CHECK(CountLines(again.err, "add --resume") == 1);
  // With --resume (and another rank count) nothing is left to do.
  const auto resumed = RunCommand(Mpirun(2) + kSweep + "--resume --out " + mpi);
  INFO(resumed.err);
  CHECK(resumed.status == 0);
  CHECK(resumed.out.find("16 already done, 0 run now (2 MPI ranks)") != std::string::npos);
  // A changed definition is refused on rank 0 with the differences.
  const auto changed = RunCommand(Mpirun(2) + Sweep(2, 5) + "--resume --out " + mpi);
  CHECK(changed.status == 2);
  CHECK(CountLines(changed.err, "shared/iterations: 4 -> 5") == 1);
  // Under MPI every rank runs one cell at a time.
  const auto jobs = RunCommand(Mpirun(2) + kSweep + "--jobs 2 --resume --out " + mpi);
  CHECK(jobs.status == 2);
  CHECK(jobs.err.find("rdfl sweep: error: --jobs: under MPI every rank runs one cell at a time") !=
        std::string::npos);
  RunCommand("rm -rf " + single + " " + mpi);
}

TEST_CASE(
    "mpi sweep: killed midway with SIGKILL and resumed on another rank count, every cell once and equal" *
    doctest::test_suite("end_to_end")) {
  const std::string single = test::Scratch("mpi_test_ref"), dir = test::Scratch("mpi_test_killed");
  RunCommand("rm -rf " + single + " " + dir);
  // Twice the cells of the first test (4 seeds), so that a kill lands midway.
  const std::string sweep = Sweep(4);
  REQUIRE(RunRdfl(sweep + "--jobs 1 --out " + single).status == 0);
  const auto reference = Rows(single);
  REQUIRE(reference.size() == 32);

  // Start on 3 ranks; once results.jsonl holds a row, SIGKILL mpirun and every rank at
  // once (test/kill_when_rows.sh) and wait until none is left.
  const std::string script = Cat("bash ", RDFL_TEST_SOURCE_DIR, "/kill_when_rows.sh ", dir,
                                 "/results.jsonl 1 ", Mpirun(3), sweep, "--out ", dir);
  REQUIRE(RunCommand(script).status == 0);
  const std::size_t survived = ResultsStore::ReadRows(dir).size();
  MESSAGE("cells finished before SIGKILL: ", survived, " of 32");
  REQUIRE(survived >= 1);
  REQUIRE(survived < 32);

  const auto resumed = RunCommand(Mpirun(2) + sweep + "--resume --out " + dir);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(resumed.out.find(Cat("32 cells, ", survived, " already done, ", 32 - survived,
                             " run now (2 MPI ranks)")) != std::string::npos);
  CHECK(Rows(dir) == reference);
  CHECK(std::stoi(RunCommand("wc -l < " + dir + "/results.jsonl").out) == 32);
  RunCommand("rm -rf " + single + " " + dir);
}

TEST_CASE(
    "mpi sweep: a cell that fails on a worker rank or on rank 0 ends the job with one line and exit status "
    "3") {
  // The fixture domain's MLE fit throws a NumericalError on the rank named by
  // RDFL_FIXTURE_FAIL_RANK only (test/fixtures/plugin_fixtures.cc), so every other rank's cells
  // succeed: the failure is a worker's (rank 2) or rank 0's own compute thread's.
  const std::string dir = test::Scratch("mpi_test_fail");
  for (const char* rank : {"2", "0"}) {
    CAPTURE(rank);
    RunCommand("rm -rf " + dir);
    const auto run =
        RunCommand(Cat("RDFL_FIXTURE_FAIL_RANK=", rank, " ", Mpirun(3, "-x RDFL_FIXTURE_FAIL_RANK"),
                       "--plugin ", RDFL_PLUGIN_FIXTURE_bad_models, " sweep --domain tiny-fails-on-rank ",
                       "--methods mle --seeds 12 --out ", dir));
    INFO(run.err);
    CHECK(run.status ==
          3);  // the single-process tool's status for a numerical failure; the hang guard gives 137
    CHECK(CountLines(run.err, "rdfl sweep: numerical failure: ") == 1);
    CHECK(run.err.find(Cat("rdfl sweep: numerical failure: MPI rank ", rank, " (")) != std::string::npos);
    CHECK(run.err.find("fixture: the MLE fit fails on MPI rank " + std::string(rank)) != std::string::npos);
    // What was written before the abort is whole rows, from the ranks that did not fail.
    const auto rows = ResultsStore::ReadRows(dir);
    CHECK(rows.size() < 12);
  }
  RunCommand("rm -rf " + dir);
}

TEST_CASE("mpi sweep: an MPI job and a single-process sweep on one folder at once compute every cell once" *
          doctest::test_suite("end_to_end")) {
  const std::string single = test::Scratch("mpi_test_ref2"), dir = test::Scratch("mpi_test_shared");
  RunCommand("rm -rf " + single + " " + dir);
  REQUIRE(RunRdfl(kSweep + "--jobs 1 --out " + single).status == 0);
  const auto reference = Rows(single);
  REQUIRE(reference.size() == 16);
  // Rank 0 claims each cell it hands out, as a single-process sweep does (ResultsStore).
  const auto run =
      RunCommand(Cat("(", Mpirun(2), kSweep, "--resume --out ", dir, " > ", dir, ".mpi 2>&1) & sleep 0.2; ",
                     RDFL_BINARY, " ", kSweep, "--resume --jobs 1 --out ", dir, " 2>/dev/null; wait"));
  INFO(RunCommand("cat " + dir + ".mpi").out);
  CHECK(run.status == 0);
  CHECK(Rows(dir) == reference);
  CHECK(std::stoi(RunCommand("wc -l < " + dir + "/results.jsonl").out) == 16);
  RunCommand("rm -rf " + single + " " + dir + " " + dir + ".mpi");
}

TEST_CASE("mpi sweep: a sweep with --axis and several --domain writes the single-process rows") {
  const std::string single = test::Scratch("mpi_axes_single"), mpi = test::Scratch("mpi_axes_two");
  RunCommand("rm -rf " + single + " " + mpi);
  const std::string sweep =
      "sweep --domain toy,slippery-ring --axis tau=0.5,1 --methods df,mle --iterations 2 --restarts 1 "
      "--pw-points 3 ";
  REQUIRE(RunRdfl(sweep + "--jobs 1 --out " + single).status == 0);
  const auto reference = Rows(single);
  REQUIRE(reference.size() == 8);
  const auto run = RunCommand(Mpirun(2) + sweep + "--out " + mpi);
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.find("8 cells, 0 already done, 8 run now (2 MPI ranks)") != std::string::npos);
  CHECK(Rows(mpi) == reference);
  RunCommand("rm -rf " + single + " " + mpi);
}
