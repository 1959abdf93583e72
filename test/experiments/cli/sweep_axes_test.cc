// Sweep axes over any train flag or domain option, several domains in one sweep, --dry-run,
// `rdfl merge` of shard folders, and the missing-cell counts of plot and select-lambda.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "experiments/cli/sweep_axes.h"
#include "experiments/sweep/flat_row.h"
#include "experiments/sweep/results_store.h"
#include "test/test_util.h"

using namespace rdfl;
using test::Exists;
using test::ReadText;
using test::RunCommand;
using test::RunRdfl;

namespace {

// Tiny cells: two Adam iterations, one restart, three test preferences.
const std::string kTiny = "--iterations 2 --restarts 1 --pw-points 3 --jobs 2 ";

}  // namespace

TEST_CASE("sweep --axis: each flag class is parsed and validated by its own flag before any cell runs") {
  const std::string out = test::Scratch("axes_refused");
  RunCommand("rm -rf " + out);
  const std::string sweep = "sweep --methods df " + kTiny + "--out " + out + " ";
  // One bad value of each kind of flag: a number out of its range, a non-integer count, an
  // enum, an on/off switch, a domain option, a range with no count. Each is one line naming the
  // axis and the value, with the flag's own accepted values.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"--axis tau=0.5,5000", "--axis tau=5000: --tau"},
      {"--axis learning-rate=0.1,-1", "--axis learning-rate=-1: --learning-rate: must be in (0, "},
      {"--axis dual-steps=2,x", "--axis dual-steps=x: --dual-steps"},
      {"--axis planner=newton,bogus", "--axis planner=bogus:"},
      {"--axis reuse=on,maybe", "--axis reuse=maybe: --reuse: expected on or off"},
      {"--axis policy=soft,best", "--axis policy=best:"},
      {"--axis domain.spacing=0.5,-2", "--axis domain.spacing=-2:"},
      {"--axis domain.nonsense=1", "--axis domain.nonsense=1:"},
      {"--axis tau=0.1:0.2:0", "--axis tau: range '0.1:0.2:0' needs LO:HI:N"},
      {"--axis tau=0.1,0.1", "--axis tau: '0.1' is given twice"},
      {"--axis tau=0.5,0.50", "are the same settings"},
      {"--axis tau=0.5 --tau 1", "--axis tau: --tau is given too"},
      {"--axis lambda=1,2 --lambda 3", "--axis lambda: --lambda is given too"},
      {"--axis taux=1", "--axis: unknown setting 'taux'; sweepable: "},
      // The value at fault is named, whichever axis holds it; a combination that cannot be
      // built (an option one of the domains lacks) is named by all its values.
      {"--axis tau=0.5,1 --axis learning-rate=-1,0.1", "--axis learning-rate=-1: --learning-rate"},
      {"--domain toy,slippery-ring --axis domain.spacing=0.5",
       "--axis (domain=slippery-ring, domain.spacing=0.5): --domain-option: domain 'slippery-ring' has no "
       "option 'spacing'"},
      {"--axis tau", "--axis: expected NAME=V1,V2"},
      {"--domain slippery-ring,nonexistent", "--axis domain=nonexistent:"},
  };
  for (const auto& [flags, needle] : bad) {
    CAPTURE(flags);
    const std::string domain = flags.find("--domain") == std::string::npos ? "--domain toy " : "";
    test::CheckOneLineInputError(RunRdfl(sweep + domain + flags), needle);
    CHECK(!Exists(out));  // refused before the folder was made
  }
  // The unknown-axis line lists every sweepable flag, the train flags included.
  const auto unknown = RunRdfl(sweep + "--domain toy --axis taux=1");
  for (const auto& flag : cli::SweepableFlags()) CHECK(unknown.err.find(flag) != std::string::npos);
}

TEST_CASE("sweep --axis: every sweepable flag refuses a value that is not its kind, naming the axis") {
  // Every flag of `rdfl train` that --axis takes (the list is read from the train flags, so a
  // new flag is covered here without an edit), given "@@", is one line naming the axis.
  const auto flags = cli::SweepableFlags();
  CHECK(flags.size() > 20);
  for (const auto& flag : flags) {
    if (flag == "domain.KEY") continue;
    CAPTURE(flag);
    test::CheckOneLineInputError(RunRdfl("sweep --domain toy --dry-run --axis " + flag + "=@@"),
                                 "--axis " + flag + "=@@: ");
  }
}

TEST_CASE("sweep --dry-run: the cells of several axes and domains, counted and listed, nothing written") {
  const std::string out = test::Scratch("axes_dry");
  RunCommand("rm -rf " + out);
  // 2 domains × 2 τ × 3 learning rates (a range) × (df + 2 λ of rdf) × 2 seeds.
  const auto r = RunRdfl(
      "sweep --domain toy,slippery-ring --axis tau=0.5,1 --axis learning-rate=0.05:0.15:3 "
      "--methods df,rdf --lambda 0.5,2 --seeds 2 --dry-run --out " +
      out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const int cells = 2 * 2 * 3 * (1 + 2) * 2;
  CHECK(r.out.find(Cat("sweep --dry-run: ", cells, " cells (12 axis combinations)")) != std::string::npos);
  CHECK(r.out.find("cell 0 ") != std::string::npos);
  CHECK(r.out.find("cell 9 ") != std::string::npos);
  CHECK(r.out.find("cell 10 ") == std::string::npos);
  CHECK(r.out.find(Cat("and ", cells - 10, " more")) != std::string::npos);
  CHECK(r.out.find("domain=toy learning-rate=0.05 tau=0.5 method=df") != std::string::npos);
  CHECK(!Exists(out));
  // A shard's dry run lists that shard's cells.
  const auto shard = RunRdfl(
      "sweep --domain toy,slippery-ring --axis tau=0.5,1 --methods df --seeds 3 "
      "--dry-run --shard 1/4");
  CHECK(shard.out.find("sweep --dry-run: 3 cells in shard 1/4") != std::string::npos);
  // Without axes the count is the five-axis product.
  const auto plain = RunRdfl("sweep --domain toy --methods df,mle --seeds 3 --dry-run");
  CHECK(plain.out.find("sweep --dry-run: 6 cells;") != std::string::npos);
}

TEST_CASE(
    "sweep --axis: every combination runs with its settings, rows carry the axes, resume and "
    "a changed axis") {
  const std::string dir = test::Scratch("axes_run");
  RunCommand("rm -rf " + dir);
  const std::string sweep =
      "sweep --domain toy,slippery-ring --axis tau=0.5,1 --methods df,mle --seeds 2 " + kTiny;
  const auto r = RunRdfl(sweep + "--out " + dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto rows = ResultsStore::ReadRows(dir);
  REQUIRE(rows.size() == 2 * 2 * 2 * 2);
  std::set<std::string> keys, combos;
  for (const auto& row : rows) {
    keys.insert(row["key"]);
    const std::string tau = row["axes"]["tau"];
    combos.insert(row["domain"].get<std::string>() + "/" + tau);
    CHECK(row["axes"]["domain"] == row["domain"]);
    CHECK(row["shared"]["tau"].get<double>() == std::stod(tau));  // the cell ran with its τ
  }
  CHECK(keys.size() == rows.size());
  CHECK(combos == std::set<std::string>{"toy/0.5", "toy/1", "slippery-ring/0.5", "slippery-ring/1"});
  // Every swept setting is a results.csv column.
  const std::string header =
      ReadText(dir + "/results.csv").substr(0, ReadText(dir + "/results.csv").find('\n'));
  const auto columns = ParseCsvHeader(header);
  for (const char* c : {"axes.tau", "axes.domain", "domain", "shared.tau"})
    CHECK(std::find(columns.begin(), columns.end(), c) != columns.end());
  // The manifest re-runs it; a resume with an axis changed is refused with the difference.
  const auto rerun = RunRdfl("sweep --config " + dir + "/manifest.ini --resume");
  INFO(rerun.err);
  CHECK(rerun.out.find("16 already done, 0 run now") != std::string::npos);
  const auto changed =
      RunRdfl("sweep --domain toy,slippery-ring --axis tau=0.5,2 --methods df,mle --seeds 2 " + kTiny +
              "--resume --out " + dir);
  test::CheckOneLineInputError(changed, "--resume: the sweep's definition has changed");
  CHECK(
      changed.err.find(R"(axes: [{"name":"domain","values":["toy","slippery-ring"]},{"name":"tau","values":)"
                       R"(["0.5","1"]}] -> )") != std::string::npos);
  CHECK(changed.err.find("variants/domain=toy,tau=2: (absent) -> {…}") != std::string::npos);
  // plot and select-lambda group by the axis values.
  const auto plot = RunRdfl("plot " + dir);
  INFO(plot.err);
  if (RunCommand("command -v gnuplot").status == 0) {
    CHECK(plot.out.find("plot: 4 group(s) of 16 cells") != std::string::npos);
    CHECK(ReadText(dir + "/plots/metrics.md").find("## domain=slippery-ring, tau=0.5, w_train") !=
          std::string::npos);
  }
  RunCommand("rm -rf " + dir);
}

TEST_CASE(
    "merge: shard folders into one; different definitions and conflicting duplicates refused; "
    "missing cells counted") {
  const std::string whole = test::Scratch("merge_whole"), a = test::Scratch("merge_a"),
                    b = test::Scratch("merge_b"), out = test::Scratch("merge_out"),
                    other = test::Scratch("merge_other"), bad = test::Scratch("merge_bad");
  RunCommand(Cat("rm -rf ", whole, " ", a, " ", b, " ", a, "_copy ", out, " ", other, " ", bad));
  const std::string sweep =
      "sweep --domain toy --axis domain.spacing=0.5,1 --methods df,rdf --lambda 0.5,2 " + kTiny;
  REQUIRE(RunRdfl(sweep + "--out " + whole).status == 0);
  REQUIRE(RunRdfl(sweep + "--shard 0/2 --out " + a).status == 0);
  REQUIRE(RunRdfl(sweep + "--shard 1/2 --out " + b).status == 0);
  // An incomplete sweep: plot and select-lambda say how many cells are missing, and still work.
  const auto partial = RunRdfl("select-lambda " + a + " --delta 1000");
  CHECK(partial.err.find("select-lambda: " + a + ": 3 of 6 cells are finished, 3 missing") !=
        std::string::npos);
  if (RunCommand("command -v gnuplot").status == 0) {
    const auto plot = RunRdfl("plot " + a);
    CHECK(plot.status == 0);
    CHECK(plot.err.find("plot: " + a + ": 3 of 6 cells are finished, 3 missing") != std::string::npos);
  }
  // The two shards (and a copy of one, whose rows are the same) merge into the whole sweep.
  RunCommand(Cat("cp -r ", a, " ", a, "_copy"));
  const auto merged = RunRdfl(Cat("merge ", out, " ", a, " ", b, " ", a, "_copy"));
  INFO(merged.err);
  REQUIRE(merged.status == 0);
  CHECK(merged.out.find("6 cells from 3 folders (3 found twice, kept once)") != std::string::npos);
  CHECK(test::SweepRowNumbers(out) == test::SweepRowNumbers(whole));
  CHECK(ReadText(out + "/manifest.ini").rfind("# rdfl sweep --config " + out + "/manifest.ini", 0) == 0);
  const auto complete = RunRdfl("select-lambda " + out + " --delta 1000");
  CHECK(complete.err.find("missing") == std::string::npos);
  CHECK(RunRdfl("sweep --config " + out + "/manifest.ini --resume").out.find("6 already done, 0 run now") !=
        std::string::npos);
  // Only one shard: merged, with the missing cells said.
  RunCommand("rm -rf " + out);
  CHECK(RunRdfl(Cat("merge ", out, " ", a)).out.find("3 of 6 cells are finished, 3 missing") !=
        std::string::npos);
  // A shard of another sweep is refused, naming both folders and the difference.
  REQUIRE(RunRdfl("sweep --domain toy --axis domain.spacing=0.5,1 --methods df,rdf --lambda 0.5,3 " + kTiny +
                  "--shard 1/2 --out " + other)
              .status == 0);
  RunCommand("rm -rf " + out);
  const auto different = RunRdfl(Cat("merge ", out, " ", a, " ", other));
  test::CheckOneLineInputError(different,
                               Cat("merge: '", a, "' and '", other, "' are shards of different sweeps ("));
  CHECK(different.err.find("lambdas") != std::string::npos);
  CHECK(!Exists(out));
  // The same cell with other results (an edited row) is refused, naming the cell and the field.
  RunCommand(Cat("cp -r ", a, " ", bad));
  RunCommand(Cat("sed -i '1s/\"J_avg\":[-0-9.e+]*/\"J_avg\":12345/' ", bad, "/results.jsonl"));
  const auto conflict = RunRdfl(Cat("merge ", out, " ", a, " ", bad));
  test::CheckOneLineInputError(conflict, "with different results (field 'J_avg')");
  CHECK(!Exists(out));
  // A non-empty output folder is refused.
  test::CheckOneLineInputError(RunRdfl(Cat("merge ", b, " ", a)), "is not empty");
  RunCommand(Cat("rm -rf ", whole, " ", a, " ", b, " ", a, "_copy ", out, " ", other, " ", bad));
}
