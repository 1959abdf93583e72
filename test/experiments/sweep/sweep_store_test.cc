// The sweep folder under misuse: many processes writing one folder at once, rows that
// are not rows, folders that are not sweeps, repeated axis values, inputs whose content
// changed under the same name, and temporaries left by killed runs.
#include <doctest/doctest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/sweep/results_store.h"
#include "experiments/sweep/sweep_definition.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::CheckOneLineInputError;
using test::RunCommand;
using test::RunRdfl;

namespace {

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// 40 cheap cells: (df + 3 rdf + mle) × 8 seeds.
const std::string kForty =
    "sweep --domain slippery-ring --methods df,rdf,mle --lambda 0,1,10 --seeds 8 --iterations 3 --restarts "
    "1 ";
// 6 cheap cells.
const std::string kSix =
    "sweep --domain slippery-ring --methods df,mle --seeds 3 --iterations 2 --restarts 1 ";

}  // namespace

TEST_CASE(
    "sweep: 2 and 3 concurrent shards, identical sweeps and a resume beside a sweep: every cell exactly "
    "once" *
    doctest::test_suite("end_to_end")) {
  const std::string ref = test::Scratch("store_test_ref"), dir = test::Scratch("store_test_many");
  RunCommand("rm -rf " + ref + " " + dir);
  REQUIRE(RunRdfl(kForty + "--jobs 1 --out " + ref).status == 0);
  const auto reference = test::SweepRowNumbers(ref);
  REQUIRE(reference.size() == 40);
  // Each scenario: the extra flags of every process started at once on one folder.
  const std::vector<std::vector<std::string>> scenarios = {
      {"--shard 0/2 --resume", "--shard 1/2 --resume"},
      {"--shard 0/3", "--shard 1/3", "--shard 2/3"},  // shards join a folder without --resume
      {"--resume", "--resume"},                       // two identical sweeps
      {"--jobs 2", "--resume --jobs 2"},              // a resume beside a running sweep (once it has begun)
  };
  int runs = 0;
  for (int repeat = 0; repeat < 3; ++repeat)
    for (const auto& flags : scenarios) {
      CAPTURE(repeat);
      CAPTURE(flags.size());
      RunCommand("rm -rf " + dir);
      std::string script;
      for (std::size_t p = 0; p < flags.size(); ++p) {
        // A sweep without --resume (or --shard) must be the one that starts the folder.
        if (p > 0 && flags[0].find("--resume") == std::string::npos &&
            flags[0].find("--shard") == std::string::npos)
          script += Cat("while [ ! -e ", dir, "/manifest.json ]; do sleep 0.01; done; ");
        script += Cat("(", RDFL_BINARY, " ", kForty, flags[p], " --out ", dir, " > ", dir, ".out", p, " 2> ",
                      dir, ".err", p, "; echo $? > ", dir, ".rc", p, ") & ", p == 0 ? "sleep 0.05; " : "");
      }
      RunCommand(script + "wait");
      int ran = 0;
      for (std::size_t p = 0; p < flags.size(); ++p) {
        INFO(flags[p], ": ", test::ReadText(Cat(dir, ".err", p)));
        CHECK(std::stoi(test::ReadText(Cat(dir, ".rc", p))) == 0);
        const std::string out = test::ReadText(Cat(dir, ".out", p));
        const auto at = out.find(" run now");
        REQUIRE(at != std::string::npos);
        ran += std::stoi(out.substr(out.rfind(' ', at - 1) + 1));
        ++runs;
      }
      CHECK(ran == 40);  // no cell computed twice
      CHECK(test::SweepRowNumbers(dir) == reference);
      CHECK(std::stoi(RunCommand("wc -l < " + dir + "/results.jsonl").out) == 40);
      CHECK(std::stoi(RunCommand("wc -l < " + dir + "/results.csv").out) == 41);
      CHECK(RunCommand("ls " + dir + "/.claims | wc -l").out == "0\n");  // every process removed its claims
    }
  MESSAGE(runs, " rdfl processes in ", 3 * scenarios.size(), " concurrent runs of 40 cells");
  RunCommand("rm -rf " + ref + " " + dir + " " + dir + ".out* " + dir + ".err* " + dir + ".rc*");
}

TEST_CASE(
    "sweep rows are validated on read: a bad or foreign row is named by file and line, exit 2 everywhere") {
  const std::string dir = test::Scratch("store_test_rows");
  RunCommand("rm -rf " + dir);
  REQUIRE(RunRdfl(kSix + "--out " + dir).status == 0);
  const std::string jsonl = dir + "/results.jsonl", good = test::ReadText(jsonl);
  const nlohmann::json first = nlohmann::json::parse(good.substr(0, good.find('\n')));
  nlohmann::json foreign = first, wrong_type = first, no_per_w = first;
  foreign["key"] = "0123456789abcdef";
  wrong_type["J_avg"] = "high";
  no_per_w.erase("per_w");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"({"key":"zzz"})", "results.jsonl:7: field 'key' must be 16 hexadecimal digits"},
      {"[1, 2]", "results.jsonl:7: a row must be a JSON object"},
      {"not json", "results.jsonl:7: not valid JSON"},
      {wrong_type.dump(), "results.jsonl:7: field 'J_avg' must be a number"},
      {no_per_w.dump(), "results.jsonl:7: field 'per_w' is missing"},
  };
  for (const auto& [line, needle] : bad) {
    CAPTURE(line);
    Write(jsonl, good + line + "\n");
    CheckOneLineInputError(RunRdfl(kSix + "--resume --out " + dir), needle);
    CheckOneLineInputError(RunRdfl("plot " + dir), needle);
    CheckOneLineInputError(RunRdfl("select-lambda " + dir + " --delta 1"), needle);
  }
  // A well-formed row of another sweep: resume refuses it (plot cannot know).
  Write(jsonl, good + foreign.dump() + "\n");
  CheckOneLineInputError(RunRdfl(kSix + "--resume --out " + dir),
                         "results.jsonl:7: cell 0123456789abcdef is not a cell of this sweep");
  // The same cell twice.
  Write(jsonl, good + first.dump() + "\n");
  CheckOneLineInputError(RunRdfl(kSix + "--resume --out " + dir),
                         "results.jsonl:7: cell " + first["key"].get<std::string>() + " appears twice");
  // The refusals touched nothing.
  CHECK(test::ReadText(jsonl) == good + first.dump() + "\n");
  RunCommand("rm -rf " + dir);
}

TEST_CASE(
    "sweep --out: a non-empty folder that is not a sweep, or results without a manifest, is refused "
    "untouched") {
  const std::string dir = test::Scratch("store_test_notsweep");
  RunCommand("rm -rf " + dir + " && mkdir -p " + dir);
  Write(dir + "/results.csv", "my,own,data\n");
  for (const char* resume : {"", "--resume "}) {
    CheckOneLineInputError(RunRdfl(kSix + resume + "--out " + dir),
                           "is not empty and holds no sweep (it has 'results.csv')");
    CHECK(test::ReadText(dir + "/results.csv") == "my,own,data\n");
    CHECK(RunCommand("ls " + dir).out == "results.csv\n");
  }
  // A sweep whose manifest was deleted: its rows are of unknown origin.
  RunCommand("rm -rf " + dir);
  REQUIRE(RunRdfl(kSix + "--out " + dir).status == 0);
  const std::string rows = test::ReadText(dir + "/results.jsonl");
  RunCommand("rm " + dir + "/manifest.json");
  const std::string other =
      "sweep --domain slippery-ring --methods df,mle --seeds 3 --iterations 3 --restarts 1 ";
  CheckOneLineInputError(RunRdfl(other + "--resume --out " + dir),
                         "holds results.jsonl but no manifest.json");
  CHECK(test::ReadText(dir + "/results.jsonl") == rows);
  // An empty folder, or one holding only what a killed start leaves, becomes a sweep.
  RunCommand("rm -rf " + dir + " && mkdir -p " + dir + " && touch " + dir + "/.lock " + dir +
             "/manifest.json.tmp.12.0");
  CHECK(RunRdfl(kSix + "--out " + dir).status == 0);
  RunCommand("rm -rf " + dir);
}

TEST_CASE("sweep: a repeated value on any axis is refused before the first cell") {
  const std::string dir = test::Scratch("store_test_repeat");
  const std::string base = "sweep --domain toy --iterations 2 --restarts 1 --out " + dir + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--methods df,rdf --lambda 0,1,0", "--lambda: 0 is given twice (values 1 and 3)"},
      {"--methods df,rdf --lambda 1,1.0", "--lambda: 1 is given twice"},
      {"--methods df,df", "--methods: 'df' is given twice"},
      {"--methods df --pw uniform:0.5:1 --pw uniform:0.5:1",
       "--pw: 'uniform:0.5:1' is given twice (values 1 and 2)"},
      {"--methods df --pw uniform:0.5:1 --pw uniform:0.50:1.0",
       "--pw: 'uniform:0.5:1' and 'uniform:0.50:1.0' are the same P(w)"},
      {"--methods df --w-train 0.5,0.50", "--w-train: 0.5 is given twice"},
      {"--methods df --eval-pw uniform:0:1 --eval-pw uniform:0:1", "--eval-pw: 'uniform:0:1' is given twice"},
  };
  for (const auto& [flags, needle] : cases) {
    CAPTURE(flags);
    RunCommand("rm -rf " + dir);
    CheckOneLineInputError(RunRdfl(base + flags), needle);
    CHECK(RunCommand("test -e " + dir).status != 0);  // refused before anything was written
  }
}

TEST_CASE(
    "sweep --resume keys file-domain and plugin cells by content: an edited file or a rebuilt plugin is "
    "refused") {
  const std::string mdp = test::Scratch("store_test_mdp"), dir = test::Scratch("store_test_inputs");
  RunCommand("rm -rf " + mdp + " " + dir + " && mkdir -p " + mdp);
  Write(mdp + "/problem.json", R"({"n": 3, "m": 2, "gamma": 0.9, "tau": 0.3, "terminates": "any"})");
  Write(mdp + "/P_true.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 9\n"
        "1 1 0.9\n2 2 0.7\n2 1 0.2\n3 2 0.9\n4 3 0.7\n4 2 0.2\n5 3 0.9\n6 1 0.7\n6 3 0.2\n");
  Write(mdp + "/K_0.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 6\n1 1 0.95\n2 2 0.95\n3 2 0.95\n"
        "4 3 0.95\n5 3 0.95\n6 1 0.95\n");
  Write(mdp + "/K_1.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 6\n1 2 0.95\n2 1 0.95\n3 3 0.95\n"
        "4 2 0.95\n5 1 0.95\n6 3 0.95\n");
  const std::string rewards =
      "%%MatrixMarket matrix array real general\n6 2\n0\n0\n0\n0\n1\n1\n0.5\n0\n0.5\n0\n0.5\n0\n";
  Write(mdp + "/rewards.mtx", rewards);
  Write(mdp + "/d0.mtx", "%%MatrixMarket matrix array real general\n3 1\n1\n0\n0\n");
  const std::string sweep = "sweep --domain file --domain-option dir=" + mdp +
                            " --methods df,mle --seeds 2 --iterations 2 --restarts 1 --out " + dir;
  REQUIRE(RunRdfl(sweep).status == 0);
  CHECK(RunRdfl(sweep + " --resume").out.find("4 already done, 0 run now") != std::string::npos);
  // The same name, another content: refused, naming the file; then the original again resumes.
  Write(mdp + "/rewards.mtx", rewards.substr(0, rewards.size() - 2) + "7\n");
  const auto edited = RunRdfl(sweep + " --resume");
  CheckOneLineInputError(edited, "inputs/options/dir/rewards.mtx: \"fnv1a64:");
  Write(mdp + "/rewards.mtx", rewards);
  CHECK(RunRdfl(sweep + " --resume").status == 0);

  // A plugin rebuilt under the same path (here: the same library with one more byte).
  const std::string plugin = test::Scratch("store_test_plugin.so"),
                    pdir = test::Scratch("store_test_plugin_sweep");
  RunCommand(Cat("rm -rf ", pdir, " && cp ", RDFL_PLUGIN_WINDY_CORRIDOR, " ", plugin));
  const std::string psweep = "--plugin " + plugin +
                             " sweep --domain windy-corridor --methods mle --seeds 2 --iterations 2 "
                             "--restarts 1 --out " +
                             pdir;
  REQUIRE(RunRdfl(psweep).status == 0);
  CHECK(RunRdfl(psweep + " --resume").out.find("2 already done, 0 run now") != std::string::npos);
  RunCommand("(printf x >> " + plugin + ")");  // in a subshell: RunCommand appends its own redirections
  CheckOneLineInputError(RunRdfl(psweep + " --resume"), "inputs/plugin/content: \"fnv1a64:");
  RunCommand("rm -rf " + mdp + " " + dir + " " + pdir + " " + plugin);
}

TEST_CASE(
    "sweep: the resume diff shows what differs, a whole list at a time, and nothing when only the order "
    "differs") {
  SweepDefinition a;
  a.domain = "toy";
  a.methods = {Method::kDf, Method::kRdf};
  a.lambdas = {0.0, 1.0};
  a.pws = {{"uniform:0.5:1", 5, QuadratureRule::kTrapezoid}};
  a.w_trains = {PreferenceFromScalar(1.0)};
  SweepDefinition b = a;
  b.domain_options = {"spacing=0.25"};  // a default given explicitly
  auto diffs = DefinitionDifferences(a.ToJson(), b.ToJson());
  REQUIRE(diffs.size() == 1);
  CHECK(diffs[0] == "domain_options: [] -> [\"spacing=0.25\"]");
  b = a;
  b.lambdas = {0.0, 1.0, 10.0};
  diffs = DefinitionDifferences(a.ToJson(), b.ToJson());
  REQUIRE(diffs.size() == 1);
  CHECK(diffs[0] == "lambdas: [0.0,1.0] -> [0.0,1.0,10.0]");
  for (const auto& d : DefinitionDifferences(a.ToJson(), b.ToJson()))
    CHECK(d.find("(absent) -> (absent)") == std::string::npos);
  // Options in another order (or with spaces around '=') are the same definition.
  a.domain_options = {"b=2", "a=1"};
  b = a;
  b.domain_options = {"a = 1", "b=2"};
  CHECK(DefinitionDifferences(a.ToJson(), b.ToJson()).empty());
  CHECK(EnumerateCells(a).front().key == EnumerateCells(b).front().key);
}

TEST_CASE("sweep: temporaries left by killed runs are removed by the next run, in the folder and in plots/") {
  const std::string dir = test::Scratch("store_test_stray");
  RunCommand("rm -rf " + dir);
  REQUIRE(RunRdfl(kSix + "--out " + dir).status == 0);
  // PIDs that cannot be alive (above the kernel's pid_max of 2^22).
  for (const char* f :
       {"results.csv.tmp.9999991.0", "manifest.json.tmp.9999992.4", "results.jsonl.tmp.9999993.1"})
    Write(dir + "/" + f, "partial");
  Write(dir + "/notes.tmp.9999994.0", "not ours");  // only rdfl's own names are removed
  REQUIRE(RunRdfl(kSix + "--resume --out " + dir).status == 0);
  CHECK(RunCommand("ls -A " + dir).out ==
        ".claims\n.lock\nmanifest.ini\nmanifest.json\nnotes.tmp.9999994.0\n"
        "results.csv\nresults.jsonl\n");
  RunCommand("mkdir -p " + dir + "/plots");
  Write(dir + "/plots/returns_vs_w_0.gp.tmp.9999995.0", "partial");
  REQUIRE(RunRdfl("plot " + dir).status == 0);
  CHECK(RunCommand("ls " + dir + "/plots | grep -c tmp").out == "0\n");
  RunCommand("rm -rf " + dir);
}
