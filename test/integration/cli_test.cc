// The rdfl binary end to end: bad input for every flag family is one line on stderr
// naming the flag and what it accepts, with exit status 2; good input gives the JSON
// fields the docs promise.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test/test_util.h"

using rdfl::test::RunRdfl;

namespace {

void ExpectInputError(const std::string& args, const std::string& needle) {
  const auto r = RunRdfl(args);
  INFO("rdfl ", args);
  rdfl::test::CheckOneLineInputError(r, needle);
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("cli: domains lists every registered domain, unknown names list the known ones") {
  const auto r = RunRdfl("domains");
  CHECK(r.status == 0);
  CHECK(r.out.find("toy\t") != std::string::npos);
  CHECK(r.out.find("slippery-ring\t") != std::string::npos);
  ExpectInputError("train --domain nope --method df", "unknown domain 'nope' (known: ");
  const auto unknown = RunRdfl("train --domain nope --method df");
  for (const char* name : {"toy", "slippery-ring", "aggregated-ring"})
    CHECK(unknown.err.find(name) != std::string::npos);
  ExpectInputError("frobnicate", "unknown command 'frobnicate'");
}

TEST_CASE("cli: bad values for every flag family are one-line errors with exit 2") {
  const std::string t = "train --domain toy --iterations 1 --restarts 1 ";
  ExpectInputError(t + "--method dff", "--method: unknown method 'dff' (accepted: mle, df, rdf, true)");
  // A list flag names itself, not its single-valued sibling.
  for (const std::string command : {"compare", "sweep --dry-run --out x"})
    ExpectInputError(command + " --domain toy --methods df,dff",
                     "--methods: unknown method 'dff' (accepted: mle, df, rdf, true)");
  ExpectInputError(t + "--method df --policy random",
                   "--policy: unknown policy 'random' (accepted: greedy, soft)");
  ExpectInputError(t + "--method rdf --lambda -1", "--lambda: must be in [0, 1000000]");
  ExpectInputError(t + "--method rdf --lambda abc", "--lambda: expected a finite number");
  ExpectInputError(t + "--method rdf --pw uniform:0.9:0.1", "empty interval");
  ExpectInputError(t + "--method rdf --pw gauss:0:1", "unknown family 'gauss'");
  ExpectInputError(t + "--method rdf --pw-points 0", "--pw-points: must be in [1, 100000]");
  ExpectInputError(t + "--method rdf --pw-rule simpson", "--pw-rule: unknown rule 'simpson'");
  ExpectInputError(t + "--method df --w-train 1.5", "--w-train: preference w must be in [0, 1]");
  ExpectInputError(t + "--method df --grad-mode magic",
                   "--grad-mode: unknown mode 'magic' (accepted: ift, unroll, fd)");
  ExpectInputError(t + "--method df --policy random", "--policy: unknown policy 'random'");
  ExpectInputError(t + "--method df --lu superlu",
                   "--lu: unknown backend 'superlu' (accepted: umfpack, klu, eigen)");
  ExpectInputError(t + "--method df --preconditioner ilu",
                   "--preconditioner: unknown value 'ilu' (accepted: nearby-lu, ilu0)");
  ExpectInputError(t + "--method df --planner sgd", "--planner: unknown method 'sgd'");
  ExpectInputError(t + "--method df --tau 0", "--tau: must be in [0.001, 1000]");
  ExpectInputError(t + "--method df --tau 1e170", "--tau: must be in [0.001, 1000]");
  ExpectInputError(t + "--method df --tolerance 1", "--tolerance: must be in [1e-15, 0.001]");
  ExpectInputError(t + "--method df --tolerance 1e-300", "--tolerance: must be in [1e-15, 0.001]");
  ExpectInputError(t + "--method df --threads 0", "--threads: must be in [1, 1024]");
  ExpectInputError(t + "--method df --seed -4", "--seed: expected a non-negative integer");
  ExpectInputError("train --domain toy --method df --restarts 0", "--restarts: must be in [1, 10000]");
  ExpectInputError("train --domain toy --method df --learning-rate -1",
                   "--learning-rate: must be in (0, 100]");
  ExpectInputError("train --domain toy --method df --learning-rate 1e300",
                   "--learning-rate: must be in (0, 100]");
  ExpectInputError(t + "--method rdf --lambda 1e300", "--lambda: must be in [0, 1000000]");
  ExpectInputError("compare --domain toy --lambda 1,1e300", "--lambda: must be in [0, 1000000]");
  ExpectInputError("sweep --domain toy --out /tmp/rdfl_never --lambda 1,1e300",
                   "--lambda: must be in [0, 1000000]");
  ExpectInputError("gradcheck --domain toy --objective rdf --lambda -1", "--lambda: must be in [0, 1000000]");
  ExpectInputError("export --domain toy --out /tmp/rdfl_never --lambda 1e9",
                   "--lambda: must be in [0, 1000000]");
  ExpectInputError("bench --domain toy --lambda -2", "--lambda: must be in [0, 1000000]");
  ExpectInputError(t + "--method df --frobnicate 3", "unrecognised option '--frobnicate'");
  ExpectInputError("train --method df", "the option '--domain' is required");
  // Missing parents are created (output_paths_test.cc); a parent that is a file is refused.
  ExpectInputError(t + "--method df --out /dev/null/dir/x.json",
                   "--out: '/dev/null' exists but is not a folder");
  ExpectInputError("evaluate --domain toy --theta 1,2 --w 1",
                   "--theta: the model has 1 parameters (got 2 values)");
  ExpectInputError("evaluate --domain toy --theta 9 --w 1", "--theta: c = 9 is outside its bounds [0.5, 6]");
  ExpectInputError("evaluate --domain toy --theta x --w 1", "--theta: expected a finite number");
  ExpectInputError("evaluate --domain toy --theta 2 --true-model --w 1", "exactly one of --theta");
  ExpectInputError("evaluate --domain toy --theta 2", "exactly one of --w");
  ExpectInputError("evaluate --domain toy --theta 2 --w 0.3,7", "--w: preference w must be in [0, 1]");
  ExpectInputError("gradcheck --domain toy --objective mixed", "--objective: unknown objective 'mixed'");
}

TEST_CASE("cli: --help works on every command") {
  for (const char* cmd : {"domains", "train", "evaluate", "gradcheck", "compare"}) {
    const auto r = RunRdfl(std::string(cmd) + " --help");
    INFO(cmd);
    CHECK(r.status == 0);
    CHECK(r.out.find("usage: rdfl") == 0);
  }
}

TEST_CASE("cli: gradcheck --json reports ok and max_rel_error for every domain") {
  for (const char* domain : {"toy", "slippery-ring"}) {
    const auto r = RunRdfl(std::string("gradcheck --json --domain ") + domain);
    INFO(domain, r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["ok"] == true);
    CHECK(j["max_rel_error"].get<double>() <= 1e-6);
    CHECK(j["max_rel_error_unrolled"].get<double>() <= 1e-8);
  }
}

TEST_CASE("cli: train writes the promised JSON fields, evaluate reproduces its returns") {
  const std::string out = rdfl::test::Scratch("cli_train_test.json");
  const auto r = RunRdfl(
      "train --domain slippery-ring --method rdf --lambda 2 --iterations 5 --restarts 1 --out " + out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"theta", "J_train", "J_avg", "per_w", "method", "settings", "health"})
    CHECK(j.contains(key));
  CHECK(j["method"] == "rdf");
  CHECK(j["settings"]["lambda"].get<double>() == 2.0);
  CHECK(j["per_w"].size() == 8);
  std::string theta;
  for (const auto& v : j["theta"]) theta += (theta.empty() ? "" : ",") + rdfl::Cat(v.get<double>());
  const auto e =
      RunRdfl("evaluate --json --domain slippery-ring --pw uniform:0.3:1 --pw-points 8 --theta " + theta);
  REQUIRE(e.status == 0);
  const auto ej = nlohmann::json::parse(e.out);
  CHECK(ej["J_avg"].get<double>() == doctest::Approx(j["J_avg"].get<double>()).epsilon(1e-12));
  CHECK(ej["per_w"].size() == 8);
  std::remove(out.c_str());
}
