// Domain plugins through the rdfl binary (core/plugin_loader.h): loading from --plugin
// anywhere in the line and from RDFL_PLUGIN_PATH, listing with the origin, gradient
// checks and training of a plugin domain, every refusal as one line with exit 2 naming
// the file, and the model validator naming the row. Run through the binary because
// build/rdfl links librdfl.so, the registry plugins register into (rdfl_tests links the
// static libraries, whose registry a plugin would not see).
#include <doctest/doctest.h>

#include <algorithm>
#include <string>

#include "core/plugin_api.h"
#include "test/test_paths.h"
#include "test/test_util.h"

using rdfl::test::RunCommand;
using rdfl::test::RunRdfl;

namespace {

const std::string kCorridor = RDFL_PLUGIN_WINDY_CORRIDOR;
const std::string kBadModels = RDFL_PLUGIN_FIXTURE_bad_models;
const std::string kThrowing = RDFL_PLUGIN_FIXTURE_throwing;

// One line on stderr with the exit status, the needle and the plugin's path; nothing on stdout.
void ExpectAttributed(const std::string& args, int status, const std::string& needle,
                      const std::string& path) {
  const auto r = RunRdfl(args);
  INFO("rdfl ", args, "\nstderr: ", r.err);
  CHECK(r.status == status);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(r.err.find(needle) != std::string::npos);
  CHECK(r.err.find("[plugin " + path + "]\n") != std::string::npos);
  CHECK(r.err.find("internal error") == std::string::npos);
  CHECK(r.out.empty());
}

void ExpectRefused(const std::string& args, const std::string& needle, const std::string& path) {
  const auto r = RunRdfl(args);
  INFO("rdfl ", args);
  rdfl::test::CheckOneLineInputError(r, needle);
  CHECK(r.err.find(path) != std::string::npos);  // names the file
  CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("plugin: --plugin anywhere, --plugin=, RDFL_PLUGIN_PATH, and domains shows the origin") {
  for (const std::string& args : {"--plugin " + kCorridor + " domains", "domains --plugin " + kCorridor,
                                  "domains --plugin=" + kCorridor}) {
    const auto r = RunRdfl(args);
    INFO(args, "\n", r.err);
    CHECK(r.status == 0);
    CHECK(r.out.find("windy-corridor\t") != std::string::npos);
    CHECK(r.out.find("[plugin " + kCorridor + "]") != std::string::npos);
    CHECK(r.out.find("toy\t") != std::string::npos);  // built-ins stay
  }
  // From the environment, and the same file again by flag is loaded once (no duplicate).
  const auto env = RunCommand("RDFL_PLUGIN_PATH=:" + kCorridor + ": " + std::string(RDFL_BINARY) +
                              " domains --plugin " + kCorridor);
  INFO(env.err);
  CHECK(env.status == 0);
  CHECK(env.out.find("windy-corridor\t") != std::string::npos);
  const auto bad_env =
      RunCommand("RDFL_PLUGIN_PATH=/nonexistent/p.so " + std::string(RDFL_BINARY) + " domains");
  CHECK(bad_env.status == 2);
  CHECK(bad_env.err.find("RDFL_PLUGIN_PATH: plugin '/nonexistent/p.so': cannot load it") !=
        std::string::npos);
  const auto no_value = RunRdfl("domains --plugin");
  CHECK(no_value.status == 2);
  CHECK(no_value.err.find("--plugin: expected the path of a plugin shared library") != std::string::npos);
}

TEST_CASE("plugin: the example domain passes gradcheck and trains with DF and RDF") {
  const auto check = RunRdfl("--plugin " + kCorridor + " gradcheck --domain windy-corridor");
  INFO(check.out, check.err);
  CHECK(check.status == 0);
  CHECK(check.out.find("windy-corridor gradcheck (df, 2 parameters): ok") != std::string::npos);
  const auto rdf = RunRdfl("--plugin " + kCorridor + " gradcheck --domain windy-corridor --objective rdf");
  CHECK(rdf.status == 0);
  for (const char* method : {"df", "rdf"}) {
    const auto train =
        RunRdfl(std::string("--plugin ") + kCorridor + " train --domain windy-corridor --method " + method +
                " --iterations 3 --restarts 1 --json");
    INFO(method, train.err);
    CHECK(train.status == 0);
    CHECK(train.out.find("\"J_avg\"") != std::string::npos);
  }
}

TEST_CASE("plugin: every refusal is one line naming the file, exit 2") {
  ExpectRefused("--plugin /nonexistent/plugin.so domains", "cannot load it", "/nonexistent/plugin.so");
  const std::string no_entry = RDFL_PLUGIN_FIXTURE_no_entry;
  ExpectRefused("--plugin " + no_entry + " domains", "no entry point 'rdfl_plugin_info'", no_entry);
  const std::string version = RDFL_PLUGIN_FIXTURE_bad_version;
  ExpectRefused("--plugin " + version + " domains",
                "built for plugin API version " + std::to_string(RDFL_PLUGIN_API_VERSION + 41) +
                    " but this rdfl has version " + std::to_string(RDFL_PLUGIN_API_VERSION),
                version);
  const std::string duplicate = RDFL_PLUGIN_FIXTURE_duplicate;
  ExpectRefused("--plugin " + duplicate + " domains",
                "domain 'toy' is already registered (a built-in domain)", duplicate);
  const std::string throws = RDFL_PLUGIN_FIXTURE_throws;
  ExpectRefused("--plugin " + throws + " domains", "registration threw: fixture: cannot read its data file",
                throws);
  // Two plugins with the same domain name: the second is refused, naming the first.
  const std::string copy = rdfl::test::Scratch("corridor_copy.so");
  const auto twice = RunCommand("cp " + kCorridor + " " + copy + " && " + std::string(RDFL_BINARY) +
                                " --plugin " + kCorridor + " --plugin " + copy + " domains");
  CHECK(twice.status == 2);
  CHECK(twice.err.find("plugin '" + copy + "': domain 'windy-corridor' is already registered (by plugin '" +
                       kCorridor + "')") != std::string::npos);
  std::remove(copy.c_str());
}

TEST_CASE("plugin: the model validator rejects bad models, naming the row") {
  const std::string g = "--plugin " + kBadModels + " gradcheck --domain ";
  ExpectRefused(g + "bad-negative", "P(s'=1 | s=1, a=1) = -0.25 is not a probability", kBadModels);
  ExpectRefused(g + "bad-row-sum", "row s=1, a=1 sums to", kBadModels);
  ExpectRefused(g + "bad-nan", "P(s'=1 | s=1, a=1) = nan is not a probability", kBadModels);
  ExpectRefused(g + "bad-unwritten", "P(s'=1 | s=1, a=1) was never written", kBadModels);
  ExpectRefused(g + "bad-sizes", "default_theta() has 2 entries but num_params() is 1", kBadModels);
  const auto bad = RunRdfl(g + "bad-negative");
  CHECK(bad.err.find("domain 'bad-negative' model at the default θ") != std::string::npos);
  // A valid tiny model is accepted (its gradient is ~0, so evaluate rather than gradcheck).
  const auto good = RunRdfl("--plugin " + kBadModels + " evaluate --domain tiny-good --theta 0.2 --w 0.5");
  INFO(good.out, good.err);
  CHECK(good.status == 0);
}

TEST_CASE(
    "plugin: a write outside the model's pattern is one line naming the domain, row, column and plugin, "
    "exit 3") {
  for (const char* command : {"gradcheck", "train --method df --iterations 2 --restarts 1"}) {
    const std::string args = "--plugin " + kBadModels + " " + std::string(command) + " --domain ";
    ExpectAttributed(
        args + "bad-outside-pattern", 3,
        "domain 'bad-outside-pattern' model at the default θ (0.2): "
        "TinyModel writes P(s'=1 | s=1, a=1) (row 3, column 1), which is not in its sparsity pattern",
        kBadModels);
    ExpectAttributed(args + "bad-overflow", 3, "TinyModel writes entry 8 of a pattern with 8 entries",
                     kBadModels);
  }
}

TEST_CASE(
    "plugin: an exception from its factory, FitMle or simulator names the plugin, exit 3 if numerical, "
    "else 2") {
  const std::string p = "--plugin " + kThrowing + " ";
  ExpectAttributed(p + "gradcheck --domain factory-throws", 2,
                   "domain 'factory-throws': the plugin threw: fixture: cannot read its data file",
                   kThrowing);
  ExpectAttributed(p + "gradcheck --domain factory-throws-numerical", 3,
                   "domain 'factory-throws-numerical': fixture: the true dynamics did not converge",
                   kThrowing);
  ExpectAttributed(p + "gradcheck --domain factory-throws-int", 2,
                   "the plugin threw a non-standard exception", kThrowing);
  ExpectAttributed(p + "train --domain fit-throws --method mle", 2,
                   "domain 'fit-throws': the plugin threw: fixture: cannot open the MLE data file",
                   kThrowing);
  ExpectAttributed(p + "train --domain fit-throws-numerical --method mle", 3,
                   "domain 'fit-throws-numerical': fixture: the MLE fit diverged", kThrowing);
  ExpectAttributed(p + "evaluate --domain simulate-throws --theta 0.2 --w 0.5", 2,
                   "domain 'simulate-throws': the plugin threw: fixture: the simulator is not initialised",
                   kThrowing);
}

// Issue 31, class 2: a small slip in a domain must not change the science silently.
TEST_CASE("plugin: an undeclared row deficit and a never-filled pattern entry are refused, naming the row") {
  const std::string g = "--plugin " + kBadModels + " gradcheck --domain ";
  // Rows sum to one but s=1, a=1 keeps 0.9, and the domain declares no termination.
  ExpectRefused(g + "bad-deficit",
                "row s=1, a=1 (row 3) sums to 0.9 < 1, but the domain declares no termination", kBadModels);
  // The "stay" entry is cleared and never given mass; termination is declared (so its row's
  // deficit is allowed), and the never-filled check is what catches it.
  ExpectRefused(g + "bad-never-filled", "P(s'=1 | s=1, a=1) is in pattern() but the model never fills it",
                kBadModels);
}

TEST_CASE("plugin: a K = 3 domain gets K = 3 defaults whether or not it overrides defaults()") {
  for (const char* name : {"tiny-three-bases", "tiny-three-bases-partial"}) {
    // train without --w-train or --pw: with the K = 2 defaults ("1", "uniform:0.5:1") it was
    // refused on --w-train, a flag the user never typed.
    const auto t = RunRdfl("--plugin " + kBadModels + " train --domain " + std::string(name) +
                           " --method df --iterations 1 --restarts 1");
    INFO(name, "\n", t.out, t.err);
    CHECK(t.status == 0);
    CHECK(t.err.find("--w-train") == std::string::npos);
    CHECK(t.out.find("simplex:4") != std::string::npos);  // the engine's K = 3 P(w)
  }
}
