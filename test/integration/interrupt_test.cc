// Ctrl-C during training, as a user presses it: a real `rdfl train` / `rdfl compare`
// process gets SIGINT or SIGTERM mid-run, stops within a step, writes what it kept and
// exits with 128 + the signal (experiments/cli/interrupt.h).
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/parse.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::ReadText;
using test::RunCommand;

namespace {

struct Interrupted {
  int status = -1;
  long long ms_to_exit = -1;  // from the signal to the process's exit
  std::string out, err;
};

// Starts `rdfl ARGS` in `dir`, waits until it catches SIGINT (its stop handler is
// installed, /proc/PID/status's SigCgt, so the signal lands in training and not in
// start-up), lets it train `settle` seconds, sends SIG`signal` and times its exit.
Interrupted InterruptRdfl(const std::string& args, const std::string& signal, const std::string& dir,
                          const std::string& settle = "0.3") {
  RunCommand(Cat("rm -rf ", dir, " && mkdir -p ", dir));
  RunCommand(Cat("cd ", dir, " && (", RDFL_BINARY, " ", args, " > out.txt 2> err.txt & pid=$!; ",
                 "for i in $(seq 500); do c=$(awk '/^SigCgt/{print $2}' /proc/$pid/status 2>/dev/null); ",
                 "[ -n \"$c\" ] && [ $(( 0x$c & 2 )) -ne 0 ] && break; sleep 0.02; done; sleep ", settle,
                 "; t0=$(date +%s%N); kill -", signal, " $pid; wait $pid; rc=$?; t1=$(date +%s%N); ",
                 "echo $rc $(( (t1 - t0) / 1000000 )) > rc.txt)"));
  Interrupted r;
  std::istringstream rc(ReadText(dir + "/rc.txt"));
  rc >> r.status >> r.ms_to_exit;
  r.out = ReadText(dir + "/out.txt");
  r.err = ReadText(dir + "/err.txt");
  return r;
}

std::string LastLine(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

}  // namespace

TEST_CASE(
    "train: SIGINT and SIGTERM mid-run keep the best theta so far, written atomically, exit 130 / 143") {
  const std::string dir = test::Scratch("interrupt_train");
  // 2 x 10^6 planned steps (minutes of work): the run can only end by the signal.
  const std::string args =
      "train --domain slippery-ring --method df --restarts 2 --iterations 1000000 --out r.json";
  for (const auto& [signal, status] : {std::pair<std::string, int>{"INT", 130}, {"TERM", 143}}) {
    CAPTURE(signal);
    const Interrupted r = InterruptRdfl(args, signal, dir);
    INFO("stderr: ", r.err);
    CHECK(r.status == status);
    // Within a step (a slippery-ring step takes milliseconds) plus the scoring and the write;
    // the bound leaves room for a loaded machine.
    CHECK(r.ms_to_exit >= 0);
    CHECK(r.ms_to_exit < 3000);
    const std::string line = LastLine(r.err);
    CHECK(line.find("rdfl train: interrupted by SIG" + signal + " after ") == 0);
    CHECK(line.find(" of 2000000 Adam steps (1 of 2 restarts); kept the best theta so far, scored as usual; "
                    "written to r.json") != std::string::npos);
    // The handler's own line came first, then the stop.
    CHECK(r.err.find("rdfl train: SIG" + signal + ": stopping after the current step") != std::string::npos);
    // The file is whole (renamed into place: no temporary left beside it) and says what ran.
    CHECK(RunCommand(Cat("ls -A ", dir)).out == "err.txt\nout.txt\nr.json\nrc.txt\n");
    const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/r.json"));
    CHECK(j["interrupted"] == true);
    CHECK(j["scored"] == true);
    CHECK(j["restarts_run"] == 1);
    const long long steps = j["steps_run"].get<long long>();
    CHECK(steps >= 0);
    CHECK(steps < 1000000);
    CHECK(line.find(Cat(" after ", steps, " of ")) != std::string::npos);
    CHECK(j["history"].size() == static_cast<std::size_t>(steps + 1));
    REQUIRE(j["theta"].is_array());
    for (const auto& v : j["theta"]) CHECK(v.is_number());  // finite: JSON has no NaN, RequireFinite no null
    CHECK(j["J_train"].is_number());
    CHECK(j["J_avg"].is_number());
    // The text on stdout reports the same run.
    CHECK(r.out.find("J(w_train") != std::string::npos);
  }
  RunCommand("rm -rf " + dir);
}

TEST_CASE("train: a second SIGINT skips the scoring, keeps theta and writes no return") {
  const std::string dir = test::Scratch("interrupt_train_twice");
  // 5000 test preferences: each deployed evaluation of the scoring takes 0.2 s or more,
  // so the second signal, 0.05 s after the first, lands in the scoring.
  const Interrupted r = InterruptRdfl(
      "train --domain slippery-ring --method df --restarts 1 --iterations 1000000 --pw-points 5000 --out "
      "r.json",
      "INT $pid; sleep 0.05; kill -INT", dir);  // two signals
  INFO("stderr: ", r.err);
  CHECK(r.status == 130);
  CHECK(r.ms_to_exit < 3000);
  CHECK(r.err.find("SIGINT again: stopping without scoring") != std::string::npos);
  CHECK(
      LastLine(r.err).find("; kept the best theta so far, not scored (a second signal); written to r.json") !=
      std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/r.json"));
  CHECK(j["interrupted"] == true);
  CHECK(j["scored"] == false);
  for (const char* key : {"J_train", "J_avg", "per_w", "deployed", "objective", "health"}) {
    CAPTURE(key);
    CHECK(j[key].is_null());
  }
  for (const auto& v : j["theta"]) CHECK(v.is_number());
  CHECK(r.out.find("J(w_train = 0.7) = not scored") != std::string::npos);
  RunCommand("rm -rf " + dir);
}

TEST_CASE("compare: SIGINT keeps the row in training with its best theta and names the methods not run") {
  const std::string dir = test::Scratch("interrupt_compare");
  const Interrupted r = InterruptRdfl(
      "compare --domain slippery-ring --methods df,mle,rdf --restarts 1 --iterations 1000000 --out c.json",
      "INT", dir);
  INFO("stderr: ", r.err);
  CHECK(r.status == 130);
  CHECK(r.ms_to_exit < 3000);
  CHECK(LastLine(r.err) ==
        "rdfl compare: interrupted by SIGINT; rows kept: df; not run: mle, rdf; written to c.json");
  const nlohmann::json j = nlohmann::json::parse(ReadText(dir + "/c.json"));
  CHECK(j["interrupted"] == true);
  CHECK(j["not_run"] == nlohmann::json({"mle", "rdf"}));
  REQUIRE(j["results"].size() == 1);
  CHECK(j["results"][0]["method"] == "df");
  CHECK(j["results"][0]["interrupted"] == true);
  CHECK(j["results"][0]["J_avg"].is_number());
  // The table printed the kept row.
  CHECK(r.out.find("\ndf ") != std::string::npos);
  RunCommand("rm -rf " + dir);
}
