// Classes of command-line input, tested for every option of every command (the options
// are read from each command's --help, which Boost prints from its options_description,
// so a flag added later is covered without editing this file):
//  - an empty value is input, not absence: exit 2, one line naming the flag;
//  - a second value of a single-valued flag is refused the same way (list-valued flags
//    say "(repeatable)" in --help);
//  - the same for --config keys;
//  - output that cannot be written (stdout on a full disk, closed) is exit 2, never 0.
#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "experiments/cli/command_table.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using rdfl::Cat;

using rdfl::test::CheckOneLineInputError;
using rdfl::test::RunCommand;
using rdfl::test::RunRdfl;

namespace {

// Every command, from the one table main.cc dispatches through.
std::vector<std::string> AllCommands() {
  std::vector<std::string> names;
  for (const rdfl::cli::CommandEntry& c : rdfl::cli::Commands()) names.push_back(c.name);
  return names;
}

struct Flag {
  std::string name;
  bool takes_value = false;
  bool repeatable = false;
};

// The flags of `command` from its --help: "  --name VALUE  description" takes a value,
// "  --name        description" is a switch.
std::vector<Flag> FlagsOf(const std::string& command) {
  const auto help = RunRdfl(command + " --help");
  REQUIRE(help.status == 0);
  std::vector<Flag> flags;
  std::istringstream lines(help.out);
  const std::regex flag_line(R"(^  --([a-z0-9-]+)( [^ ]|$| {2,}))");
  std::string line;
  std::smatch m;
  while (std::getline(lines, line))
    if (std::regex_search(line, m, flag_line)) {
      Flag f;
      f.name = m[1];
      f.takes_value = m[2].str().size() == 2 && m[2].str()[1] != ' ';
      f.repeatable = line.find("(repeatable") != std::string::npos;
      // A description may continue on the next lines; the marker may be there.
      flags.push_back(f);
    } else if (!flags.empty() && line.find("(repeatable") != std::string::npos &&
               line.rfind("  --", 0) != 0) {
      flags.back().repeatable = true;
    }
  REQUIRE(!flags.empty());
  return flags;
}

std::string WriteTemp(const std::string& name, const std::string& contents) {
  const std::string path = rdfl::test::Scratch("cli_inputs_" + name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

}  // namespace

TEST_CASE("every flag of every command refuses an empty value: one line naming it, exit 2") {
  int checked = 0, index = 0;
  for (const std::string& command : AllCommands())
    for (const Flag& f : FlagsOf(command)) {
      if (!f.takes_value || !rdfl::test::InSanitizedSample(index++)) continue;
      const std::string args = command + " --" + f.name + " ''";
      INFO("rdfl ", args);
      CheckOneLineInputError(RunRdfl(args), "--" + f.name);
      CheckOneLineInputError(RunRdfl(command + " --" + f.name + "="), "--" + f.name);
      ++checked;
    }
  CHECK(checked > 100 / rdfl::test::kSanitizedStride);
  // Positional arguments are flags too.
  CheckOneLineInputError(RunRdfl("plot ''"), "--dir: empty value");
  CheckOneLineInputError(RunRdfl("select-lambda '' --delta 1"), "--dir: empty value");
  CheckOneLineInputError(RunRdfl("reproduce ''"), "--what: empty value");
}

TEST_CASE("every --config key refuses an empty value: one line naming the file and the key, exit 2") {
  int index = 0;
  for (const std::string command : {"train", "sweep", "evaluate", "gradcheck", "compare", "export", "bench"})
    for (const Flag& f : FlagsOf(command)) {
      if (!f.takes_value || f.name == "config" || !rdfl::test::InSanitizedSample(index++)) continue;
      const std::string path = WriteTemp("empty.ini", "domain = toy\n" + f.name + " =\n");
      INFO("rdfl ", command, " with '", f.name, " =' in --config");
      CheckOneLineInputError(RunRdfl(command + " --config " + path),
                             "key '" + f.name + "' (--" + f.name + ") has an empty value");
      std::remove(path.c_str());
    }
}

TEST_CASE("a second value of a single-valued flag is refused, on the command line and in --config") {
  std::set<std::string> repeatable;
  int index = 0;
  for (const std::string& command : AllCommands())
    for (const Flag& f : FlagsOf(command)) {
      if (f.repeatable) {
        repeatable.insert(command + " --" + f.name);
        continue;
      }
      if (!rdfl::test::InSanitizedSample(index++)) continue;
      const std::string twice =
          f.takes_value ? Cat(" --", f.name, " 1 --", f.name, " 1") : Cat(" --", f.name, " --", f.name);
      INFO("rdfl ", command, twice);
      CheckOneLineInputError(RunRdfl(command + twice),
                             "'--" + f.name + "' cannot be specified more than once");
      if (f.takes_value && f.name != "config" && command != "domains") {
        const std::string path = WriteTemp("twice.ini", Cat(f.name, " = 1\n", f.name, " = 1\n"));
        CheckOneLineInputError(RunRdfl(command + " --config " + path), "cannot be specified more than once");
        std::remove(path.c_str());
      }
    }
  // The list-valued flags, and nothing else: each of these uses every value it is given.
  const std::set<std::string> expected = {"train --domain-option",
                                          "evaluate --domain-option",
                                          "gradcheck --domain-option",
                                          "compare --domain-option",
                                          "compare --eval-pw",
                                          "sweep --domain-option",
                                          "sweep --pw",
                                          "sweep --eval-pw",
                                          "sweep --axis",
                                          "merge --folders",
                                          "export --domain-option",
                                          "bench --domain-option",
                                          "front --domain-option",
                                          "pareto --domain-option",
                                          "quadrature --domain-option"};
  CHECK(repeatable == expected);
}

TEST_CASE("an empty --domain-option value is refused, never the option's default") {
  CheckOneLineInputError(RunRdfl("train --domain file --method df --domain-option dir="),
                         "--domain-option 'dir': empty value");
  CheckOneLineInputError(RunRdfl("gradcheck --domain toy --domain-option spacing="),
                         "--domain-option 'spacing': empty value");
  CheckOneLineInputError(RunRdfl("gradcheck --domain toy --domain-option ' =3'"), "non-empty key");
}

TEST_CASE("--config that is a directory, binary or huge is one short line, exit 2") {
  CheckOneLineInputError(RunRdfl("train --config /tmp"),
                         "--config '/tmp': not a regular file (it is a directory)");
  std::string binary(300000, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = static_cast<char>((i * 2654435761u) >> 13);
  const std::string bin = WriteTemp("binary.ini", binary);
  auto r = RunRdfl("train --config " + bin);
  CheckOneLineInputError(r, "not a text file");
  CHECK(r.err.size() < 400);
  // A long line of text (no NUL): Boost quotes it; the message is clipped.
  const std::string text = WriteTemp("longline.ini", "domain = toy\n" + std::string(500000, 'x') + "\n");
  r = RunRdfl("train --config " + text);
  CheckOneLineInputError(r, "--config");
  CHECK(r.err.size() < 1500);
  const std::string huge = WriteTemp("huge.ini", std::string(2 << 20, '#'));
  CheckOneLineInputError(RunRdfl("train --config " + huge), "is larger than a config file can be");
  for (const auto& p : {bin, text, huge}) std::remove(p.c_str());
  // A long value on the command line is quoted with at most ~200 of its bytes.
  r = RunRdfl("train --domain toy --method df --tau " + std::string(100000, '7') + "x");
  CheckOneLineInputError(r, "--tau: expected a finite number (got '777");
  CHECK(r.err.find("(100001 bytes)") != std::string::npos);
  CHECK(r.err.size() < 400);
}

TEST_CASE("output lost to a full disk or a closed stdout is exit 2 with the cause, for every command") {
  const std::string sweep_dir = rdfl::test::Scratch("cli_inputs_sweep");
  RunCommand("rm -rf " + sweep_dir);
  const std::string tiny = " --domain toy --iterations 1 --restarts 1 --pw-points 3";
  const std::vector<std::string> runs = {"domains",
                                         "train --method df --json" + tiny,
                                         "train --method df" + tiny,
                                         "evaluate --domain toy --theta 2 --w 0.5",
                                         "evaluate --domain toy --theta 2 --w 0.5 --json",
                                         "gradcheck --domain toy",
                                         "compare --methods df,rdf" + tiny,
                                         "sweep --methods df,rdf --jobs 1 --resume --out " + sweep_dir + tiny,
                                         "select-lambda " + sweep_dir + " --delta 100",
                                         "plot " + sweep_dir,
                                         "export --domain toy --pw-points 3 --out " + sweep_dir + "_export",
                                         "bench --domain toy --pw-points 3"};
  // compare and sweep print progress on stderr: the error is their last line.
  auto check_last_line = [](const rdfl::test::CommandResult& r, const std::string& needle) {
    INFO("stderr: ", r.err);
    CHECK(r.status == 2);
    const auto begin = r.err.rfind('\n', r.err.size() >= 2 ? r.err.size() - 2 : 0);
    CHECK(r.err.find(needle, begin == std::string::npos ? 0 : begin) != std::string::npos);
  };
  // Sampled under the sanitizers, but never the sweep that select-lambda and plot then read.
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string& args = runs[i];
    if (!rdfl::test::InSanitizedSample(static_cast<int>(i)) && args.rfind("sweep ", 0) != 0) continue;
    INFO("rdfl ", args);
    // In a subshell: RunCommand's own redirection of stdout comes after, and would win.
    check_last_line(RunCommand("(" + std::string(RDFL_BINARY) + " " + args + " >/dev/full)"),
                    "stdout: writing the output failed (No space left on device)");
    check_last_line(RunCommand("(" + std::string(RDFL_BINARY) + " " + args + " >&-)"),
                    "stdout: writing the output failed (Bad file descriptor)");
  }
  for (const std::string& command : AllCommands())
    CheckOneLineInputError(RunCommand("(" + std::string(RDFL_BINARY) + " " + command + " --help >/dev/full)"),
                           "No space left on device");
  CheckOneLineInputError(RunCommand("(" + std::string(RDFL_BINARY) + " --help >/dev/full)"),
                         "No space left on device");
  RunCommand("rm -rf " + sweep_dir + " " + sweep_dir + "_export");
}

TEST_CASE("a non-finite number anywhere in a result is exit 3 naming its JSON path") {
  // The test-only fault hook turns the first number of every checked result into NaN: each
  // command must refuse it before printing or writing anything.
  const std::string dir = rdfl::test::Scratch("cli_inputs_nonfinite");
  RunCommand("rm -rf " + dir + "*");
  const std::string tiny = " --domain toy --iterations 1 --restarts 1 --pw-points 3";
  REQUIRE(RunRdfl("sweep --methods df,rdf --jobs 1 --out " + dir + "_sweep" + tiny).status == 0);
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"train --method df" + tiny, "train df: the result /"},
      {"train --method rdf --json --out " + dir + ".json" + tiny, "train rdf: the result /"},
      {"evaluate --domain toy --theta 2 --w 0.5", "evaluate: the result /"},
      {"gradcheck --domain toy --json", "gradcheck: the result /"},
      {"compare --methods df" + tiny, "compare: the result /"},
      {"export --domain toy --pw-points 3 --out " + dir + "_export", "export: the result /"},
      {"bench --domain toy --pw-points 3", "bench: the result /"},
      {"sweep --methods df --jobs 1 --out " + dir + "_sweep2" + tiny, "the result /"},
      {"select-lambda " + dir + "_sweep --delta 100", "select-lambda: the result /"}};
  for (const auto& [args, needle] : runs) {
    const auto r = RunCommand("RDFL_TEST_FAULT=nonfinite-result " + std::string(RDFL_BINARY) + " " + args);
    INFO("rdfl ", args, "\nstderr: ", r.err);
    CHECK(r.status == 3);
    CHECK(r.out.empty());
    const auto last = r.err.rfind('\n', r.err.size() >= 2 ? r.err.size() - 2 : 0);
    CHECK(r.err.find(needle, last == std::string::npos ? 0 : last) != std::string::npos);
    CHECK(r.err.find("is nan (not a finite number)") != std::string::npos);
  }
  // Nothing was written: no --out file, no export folder contents, no sweep row.
  CHECK(!std::ifstream(dir + ".json").good());
  CHECK(!std::ifstream(dir + "_export/problem.json").good());
  CHECK(!std::ifstream(dir + "_export/P_model.mtx").good());
  std::ifstream rows(dir + "_sweep2/results.jsonl");
  std::string row;
  CHECK(!std::getline(rows, row));
  RunCommand("rm -rf " + dir + "*");
}

TEST_CASE("a full disk is reported with the failing write's own cause, never a stale errno") {
  // A 16 KiB tmpfs, filled: needs root (mount); skipped, with a message, where that is refused.
  const std::string dir = rdfl::test::Scratch("cli_inputs_full_disk");
  RunCommand("umount " + dir + " 2>/dev/null; mkdir -p " + dir);
  if (RunCommand("mount -t tmpfs -o size=16k tmpfs " + dir).status != 0) {
    MESSAGE("cannot mount a tmpfs here (not root?): full-disk test skipped");
    return;
  }
  const std::string tiny = " --domain toy --iterations 1 --restarts 1 --pw-points 3";
  const std::vector<std::string> runs = {"train --method df --out " + dir + "/train.json" + tiny,
                                         "compare --methods df --out " + dir + "/compare.json" + tiny,
                                         "export --domain toy --pw-points 3 --out " + dir + "/export",
                                         "sweep --methods df --jobs 1 --out " + dir + "/sweep" + tiny};
  for (const auto& args : runs) {
    RunCommand("rm -rf " + dir + "/* && mkdir -p " + dir + "/export " + dir +
               "/sweep; dd if=/dev/zero of=" + dir + "/fill bs=1k count=64 2>/dev/null");
    const auto r = RunRdfl(args);
    INFO("rdfl ", args, "\nstderr: ", r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("No space left on device") != std::string::npos);
    CHECK(r.err.find("out of range") == std::string::npos);
  }
  RunCommand("umount " + dir + " && rmdir " + dir);
}
