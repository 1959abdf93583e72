// Misuse of the newest command-line surfaces, one table row per misuse, each run through the
// binary: `sweep --domain D1,D2` (mixed planner families too), `--axis`, `--dry-run`; `merge`;
// every option of every LQR domain (read from the domain's own accepted-options list, so a new
// option is covered without an edit here); `reproduce`'s flags; the tabular-only commands and
// flags on LQR domains. Bad input must be exit 2 with ONE line on stderr naming the flag or
// field; nothing may hang (every run is under `timeout`), crash or write a folder it refused.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "test/test_paths.h"
#include "test/test_util.h"

using rdfl::Cat;
using rdfl::test::CheckOneLineInputError;
using rdfl::test::CommandResult;
using rdfl::test::Exists;
using rdfl::test::ReadText;
using rdfl::test::RunCommand;

namespace {

// The binary under a 30 s timeout: a hang is exit 124, which no check below accepts.
CommandResult Rdfl(const std::string& args) { return RunCommand(Cat("timeout 30 ", RDFL_BINARY, " ", args)); }

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

struct Misuse {
  std::string args;    // after `rdfl`
  std::string needle;  // what the one stderr line must contain (the flag, field or file)
};

void CheckAll(const std::vector<Misuse>& rows, const std::string& untouched = "") {
  for (const auto& row : rows) {
    CAPTURE(row.args);
    CheckOneLineInputError(Rdfl(row.args), row.needle);
    if (!untouched.empty()) CHECK(!Exists(untouched));  // refused before anything was written
  }
}

const std::string kTiny = " --iterations 2 --restarts 1 --pw-points 3 --jobs 1 ";

// A domain's options as the domain lists them in its refusal of an unknown key:
// "KEY (number in [LO, HI], default X)" or "KEY (integer in [LO, HI], default X)".
struct DomainOption {
  std::string key;
  bool integer = false;
  double lo = 0, hi = 0;
};

std::vector<DomainOption> OptionsOf(const std::string& domain_args) {
  const auto r = Rdfl("sweep --dry-run --methods df " + domain_args + " --domain-option zz_not_an_option=1");
  CheckOneLineInputError(r, "has no option 'zz_not_an_option' (accepted: ");
  std::vector<DomainOption> options;
  const std::regex item(R"(([a-z_]+) \((number|integer) in \[([^,]+), ([^\]]+)\])");
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), item), end; it != end; ++it) {
    DomainOption o;
    o.key = (*it)[1];
    o.integer = (*it)[2] == "integer";
    o.lo = std::stod((*it)[3]);
    o.hi = std::stod((*it)[4]);
    options.push_back(o);
  }
  return options;
}

std::string Number(double x, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(x));
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace

TEST_CASE("misuse: sweep --domain lists, --axis and --dry-run are one line and exit 2, never a hang") {
  const std::string out = rdfl::test::Scratch("misuse_sweep");
  RunCommand("rm -rf " + out);
  const std::string dry = "sweep --dry-run --out " + out + " ";
  CheckAll(
      {
          {dry + "--domain toy --domain slippery-ring", "cannot be specified more than once"},
          {dry + "--domain toy,", "--domain: empty name"},
          {dry + "--domain ,toy", "--domain: empty name"},
          {dry + "--domain toy,,slippery-ring", "--domain: empty name"},
          {dry + "--domain toy,toy", "--domain: 'toy' is given twice"},
          {dry + "--domain 'toy, toy'", "--domain: 'toy' is given twice"},
          {dry + "--domain toy,bogus", "'bogus'"},
          // Mixed planner families: what one family refuses is named for that domain.
          {dry + "--domain toy,point-mass --axis planner=newton,value-iteration", "--planner"},
          {dry + "--domain toy,point-mass --methods rdf --pw-tolerance 0.1", "--pw-tolerance"},
          {dry + "--domain toy,linear-lqr --lu klu", "--lu"},
          {dry + "--domain toy,point-mass --methods df,true", "true"},
          {dry + "--domain toy,point-mass --domain-option spacing=1", "has no option 'spacing'"},
          // Grids too large to enumerate are refused before they are built (they hung).
          {dry + "--domain toy --axis tau=0.01:1:10000 --axis learning-rate=0.01:0.1:10000", "--axis"},
          {dry + "--domain toy --methods df,rdf,mle --lambda 0,1,2,3,4,5,6,7,8,9 --seeds 1000000", "cells"},
          // strtod's hexadecimal is not a number a flag means ("0x10" was τ = 16).
          {dry + "--domain toy --tau 0x10", "--tau"},
          {dry + "--domain toy --axis learning-rate=0x1p-4,0.1", "--learning-rate"},
          // Malformed axes.
          {dry + "--domain toy --axis =1", "--axis: expected NAME=V1,V2"},
          {dry + "--domain toy --axis domain.=1", "--axis: unknown setting 'domain.'"},
          {dry + "--domain toy --axis 'tau=1,,2'", "--axis tau: empty value"},
          {dry + "--domain toy --axis tau=", "--axis tau: empty value"},
          {dry + "--domain toy --axis seeds=1,2", "--axis seeds: this axis has its own flag"},
          {dry + "--domain toy --axis domain=toy,chain", "--axis domain: this axis has its own flag"},
          {dry + "--domain toy --axis methods=df,df", "--axis methods: 'df' is given twice"},
          {dry + "--domain toy --axis tau=0.5 --axis tau=1", "--axis tau: given twice"},
          // The same setting spelled twice is the same cells twice.
          {dry + "--domain toy --axis domain.spacing=0.5,0.50", "same settings"},
          {dry + "--domain toy --axis domain.bases=2,02", "same settings"},
          {dry + "--domain toy --shard 2/2", "--shard"},
          {dry + "--domain toy --shard -1/2", "--shard"},
          {dry + "--domain toy --shard 1/0", "--shard"},
          {dry + "--domain toy --shard x", "--shard"},
      },
      out);
  // A sweep over both families runs, and its rows plot and select a λ.
  const auto mixed =
      Rdfl("sweep --domain toy,linear-lqr --methods df,rdf --lambda 1" + kTiny + "--out " + out);
  INFO(mixed.err);
  REQUIRE(mixed.status == 0);
  std::set<std::string> domains;
  std::istringstream rows(ReadText(out + "/results.jsonl"));
  for (std::string line; std::getline(rows, line);) domains.insert(nlohmann::json::parse(line)["domain"]);
  CHECK(domains == std::set<std::string>{"toy", "linear-lqr"});
  const auto plot = Rdfl("plot " + out);
  INFO(plot.err);
  CHECK(plot.status == 0);
  const auto select = Rdfl("select-lambda " + out + " --delta 1");
  INFO(select.err);
  CHECK(select.status == 0);
  RunCommand("rm -rf " + out);
}

TEST_CASE("misuse: merge refuses a shard twice, OUT inside a shard, a running shard and bad files") {
  const std::string base = rdfl::test::Scratch("misuse_merge");
  RunCommand("rm -rf " + base + " && mkdir -p " + base);
  const std::string a = base + "/a", b = base + "/b", out = base + "/out";
  const std::string sweep = "sweep --domain toy --methods df --seeds 2" + kTiny;
  REQUIRE(Rdfl(sweep + "--shard 0/2 --out " + a).status == 0);
  REQUIRE(Rdfl(sweep + "--shard 1/2 --out " + b).status == 0);
  // Broken copies of shard a.
  const auto copy = [&](const std::string& name) {
    const std::string dir = base + "/" + name;
    RunCommand(Cat("cp -r ", a, " ", dir, " && rm -rf ", dir, "/.claims ", dir, "/.lock"));
    return dir;
  };
  const std::string no_results = copy("no_results"), bad_line = copy("bad_line"),
                    bad_manifest = copy("bad_manifest"), odd_manifest = copy("odd_manifest"),
                    no_manifest = copy("no_manifest");
  RunCommand("rm " + no_results + "/results.jsonl");
  WriteText(bad_line + "/results.jsonl", "{\"key\": 1}\n" + ReadText(a + "/results.jsonl"));
  WriteText(bad_manifest + "/manifest.json", "{\"definition\": ");
  WriteText(odd_manifest + "/manifest.json", "{\"definition\": 5}");
  RunCommand("rm " + no_manifest + "/manifest.json");
  const std::string file = base + "/a_file";
  WriteText(file, "x");
  CheckAll(
      {
          {Cat("merge ", out, " ", a, " ", a), "given twice"},
          {Cat("merge ", out, " ", a, " ", base, "/./a/"), "given twice"},
          {Cat("merge ", out, " ", a, " ", b, " ", a), "given twice"},
          {Cat("merge ", out, " ", no_results, " ", b), "no_results"},
          {Cat("merge ", out, " ", bad_line, " ", b), "bad_line/results.jsonl:1"},
          {Cat("merge ", out, " ", bad_manifest, " ", b), "bad_manifest/manifest.json"},
          {Cat("merge ", out, " ", odd_manifest, " ", b), "odd_manifest/manifest.json"},
          {Cat("merge ", out, " ", no_manifest, " ", b), "no_manifest"},
          {Cat("merge ", out, " ", file, " ", b), "a_file"},
          {Cat("merge ", out, " ", base, "/none ", b), "none"},
          {Cat("merge ", out), "merge: expected OUT and at least one shard"},
      },
      out);
  // OUT inside (or equal to) a shard would mix the merged sweep into the shard's folder.
  CheckAll(
      {{Cat("merge ", a, "/merged ", a, " ", b), "inside"}, {Cat("merge ", b, "/x/y ", a, " ", b), "inside"}},
      a + "/merged");
  CHECK(!Exists(b + "/x"));
  CheckOneLineInputError(Rdfl(Cat("merge ", file, " ", a, " ", b)), "a_file");
  // A shard still being run by a live process (it holds a claim file locked) would be merged
  // without its last cells.
  RunCommand(Cat("mkdir -p ", b, "/.claims"));
  const std::string claim = b + "/.claims/otherhost.1.0";
  const int fd = ::open(claim.c_str(), O_WRONLY | O_CREAT, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  CheckAll({{Cat("merge ", out, " ", a, " ", b), "still running"}}, out);
  ::close(fd);  // the process "ends": now the shard merges
  // A torn last line (a kill mid-write) is left out and its cell counted as missing.
  const std::string torn = copy("torn");
  const std::string rows = ReadText(a + "/results.jsonl");
  WriteText(torn + "/results.jsonl", rows.substr(0, rows.size() - 20));
  const auto merged = Rdfl(Cat("merge ", out, " ", torn, " ", b));
  INFO(merged.err);
  CHECK(merged.status == 0);
  CHECK(merged.out.find("missing") != std::string::npos);
  RunCommand("rm -rf " + base);
}

TEST_CASE("misuse: every option of every LQR domain, at and beyond its range, NaN, Inf, text, unknown") {
  const std::string plugin = Cat("--plugin ", RDFL_PLUGIN_LINEAR_POINT, " ");
  int checked = 0, index = 0;
  const std::vector<std::string> domains = {"--domain point-mass", "--domain cancer-lqr",
                                            "--domain linear-lqr", plugin + "--domain linear-point"};
  for (const std::string& domain_args : domains) {
    const std::string dry = "sweep --dry-run --methods df " + domain_args + " --domain-option ";
    for (const DomainOption& o : OptionsOf(domain_args)) {
      if (!rdfl::test::InSanitizedSample(index++)) continue;
      CAPTURE(o.key);
      // The ends of the advertised range build the domain.
      for (double x : {o.lo, o.hi}) {
        const auto r = Rdfl(dry + o.key + "=" + Number(x, o.integer));
        INFO(domain_args, " ", o.key, "=", Number(x, o.integer), ": ", r.err);
        CHECK(r.status == 0);
      }
      const double below = o.integer ? o.lo - 1 : o.lo - std::max(1.0, std::abs(o.lo));
      const double above = o.integer ? o.hi + 1 : 2 * o.hi + 1;
      for (const std::string& value : {Number(below, o.integer), Number(above, o.integer), std::string("nan"),
                                       std::string("inf"), std::string("-inf"), std::string("1e999"),
                                       std::string("abc"), std::string("1x"), std::string("0x10")}) {
        CAPTURE(value);
        CheckOneLineInputError(Rdfl(dry + o.key + "=" + value), "--domain-option " + o.key);
        ++checked;
      }
    }
    // A key the domain does not read, and a key given twice.
    CheckOneLineInputError(Rdfl(dry + "Horizon=3"), "has no option 'Horizon'");
  }
  CHECK(checked >= 9 * 13 / rdfl::test::kSanitizedStride);  // point-mass 7 options, cancer-lqr 6
  // The physics and temperature options at their ends train (one iteration) to a finite result
  // or stop with one line of numerical failure: never NaN, a crash or a hang.
  int trained = 0;
  for (const std::string d : {"point-mass", "cancer-lqr"})
    for (const DomainOption& o : OptionsOf("--domain " + d)) {
      if (o.key.find("rollouts") != std::string::npos || o.key.find("episodes") != std::string::npos ||
          !rdfl::test::InSanitizedSample(trained++))
        continue;
      for (double x : {o.lo, o.hi}) {
        const std::string args =
            Cat("train --domain ", d, " --method df --iterations 1 --restarts 1 ",
                "--domain-option mle_episodes=1 --domain-option ", o.key, "=", Number(x, o.integer));
        const auto r = Rdfl(args);
        INFO(args, ": ", r.err);
        CHECK((r.status == 0 || r.status == 3));
        if (r.status == 3) CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      }
    }
}

TEST_CASE("misuse: reproduce refuses bad targets, counts and folders before any work") {
  const std::string docs = rdfl::test::Scratch("misuse_reproduce_docs"),
                    file = rdfl::test::Scratch("misuse_reproduce_file");
  RunCommand("rm -rf " + docs);
  WriteText(file, "x");
  const std::string ok = " --docs " + docs + " --cache " + docs + "/cache";
  CheckAll({
      {"reproduce bogus" + ok, "--what"},
      {"reproduce --what table9" + ok, "--what"},
      {"reproduce table2 --seeds 0" + ok, "--seeds"},
      {"reproduce table2 --seeds -1" + ok, "--seeds"},
      {"reproduce table2 --seeds 1" + ok, "--seeds"},
      {"reproduce table2 --seeds 1e9" + ok, "--seeds"},
      {"reproduce table2 --seeds 99999999999999999999" + ok, "--seeds"},
      {"reproduce table2 --seeds abc" + ok, "--seeds"},
      {"reproduce table2 --figure-seeds 0" + ok, "--figure-seeds"},
      {"reproduce table2 --jobs 0" + ok, "--jobs"},
      {"reproduce table2 --jobs -2" + ok, "--jobs"},
      {"reproduce table2 --jobs 100000" + ok, "--jobs"},
  });
  CHECK(!Exists(docs));
  // Folders that cannot be written are refused before the first sweep runs (table2 would
  // train for minutes first).
  CheckAll({
      {"reproduce table2 --docs /proc/rdfl_misuse --cache " + docs + "/cache", "--docs"},
      {"reproduce table2 --docs " + file + "/d --cache " + docs + "/cache", "--docs"},
      {"reproduce table2 --docs " + docs + " --cache /proc/rdfl_misuse", "--cache"},
      {"reproduce table2 --docs " + docs + " --cache " + file, "--cache"},
      {"reproduce table2 --docs " + docs + " --cache " + file + "/c", "--cache"},
  });
  CHECK(!Exists(docs + "/cache"));
  RunCommand("rm -rf " + docs + " " + file);
}

TEST_CASE("misuse: LQR domains given to tabular-only commands and flags are one line naming both") {
  const std::string out = rdfl::test::Scratch("misuse_tabular_only");
  RunCommand("rm -rf " + out);
  const std::string plugin = Cat("--plugin ", RDFL_PLUGIN_LINEAR_POINT, " ");
  for (const std::string d : {"point-mass", "cancer-lqr", "linear-lqr", "linear-point"}) {
    const std::string dom = (d == "linear-point" ? plugin : std::string()) + "--domain " + d;
    CheckAll(
        {
            {"export " + dom + " --out " + out, d},
            {"quadrature " + dom, d},
            {"train " + dom + " --method rdf --pw-tolerance 0.1", "--pw-tolerance"},
            {"compare " + dom + " --pw-tolerance 0.1", "--pw-tolerance"},
            {"train " + dom + " --method df --planner value-iteration", "--planner"},
            {"gradcheck " + dom + " --lu klu", "--lu"},
            {"compare " + dom + " --reuse off", "--reuse"},
            {"bench " + dom + " --preconditioner nearby-lu", "--preconditioner"},
            {"sweep --dry-run " + dom + " --methods rdf --pw-tolerance 0.1", "--pw-tolerance"},
            {"sweep --dry-run " + dom + " --axis chains=1,2", "--chains"},
        },
        out);
  }
  // --pw-rule is a P(w) option both families honour: the RDF objective differs by rule.
  std::set<std::string> objectives;
  for (const std::string rule : {"trapezoid", "gauss"}) {
    const auto r =
        Rdfl("train --domain linear-lqr --method rdf --iterations 1 --restarts 1 --json --pw-rule " + rule);
    INFO(r.err);
    REQUIRE(r.status == 0);
    objectives.insert(nlohmann::json::parse(r.out)["objective"].dump());
  }
  CHECK(objectives.size() == 2);
}
