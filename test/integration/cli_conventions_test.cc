// The conventions every rdfl output keeps (docs/cli.md, "Conventions"): --version, the
// version and commit in every JSON output, λ only where it was used, τ as resolved, seeds
// as exact decimal strings, "improved" when training learned nothing, one spelling per
// flag, value names in --help, the domains' resolved defaults, and a compare table that
// keeps its columns for any θ length.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/domain_defaults.h"
#include "experiments/cli/command_table.h"
#include "test/test_paths.h"
#include "test/test_util.h"

namespace {

using rdfl::test::CheckOneLineInputError;
using rdfl::test::CommandResult;
using rdfl::test::RunRdfl;
namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/rdfl-conventions-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "missing " << path);
  return nlohmann::json::parse(in);
}

std::vector<nlohmann::json> ReadJsonLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  return rows;
}

std::string VersionFromFlag() {
  const CommandResult r = RunRdfl("--version");
  REQUIRE(r.status == 0);
  // "rdfl 0.1.0 (commit abcdef123456)"
  std::istringstream words(r.out);
  std::string name, version;
  words >> name >> version;
  CHECK(name == "rdfl");
  return version;
}

void CheckStamp(const nlohmann::json& j, const std::string& what, const std::string& version) {
  INFO(what);
  REQUIRE(j.is_object());
  CHECK(j.value("rdfl_version", "") == version);
  CHECK(!j.value("git_commit", "").empty());
}

const char* kFastTrain = " --iterations 3 --restarts 1";

}  // namespace

TEST_CASE("rdfl --version prints the version and the commit") {
  const CommandResult r = RunRdfl("--version");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("rdfl ", 0) == 0);
  CHECK(r.out.find("(commit ") != std::string::npos);
  CHECK(!VersionFromFlag().empty());
}

TEST_CASE("every JSON output carries the version and the commit") {
  const std::string version = VersionFromFlag();
  TempDir dir;
  CommandResult r = RunRdfl(std::string("train --domain toy --method df --json --out ") +
                            (dir / "deep/train.json") + kFastTrain);
  REQUIRE(r.status == 0);
  CheckStamp(nlohmann::json::parse(r.out), "train --json", version);
  CheckStamp(ReadJson(dir / "deep/train.json"), "train --out", version);

  r = RunRdfl("evaluate --domain toy --theta 3.5 --w 1,0.5 --json");
  REQUIRE(r.status == 0);
  CheckStamp(nlohmann::json::parse(r.out), "evaluate --json", version);

  r = RunRdfl("gradcheck --domain slippery-ring --json");
  REQUIRE(r.status == 0);
  CheckStamp(nlohmann::json::parse(r.out), "gradcheck --json", version);

  r = RunRdfl(std::string("compare --domain slippery-ring --methods df,rdf --lambda 0,1 --out ") +
              (dir / "compare.json") + kFastTrain);
  REQUIRE(r.status == 0);
  CheckStamp(ReadJson(dir / "compare.json"), "compare --out", version);

  r = RunRdfl(std::string("export --domain slippery-ring --out ") + (dir / "export"));
  REQUIRE(r.status == 0);
  CheckStamp(ReadJson(dir / "export/problem.json"), "export problem.json", version);

  r = RunRdfl(std::string("sweep --domain slippery-ring --methods df,rdf,mle --lambda 0,1 --seeds 2 --out ") +
              (dir / "sweep") + kFastTrain);
  REQUIRE(r.status == 0);
  for (const auto& row : ReadJsonLines(dir / "sweep/results.jsonl")) CheckStamp(row, "sweep row", version);

  r = RunRdfl(std::string("select-lambda ") + (dir / "sweep") + " --delta 1e9 --json");
  REQUIRE(r.status == 0);
  CheckStamp(nlohmann::json::parse(r.out), "select-lambda --json", version);
}

TEST_CASE("rows say lambda only where it was used, tau as resolved and seeds exactly") {
  TempDir dir;
  for (const std::string method : {"df", "mle", "rdf", "true"}) {
    const CommandResult r =
        RunRdfl("train --domain toy --seed 18446744073709551615 --json --method " + method + kFastTrain);
    REQUIRE(r.status == 0);
    const nlohmann::json s = nlohmann::json::parse(r.out).at("settings");
    INFO(method);
    CHECK(s.at("lambda").is_null() == (method != "rdf"));
    CHECK(s.at("tau").get<double>() > 0.0);
    CHECK(s.at("seed") == "18446744073709551615");  // 2^64 − 1: beyond a double's 53 bits
  }
  const CommandResult r =
      RunRdfl(std::string("sweep --domain toy --methods df,rdf,mle --lambda 0,1 --seeds 2 --out ") +
              (dir / "sweep") + kFastTrain);
  REQUIRE(r.status == 0);
  const auto rows = ReadJsonLines(dir / "sweep/results.jsonl");
  REQUIRE(rows.size() == 8);
  for (const auto& row : rows) {
    INFO(row.dump());
    CHECK(row.at("lambda").is_null() == (row.at("method") != "rdf"));
    CHECK(row.at("shared").at("tau").get<double>() > 0.0);
    REQUIRE(row.at("seed").is_string());
    const std::string seed = row.at("seed").get<std::string>();
    CHECK(seed.find_first_not_of("0123456789") == std::string::npos);
    CHECK(std::to_string(std::stoull(seed)) == seed);
  }
}

TEST_CASE("training that learned nothing says so, in train, compare and sweep") {
  const std::string plugin = std::string("--plugin ") + RDFL_PLUGIN_FIXTURE_bad_models + " ";
  CommandResult r = RunRdfl(plugin + "train --domain zero-gradient --method df --json" + kFastTrain);
  REQUIRE(r.status == 0);
  nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("improved") == false);
  CHECK(j.at("start_gradient_norm") == 0.0);
  CHECK(j.at("start_objective").get<double>() == j.at("objective").get<double>());
  CHECK(r.err.find("warning: df did not improve on its start") != std::string::npos);
  CHECK(r.err.find("casts to double") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);

  r = RunRdfl(plugin + "train --domain zero-gradient --method rdf --json" + kFastTrain);
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("improved") == false);
  CHECK(r.err.find("warning: rdf did not improve") != std::string::npos);

  r = RunRdfl(plugin + "compare --domain zero-gradient --methods df,mle" + kFastTrain);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("rdfl compare: warning: df did not improve") != std::string::npos);
  CHECK(r.err.find("mle did not improve") == std::string::npos);  // MLE is not an iterative fit here

  TempDir dir;
  r = RunRdfl(plugin + "sweep --domain zero-gradient --methods df --seeds 2 --out " + (dir / "s") +
              kFastTrain);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("did not improve") != std::string::npos);
  for (const auto& row : ReadJsonLines(dir / "s/results.jsonl")) {
    CHECK(row.at("improved") == false);
    CHECK(row.at("start_objective").is_number());
  }

  // A correct gradient: the same fields say it learned.
  r = RunRdfl("train --domain toy --method df --json --iterations 10 --restarts 1");
  REQUIRE(r.status == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j.at("improved") == true);
  CHECK(j.at("objective").get<double>() > j.at("start_objective").get<double>());
  CHECK(r.err.find("warning") == std::string::npos);
  // MLE and True are not iterative fits: null, no warning.
  r = RunRdfl("train --domain toy --method true --json");
  REQUIRE(r.status == 0);
  CHECK(nlohmann::json::parse(r.out).at("improved").is_null());
}

TEST_CASE("one spelling per flag: --lambda takes the list in compare, one value in train") {
  CheckOneLineInputError(RunRdfl("compare --domain toy --lambdas 0,1"), "--lambda");
  CheckOneLineInputError(RunRdfl("compare --domain toy --lambdas=0,1"), "renamed to --lambda");
  CheckOneLineInputError(RunRdfl("train --domain toy --method rdf --lambda 0,1"), "takes one");
  CheckOneLineInputError(RunRdfl("compare --domain toy --lambda 0,-1"), "--lambda");
}

TEST_CASE("compare's table keeps its columns for any theta length and shows the chosen lambda") {
  // slippery-ring has 33 parameters (a long θ string); toy has one.
  for (const std::string domain : {"toy", "slippery-ring"}) {
    const CommandResult r =
        RunRdfl("compare --domain " + domain +
                " --methods df,rdf,true --lambda 0,1 --eval-pw uniform:0.75:1" + kFastTrain);
    REQUIRE(r.status == 0);
    std::istringstream lines(r.out);
    std::string line, header;
    std::getline(lines, line);  // the settings line
    std::getline(lines, header);
    const auto column = [](const std::string& text, const std::string& word) { return text.find(word); };
    const std::size_t j_train = column(header, "J(w_train)"), lambda = column(header, "lambda");
    REQUIRE(j_train != std::string::npos);
    REQUIRE(lambda != std::string::npos);
    int rows = 0;
    // The comparison table ends at the blank line before the regret table (regret_table.h).
    while (std::getline(lines, line) && !line.empty()) {
      INFO(domain << ": " << line);
      ++rows;
      // Byte offsets equal display offsets only for ASCII; compare cells by display columns.
      auto display = [](const std::string& s, std::size_t bytes) {
        std::size_t w = 0;
        for (std::size_t i = 0; i < bytes && i < s.size(); ++i)
          w += (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80;
        return w;
      };
      // Cell starts, in display columns; the λ cell and J(w_train) start under their headers.
      std::vector<std::size_t> starts;
      std::vector<std::string> tokens;
      for (std::size_t i = 0; i < line.size(); ++i)
        if (line[i] != ' ' && (i == 0 || line[i - 1] == ' ')) {
          starts.push_back(display(line, i));
          tokens.push_back(line.substr(i, line.find(' ', i) - i));
        }
      const auto lambda_cell = std::find(starts.begin(), starts.end(), display(header, lambda));
      REQUIRE(lambda_cell != starts.end());
      CHECK(std::find(starts.begin(), starts.end(), display(header, j_train)) != starts.end());
      const std::string chosen = tokens[lambda_cell - starts.begin()];
      if (line.rfind("rdf", 0) == 0)
        CHECK((chosen == "0" || chosen == "1"));
      else
        CHECK(chosen == "-");
    }
    CHECK(rows == 3);
  }
}

TEST_CASE("--help names values instead of Boost's arg, for every command") {
  const CommandResult usage = RunRdfl("--help");
  for (const rdfl::cli::CommandEntry& entry : rdfl::cli::Commands()) {
    const std::string command = entry.name;
    CHECK(usage.out.find("  " + command + " ") != std::string::npos);  // listed by `rdfl --help`
    const CommandResult r = RunRdfl(command + " --help");
    INFO(command << "\n" << r.out);
    CHECK(r.status == 0);
    CHECK(r.out.find(" arg ") == std::string::npos);
    CHECK(r.out.find(" arg\n") == std::string::npos);
    CHECK(r.out.find(" VALUE ") == std::string::npos);  // every value flag has a real name
  }
  const CommandResult r = RunRdfl("train --help --domain toy");
  CHECK(r.out.find("defaults of --domain toy:") != std::string::npos);
  CHECK(r.out.find("tau           = 0.5") != std::string::npos);
}

TEST_CASE("rdfl domains --defaults lists every domain's resolved defaults") {
  const CommandResult names = RunRdfl("domains");
  const CommandResult r = RunRdfl("domains --defaults");
  REQUIRE(r.status == 0);
  std::istringstream lines(names.out);
  int domains = 0;
  for (std::string line; std::getline(lines, line); ++domains) {
    const std::string name = line.substr(0, line.find('\t'));
    INFO(name);
    const std::size_t at = r.out.find(name + "\t");
    REQUIRE(at != std::string::npos);
    for (const auto& field : rdfl::DefaultsFields({}))
      CHECK(r.out.find("  " + field.first + " ", at) != std::string::npos);
  }
  CHECK(domains >= 5);
}

TEST_CASE("rows carry the deployed returns of both policies, the headline being --policy's") {
  for (const std::string policy : {"greedy", "soft"}) {
    const CommandResult r = RunRdfl("train --domain toy --method df --json --policy " + policy + kFastTrain);
    REQUIRE(r.status == 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    INFO(policy);
    const nlohmann::json& d = j.at("deployed");
    CHECK(d.at(policy).at("J_train").get<double>() == j.at("J_train").get<double>());
    CHECK(d.at(policy).at("J_avg").get<double>() == j.at("J_avg").get<double>());
    const std::string other = policy == "greedy" ? "soft" : "greedy";
    CHECK(std::isfinite(d.at(other).at("J_train").get<double>()));
    CHECK(std::isfinite(d.at(other).at("J_avg").get<double>()));
  }
  // The other policy's number is the same as asking for that policy directly.
  const auto greedy =
      nlohmann::json::parse(RunRdfl(std::string("train --domain toy --method df --json") + kFastTrain).out);
  const auto soft = nlohmann::json::parse(
      RunRdfl(std::string("train --domain toy --method df --json --policy soft") + kFastTrain).out);
  CHECK(greedy.at("deployed").at("soft").at("J_avg").get<double>() == soft.at("J_avg").get<double>());
  CHECK(soft.at("deployed").at("greedy").at("J_train").get<double>() == greedy.at("J_train").get<double>());
}
