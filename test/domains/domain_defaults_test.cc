// Every default of every domain is valid for that domain's number of reward bases K: the
// registered domains with their default options, their K-changing options
// (test::BasesVariants) and the file domain with a K = 3 rewards.mtx. Before, the file
// domain with K = 3 refused its own default --w-train '1'.
#include <doctest/doctest.h>

#include <fstream>
#include <set>

#include "core/pw_spec.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The 3-state ring of file_domain_test.cc with three reward bases.
std::string WriteThreeBasisMdp() {
  const std::string dir = test::Scratch("defaults_k3");
  REQUIRE(test::RunCommand("rm -rf " + dir + " && mkdir -p " + dir).status == 0);
  Write(dir + "/problem.json", R"({"n": 3, "m": 2, "gamma": 0.9, "tau": 0.3, "terminates": "any"})");
  Write(dir + "/P_true.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 9\n"
        "1 1 0.9\n2 2 0.7\n2 1 0.2\n3 2 0.9\n4 3 0.7\n4 2 0.2\n5 3 0.9\n6 1 0.7\n6 3 0.2\n");
  Write(dir + "/K_0.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 6\n1 1 0.95\n2 2 0.95\n3 2 0.95\n4 3 0.95\n5 3 "
        "0.95\n"
        "6 1 0.95\n");
  Write(dir + "/K_1.mtx",
        "%%MatrixMarket matrix coordinate real general\n6 3 6\n1 2 0.95\n2 1 0.95\n3 3 0.95\n4 2 0.95\n5 1 "
        "0.95\n"
        "6 3 0.95\n");
  Write(dir + "/rewards.mtx",
        "%%MatrixMarket matrix array real general\n6 3\n0\n0\n0\n0\n1\n1\n0.5\n0\n0.5\n0\n0.5\n0\n"
        "0\n1\n0\n1\n0\n0\n");
  Write(dir + "/d0.mtx", "%%MatrixMarket matrix array real general\n3 1\n1\n0\n0\n");
  return dir;
}

struct Case {
  std::string name;
  std::vector<std::string> options;
};

std::vector<Case> AllCases(const std::string& k3_dir) {
  RegisterBuiltinDomains();
  std::vector<Case> cases;
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular))
    cases.push_back({info.name, {}});
  for (const auto& [name, options] : test::BasesVariants()) cases.push_back({name, options});
  cases.push_back({"file", {"dir=" + k3_dir}});
  return cases;
}

std::string Flags(const Case& c) {
  std::string flags = "--domain " + c.name;
  for (const auto& kv : c.options) flags += " --domain-option " + kv;
  return flags;
}

}  // namespace

TEST_CASE("domain defaults: w_train and P(w) parse for the domain's K, for every domain and K variant") {
  const std::string k3 = WriteThreeBasisMdp();
  std::set<int> bases_seen;
  for (const auto& c : AllCases(k3)) {
    CAPTURE(Flags(c));
    DomainConfig config;
    for (const auto& kv : c.options) config.Set(kv);
    const auto domain = DomainRegistry::Global().Create(c.name, config);
    const int K = domain->problem().num_bases();
    bases_seen.insert(K);
    const DomainDefaults d = domain->defaults();
    Preference w;
    CHECK_NOTHROW(w = ParsePreference(d.w_train, K, "--w-train"));
    const PwOptions pw{d.pw, d.pw_points, QuadratureRule::kTrapezoid, K};
    Quadrature q;
    CHECK_NOTHROW(q = MakeQuadrature(pw, &w));
    for (const auto& p : q.points) CHECK(p.size() == K);
  }
  CHECK(bases_seen.count(2) == 1);
  CHECK(bases_seen.count(3) == 1);  // the K = 3 variants were built
}

TEST_CASE("domain defaults: train and sweep run with no preference flags for every K = 3 variant") {
  const std::string k3 = WriteThreeBasisMdp();
  for (const auto& c : AllCases(k3)) {
    DomainConfig config;
    for (const auto& kv : c.options) config.Set(kv);
    if (DomainRegistry::Global().Create(c.name, config)->problem().num_bases() == 2) continue;
    const std::string small = c.name == "toy" ? " --domain-option spacing=1" : "";
    CAPTURE(Flags(c));
    const auto train =
        test::RunRdfl("train " + Flags(c) + small + " --method df --iterations 1 --restarts 1");
    CHECK(train.status == 0);
    CHECK(train.err == "");
    const std::string out = test::Scratch("defaults_sweep_" + c.name);
    test::RunCommand("rm -rf " + out);
    const auto sweep = test::RunRdfl("sweep " + Flags(c) + small +
                                     " --methods df,rdf --iterations 1 --restarts 1 --jobs 1 --out " + out);
    CHECK(sweep.status == 0);
  }
}
