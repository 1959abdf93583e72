// Where outputs go, run as a new user would: every writer creates its parent folders, a
// config file's out is relative to the file, a missing folder is called missing, and an
// interrupted sweep says how to finish.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "experiments/sweep/results_store.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::CheckOneLineInputError;
using test::RunCommand;
using test::RunRdfl;

namespace {

const std::string kSix =
    "sweep --domain slippery-ring --methods df,mle --seeds 3 --iterations 2 --restarts 1 ";

bool Exists(const std::string& path) { return RunCommand("test -e '" + path + "'").status == 0; }

}  // namespace

TEST_CASE("every command that writes creates the parent folders of its output") {
  const std::string root = test::Scratch("paths_test");
  RunCommand("rm -rf " + root);
  const std::string train = "--domain toy --iterations 2 --restarts 1 ";
  const std::vector<std::pair<std::string, std::string>> writers = {
      {"train " + train + "--method mle --out " + root + "/a/b/train.json", root + "/a/b/train.json"},
      {"compare " + train + "--methods mle --out " + root + "/c/d/compare.json", root + "/c/d/compare.json"},
      {kSix + "--out " + root + "/e/f/sweep", root + "/e/f/sweep/results.jsonl"},
      {"export --domain toy --out " + root + "/g/h/export", root + "/g/h/export/problem.json"},
      {"plot " + root + "/e/f/sweep", root + "/e/f/sweep/plots/figures.md"},
  };
  for (const auto& [command, file] : writers) {
    CAPTURE(command);
    const auto r = RunRdfl(command);
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK(Exists(file));
  }
  // A temporary of the same output left by a killed run (a PID above pid_max) is removed
  // by the next write; one of a live process (this test's) is kept.
  const std::string out = root + "/a/b/train.json";
  RunCommand(Cat("touch ", out, ".tmp.9999991.0 ", out, ".tmp.", ::getpid(), ".0"));
  REQUIRE(RunRdfl(writers.front().first).status == 0);
  CHECK(!Exists(out + ".tmp.9999991.0"));
  CHECK(Exists(Cat(out, ".tmp.", ::getpid(), ".0")));
  // A path through a file is one line, exit 2.
  RunCommand("touch " + root + "/file");
  CheckOneLineInputError(RunRdfl("train " + train + "--method mle --out " + root + "/file/x.json"),
                         "'" + root + "/file' exists but is not a folder");
  CheckOneLineInputError(RunRdfl(kSix + "--out " + root + "/file/sweep"),
                         "'" + root + "/file' exists but is not a folder");
  RunCommand("rm -rf " + root);
}

TEST_CASE("sweep --config DIR/manifest.ini --resume works from any working folder") {
  const std::string root = test::Scratch("paths_test_config");
  RunCommand("rm -rf " + root + " && mkdir -p " + root + "/elsewhere");
  REQUIRE(RunCommand("cd " + root + " && " + RDFL_BINARY + " " + kSix + "--out runs/toy").status == 0);
  for (const std::string& cwd : {root + "/elsewhere", std::string("/"), root + "/runs/toy"}) {
    for (const std::string& config : {root + "/runs/toy/manifest.ini", std::string("manifest.ini")}) {
      if (config == "manifest.ini" && cwd != root + "/runs/toy") continue;
      CAPTURE(cwd);
      CAPTURE(config);
      const auto r =
          RunCommand("cd " + cwd + " && " + RDFL_BINARY + " sweep --config " + config + " --resume");
      INFO(r.err);
      CHECK(r.status == 0);
      CHECK(r.out.find("6 already done, 0 run now") != std::string::npos);
    }
  }
  const auto relative = RunCommand("cd " + root + "/elsewhere && " + RDFL_BINARY +
                                   " sweep --config ../runs/toy/manifest.ini --resume");
  CHECK(relative.out.find("6 already done, 0 run now") != std::string::npos);
  // A flag on the command line stays relative to the working folder.
  const auto flag = RunCommand("cd " + root + " && " + RDFL_BINARY +
                               " sweep --config runs/toy/manifest.ini --resume --out runs/toy");
  CHECK(flag.out.find("6 already done, 0 run now") != std::string::npos);
  CHECK(!Exists(root + "/elsewhere/results.jsonl"));
  RunCommand("rm -rf " + root);
}

TEST_CASE("plot and select-lambda name a missing folder as missing") {
  for (const std::string& command : {std::string("plot"), std::string("select-lambda")}) {
    CAPTURE(command);
    const std::string extra = command == "plot" ? "" : " --delta 1";
    CheckOneLineInputError(RunRdfl(command + " /tmp/rdfl_paths_test_no_such_folder" + extra),
                           "'/tmp/rdfl_paths_test_no_such_folder': no such folder");
    CheckOneLineInputError(RunRdfl(command + " /tmp" + extra),
                           "'/tmp' holds no sweep results (no results.jsonl)");
  }
}

TEST_CASE("sweep: SIGINT and SIGTERM print the cells done and the resume command, which finishes the sweep") {
  const std::string dir = test::Scratch("paths_test_interrupt");
  const std::string sweep =
      "sweep --domain slippery-ring --methods df,rdf,mle --lambda 0,1,10 --seeds 8 --iterations 3 "
      "--restarts 1 --jobs 1 --out " +
      dir;
  for (const auto& [signal, status] : {std::pair<std::string, int>{"INT", 130}, {"TERM", 143}}) {
    CAPTURE(signal);
    RunCommand("rm -rf " + dir);
    // Start, wait for the first rows, interrupt.
    RunCommand(Cat("(", RDFL_BINARY, " ", sweep, " 2> ", dir, ".err & pid=$!; for i in $(seq 600); do ",
                   "[ -s ", dir, "/results.jsonl ] && break; sleep 0.05; done; kill -", signal,
                   " $pid; wait $pid; echo $? > ", dir, ".rc)"));
    std::ifstream rc(dir + ".rc"), err_file(dir + ".err");
    int code = -1;
    rc >> code;
    std::stringstream err;
    err << err_file.rdbuf();
    INFO(err.str());
    CHECK(code == status);
    const std::string text = err.str();
    const std::string line = text.substr(text.rfind("rdfl sweep: interrupted"));
    CHECK(line.find("rdfl sweep: interrupted by SIG" + signal + " after ") == 0);
    const std::size_t rows = ResultsStore::ReadRows(dir).size();
    CHECK(rows < 40);
    // The count is read when the signal lands; a row whose write had just ended may
    // not be counted yet.
    const std::size_t after = line.find(" after ") + 7;
    const int said = std::stoi(line.substr(after));
    CHECK((said == static_cast<int>(rows) || said + 1 == static_cast<int>(rows)));
    CHECK(line.find(Cat(" of 40 cells (finished rows are kept in ", dir, "); resume with: ")) !=
          std::string::npos);
    CHECK(std::count(line.begin(), line.end(), '\n') == 1);
    // The printed command, run as printed, finishes the sweep.
    const std::string resume =
        line.substr(line.find("resume with: ") + 13, line.find('\n') - line.find("resume with: ") - 13);
    const auto resumed = RunCommand("cd / && " + resume);
    INFO(resumed.err);
    CHECK(resumed.status == 0);
    CHECK(resumed.out.find(Cat(rows, " already done, ", 40 - rows, " run now")) != std::string::npos);
    CHECK(ResultsStore::ReadRows(dir).size() == 40);
  }
  RunCommand("rm -rf " + dir + " " + dir + ".err " + dir + ".rc");
}
