// Every flag docs/cli.md documents for a command is taken by that command, on each planner
// family (issue 31, class 3: `compare --methods rdf --pw-tolerance 1e-2` was refused as
// "applies to --method rdf only" although docs/cli.md documents it for compare). The
// (command, flag) pairs are read from docs/cli.md, not listed here: each command's
// synopsis (and "[train flags]": train's), the shared table with the commands its
// sentence names, and the P(w) and training table with its "commands" column. Each pair
// is run with a valid value on a tabular and an LQR domain: the flags of one command and
// family together (in the few batches that mutually exclusive flags need), exit 0; on
// LQR, a flag the "LQR domains on each command" table lists as refused is run alone and
// must be one line naming it, exit 2, and a command it calls not applicable must refuse
// the family.
#include <doctest/doctest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunRdfl;

namespace {

using FlagSet = std::set<std::string>;  // without the leading "--"

// The (command → flags) docs/cli.md documents.
struct Documented {
  std::map<std::string, FlagSet> flags;
  FlagSet lqr_refused;                            // "refused (exit 2, naming them)"
  std::map<std::string, FlagSet> lqr_refused_by;  // per command: gradcheck's, bench's
  std::set<std::string> lqr_not_applicable;       // "not applicable": whole commands
};

FlagSet FlagsIn(const std::string& text) {
  FlagSet out;
  static const std::regex flag(R"(--([a-z][a-z0-9-]*))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), flag); it != std::sregex_iterator(); ++it)
    out.insert((*it)[1]);
  return out;
}

std::vector<std::string> Cells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {  // `\|` inside a cell is not a separator
    if (row[i] == '|' && row[i - 1] != '\\') {
      cells.push_back(Trim(cell));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}

std::vector<std::string> CommandList(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& c : Split(text, ',')) out.push_back(Trim(c));
  return out;
}

Documented ReadDocs() {
  const std::string doc = test::ReadText(std::string(RDFL_TEST_SOURCE_DIR) + "/../docs/cli.md");
  REQUIRE(!doc.empty());
  Documented d;
  std::istringstream lines(doc);
  std::string line, section, synopsis_command;
  // The solver table's commands, from its sentence.
  static const std::regex solver_commands(
      "taken by every command that builds an objective — ([a-z,\\s-]+) —");
  std::smatch m;
  REQUIRE(std::regex_search(doc, m, solver_commands));
  const std::vector<std::string> solver_table_commands = CommandList(m[1]);
  REQUIRE(solver_table_commands.size() >= 8);
  bool train_flags_marker_compare = false, train_flags_marker_sweep = false, commands_column = false;
  while (std::getline(lines, line)) {
    if (line.rfind("## ", 0) == 0) section = line;
    if (line.rfind("### ", 0) == 0 && line.find("Empty, repeated") != std::string::npos) section = line;
    // Synopses: "    rdfl CMD ..." and the lines indented under it that continue with "[".
    static const std::regex synopsis(R"(^    rdfl ([a-z-]+) (.*)$)");
    if (std::regex_match(line, m, synopsis)) {
      synopsis_command = m[1];
      for (const auto& f : FlagsIn(m[2])) d.flags[synopsis_command].insert(f);
      if (line.find("[train flags]") != std::string::npos) {
        if (synopsis_command == "compare") train_flags_marker_compare = true;
        if (synopsis_command == "sweep") train_flags_marker_sweep = true;
      }
      continue;
    }
    if (!synopsis_command.empty() && line.rfind("        ", 0) == 0 && line.find('[') != std::string::npos) {
      for (const auto& f : FlagsIn(line)) d.flags[synopsis_command].insert(f);
      if (line.find("[train flags]") != std::string::npos && synopsis_command == "sweep")
        train_flags_marker_sweep = true;
      continue;
    }
    synopsis_command.clear();
    if (line.rfind("| `--", 0) != 0 && line.rfind("| ", 0) != 0) continue;
    const std::vector<std::string> cells = Cells(line);
    if (section.rfind("## Flags shared by", 0) == 0 && cells.size() >= 3 && cells[0] == "flag")
      commands_column = cells[2] == "commands";
    if (section.rfind("## Flags shared by", 0) == 0 && line.rfind("| `--", 0) == 0) {
      const FlagSet f = FlagsIn(cells.at(0));
      REQUIRE(f.size() == 1);
      // The P(w) and training table has a commands column, the solver table not.
      const std::vector<std::string> commands =
          commands_column ? CommandList(cells.at(2)) : solver_table_commands;
      for (const auto& c : commands) d.flags[c].insert(*f.begin());
    }
    if (section.rfind("## LQR domains on each command", 0) == 0 && cells.size() == 2) {
      if (cells[0].rfind("refused", 0) == 0) d.lqr_refused = FlagsIn(cells[1]);
      if (cells[0] == "gradcheck" || cells[0] == "bench") {
        // "...; `--rtol` applies, `--fd-step` and `--atol` are refused" / "...; `--warm`, …
        // `--size` refused": the flags between the last clause's start (or "applies") and "refused".
        const std::string& text = cells[1];
        const std::size_t refused = text.rfind("refused");
        REQUIRE(refused != std::string::npos);
        std::size_t from = text.rfind(';', refused);
        from = from == std::string::npos ? 0 : from;
        const std::size_t applies = text.find("applies", from);
        if (applies != std::string::npos && applies < refused) from = applies;
        d.lqr_refused_by[cells[0]] = FlagsIn(text.substr(from, refused - from));
      }
      if (cells[0] == "not applicable") {  // "`export`, `quadrature` build a tabular problem …"
        static const std::regex command(R"(`([a-z][a-z-]*)`)");
        for (auto it = std::sregex_iterator(cells[1].begin(), cells[1].end(), command);
             it != std::sregex_iterator(); ++it)
          d.lqr_not_applicable.insert((*it)[1]);
      }
    }
  }
  // "[train flags]": the flags of train's synopsis that are not train's own command flags.
  FlagSet train_flags = d.flags["train"];
  for (const char* own : {"method", "out", "json"}) train_flags.erase(own);
  REQUIRE(train_flags_marker_compare);
  REQUIRE(train_flags_marker_sweep);
  for (const char* c : {"compare", "sweep"}) d.flags[c].insert(train_flags.begin(), train_flags.end());
  return d;
}

// A valid value of each flag, by command where it differs ("" for a switch).
std::string ValueOf(const std::string& command, const std::string& flag, bool /*lqr*/) {
  const bool list = command == "compare" || command == "sweep";
  static const std::map<std::string, std::string> values = {
      {"seed", "3"},
      {"tau", "0.5"},
      {"planner", "value-iteration"},
      {"lu", "klu"},
      {"tolerance", "1e-10"},
      {"threads", "2"},
      {"reuse", "off"},
      {"preconditioner", "nearby-lu"},
      {"chains", "1"},
      {"krylov-tolerance", "1e-12"},
      {"krylov-iterations", "5"},
      {"ilu-iterations", "50"},
      {"refresh-after", "5"},
      {"pw", "uniform:0.2:1"},
      {"pw-points", "4"},
      {"pw-rule", "gauss"},
      {"pw-tolerance", "0.1"},
      {"pw-reestimate-every", "5"},
      {"anneal-tau", "0.05"},
      {"anneal-stages", "2"},
      {"pw-schedule", "aggregated"},
      {"w-train", "0.5"},
      {"delta", "0.5"},
      {"restarts", "1"},
      {"iterations", "2"},
      {"learning-rate", "0.01"},
      {"grad-mode", "unroll"},
      {"policy", "soft"},
      {"json", ""},
      {"methods", "df,rdf"},
      {"eval-pw", "uniform:0:0.5"},
      {"seeds", "1"},
      {"jobs", "1"},
      {"shard", "0/1"},
      {"w", "0.3,0.7"},
      {"true-model", ""},
      {"objective", "rdf"},
      {"rtol", "1e-5"},
      {"atol", "1e-12"},
      {"fd-step", "1e-4"},
      {"components", ""},
      {"rules", "trapezoid,gauss"},
      {"points", "2,3"},
      {"tolerances", "1e-2"},
      {"reference-points", "16"},
      {"size", "3"},
      {"resume", ""},
      {"dry-run", ""},
      {"axis", "learning-rate=0.01,0.02"},
  };
  if (flag == "lambda") return list ? "0,2" : "2";
  // navigation (bench's --size sets its size=; the other commands' base sets it with this flag)
  if (flag == "domain-option") return command == "bench" ? "gamma=0.95" : "size=3";
  const auto it = values.find(flag);
  return it == values.end() ? "?" : it->second;
}

// The domain's default θ as --theta text, from gradcheck's JSON (once per domain).
std::string DefaultTheta(const std::string& domain) {
  static std::map<std::string, std::string> known;
  if (known.count(domain)) return known[domain];
  const auto g = RunRdfl("gradcheck --json --domain " + domain +
                         (domain == "navigation" ? " --domain-option size=3" : ""));
  static const std::regex theta_array(R"("theta": \[\s*([^\]]*)\])");
  std::smatch m;
  REQUIRE(std::regex_search(g.out, m, theta_array));
  std::string theta;
  for (const auto& v : Split(m[1], ',')) theta += (theta.empty() ? "" : ",") + Trim(v);
  return known[domain] = theta;
}

struct Family {
  std::string name, domain;
};

// What each command needs to run at all, quickly (flags under test override these).
std::map<std::string, std::string> BaseOf(const std::string& command, const Family& family,
                                          const std::string& scratch) {
  std::map<std::string, std::string> base{{"domain", family.domain}};
  // navigation's default grid is large: 3 x 3 here (bench: by its --size)
  if (family.name == "tabular" && command != "bench") base["domain-option"] = "size=3";
  if (command == "train" || command == "compare" || command == "sweep") {
    base["iterations"] = "2";
    base["restarts"] = "1";
    base["pw-points"] = "3";
    base[command == "train" ? "method" : "methods"] = command == "train" ? "rdf" : "df,rdf";
  }
  if (command == "sweep") {
    base["seeds"] = "1";
    base["jobs"] = "1";
    base["out"] = scratch;
  }
  if (command == "train" || command == "compare") base["out"] = scratch + ".json";
  if (command == "export") base["out"] = scratch;
  if (command == "evaluate") base["w"] = "0.5";
  if (command == "bench" || command == "quadrature") base["pw-points"] = "3";
  if (command == "bench" && family.name == "tabular") base["size"] = "3";
  if (command == "quadrature") {
    base.erase("pw-points");
    base["points"] = "2";
    base["rules"] = "trapezoid";
    base["tolerances"] = "1e-2";
  }
  return base;
}

std::string CommandLine(const std::string& command, const std::map<std::string, std::string>& flags) {
  std::string line = command;
  for (const auto& [flag, value] : flags) line += " --" + flag + (value.empty() ? "" : " " + value);
  return line;
}

}  // namespace

TEST_CASE(
    "every flag docs/cli.md documents for a command is taken by it, on the tabular and the LQR family") {
  const Documented docs = ReadDocs();
  // The commands the docs give flags for, as the docs name them.
  for (const char* c :
       {"train", "compare", "sweep", "evaluate", "gradcheck", "bench", "export", "quadrature"})
    CHECK(docs.flags.count(c) == 1);
  CHECK(docs.lqr_refused.count("planner") == 1);
  CHECK(docs.lqr_refused_by.at("gradcheck") == FlagSet{"fd-step", "atol"});
  CHECK(docs.lqr_not_applicable == std::set<std::string>{"export", "quadrature"});
  // Exclusive flags: each in a batch of its own with what it needs.
  const std::vector<FlagSet> apart = {
      {"anneal-tau", "anneal-stages"},
      {"pw-schedule"},
      {"dry-run"},
      {"resume"},
      {"axis"},
      {"true-model", "pw", "pw-points", "pw-rule", "pw-tolerance", "pw-reestimate-every"}};
  const std::string scratch = test::Scratch("documented_flags");
  int runs = 0;
  for (const Family& family : {Family{"tabular", "navigation"}, Family{"lqr", "linear-lqr"}}) {
    const bool lqr = family.name == "lqr";
    for (const auto& [command, documented] : docs.flags) {
      if (command == "domains" || command == "merge" || command == "plot" || command == "select-lambda" ||
          command == "reproduce" || command == "front" || command == "pareto")
        continue;  // no planner family to vary (front, pareto: tabular only; their flags are their tests')
      CAPTURE(family.name);
      CAPTURE(command);
      const FlagSet refused_here = [&] {
        FlagSet r = docs.lqr_refused;
        if (docs.lqr_refused_by.count(command)) {
          const FlagSet& extra = docs.lqr_refused_by.at(command);
          r.insert(extra.begin(), extra.end());
        }
        return r;
      }();
      if (lqr && docs.lqr_not_applicable.count(command)) {
        const auto r = RunRdfl(CommandLine(command, BaseOf(command, family, scratch)));
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK(r.err.find("LQR") != std::string::npos);
        continue;
      }
      // Batches: everything else together, then each exclusive group (evaluate's --pw group
      // replaces --w; gradcheck's flags that the LQR check refuses are run alone below).
      std::vector<FlagSet> batches(1);
      for (const auto& flag : documented) {
        if (flag == "domain" || flag == "method" || flag == "help") continue;
        if (lqr && refused_here.count(flag)) continue;
        if (lqr && flag == "domain-option")
          continue;  // linear-lqr has no options (misuse_test covers LQR options)
        bool own = false;
        for (std::size_t g = 0; g < apart.size(); ++g)
          if (apart[g].count(flag)) {
            own = true;
            if (batches.size() < g + 2) batches.resize(apart.size() + 1);
            batches[g + 1].insert(flag);
          }
        if (!own) batches[0].insert(flag);
      }
      for (const FlagSet& batch : batches) {
        if (batch.empty()) continue;
        test::RunCommand("rm -rf " + scratch + " " + scratch + ".json");
        std::map<std::string, std::string> flags = BaseOf(command, family, scratch);
        if (batch.count("true-model")) flags.erase("w");
        if (batch.count("w") == 0 && command == "evaluate" && !batch.count("true-model")) flags["w"] = "0.5";
        if (command == "evaluate" && !batch.count("true-model")) flags["theta"] = "";
        if (batch.count("dry-run")) flags.erase("out");
        if (batch.count("anneal-tau")) flags["iterations"] = "2";
        for (const auto& flag : batch) {
          const std::string value = ValueOf(command, flag, lqr);
          if (value == "?" && (flags.count(flag) || flag == "theta")) {  // the base's, or θ below
            flags.emplace(flag, "");
            continue;
          }
          REQUIRE_MESSAGE(value != "?", "no valid value known for documented flag --", flag);
          flags[flag] = value;
        }
        if (flags.count("theta") && flags["theta"].empty()) flags["theta"] = DefaultTheta(flags["domain"]);
        if (batch.count("resume")) {  // a sweep to resume: the same sweep run once first
          std::map<std::string, std::string> first = flags;
          first.erase("resume");
          REQUIRE(RunRdfl(CommandLine(command, first)).status == 0);
        }
        const std::string line = CommandLine(command, flags);
        const auto r = RunRdfl(line);
        ++runs;
        INFO("rdfl ", line, "\nstderr: ", r.err);
        // gradcheck's exit 1 is a failed check (a fixed --fd-step can fail it), not a refused flag.
        CHECK((r.status == 0 || (command == "gradcheck" && r.status == 1)));
      }
      // On LQR the documented refusals: alone, one line naming the flag, exit 2.
      if (lqr)
        for (const auto& flag : documented) {
          if (!refused_here.count(flag)) continue;
          test::RunCommand("rm -rf " + scratch + " " + scratch + ".json");
          std::map<std::string, std::string> flags = BaseOf(command, family, scratch);
          flags[flag] = ValueOf(command, flag, lqr);
          if (command == "evaluate") flags["true-model"] = "";
          const std::string line = CommandLine(command, flags);
          ++runs;
          INFO("rdfl ", line);
          test::CheckOneLineInputError(RunRdfl(line), "--" + flag);
        }
    }
  }
  CHECK(runs > 40);
  // A flag quadrature does not take is named as typed (its renaming of the engine's
  // --pw-rule to --rules once said "unrecognised option '--rules'" of a flag it accepts).
  test::CheckOneLineInputError(RunRdfl("quadrature --domain navigation --pw-rule gauss"),
                               "unrecognised option '--pw-rule'");
  test::RunCommand("rm -rf " + scratch + " " + scratch + ".json");
}
