// `rdfl quadrature` compares rules, point counts and tolerances with flags of its own
// (--rules, --points, --tolerances): its refusals must name those, never train's --pw-rule,
// --pw-points or --pw-tolerance, which it does not accept (issue 31, class 3).
#include <doctest/doctest.h>

#include <regex>
#include <set>
#include <string>

#include "test/test_util.h"

using rdfl::test::RunRdfl;

namespace {

// Every --flag that `rdfl quadrature --help` lists.
std::set<std::string> AcceptedFlags() {
  const auto help = RunRdfl("quadrature --help");
  REQUIRE(help.status == 0);
  std::set<std::string> out;
  const std::regex flag("^  (--[a-z][a-z0-9-]*)");
  std::string line;
  for (std::size_t start = 0; start < help.out.size();) {
    const std::size_t end = help.out.find('\n', start);
    line = help.out.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::smatch m;
    if (std::regex_search(line, m, flag)) out.insert(m[1]);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

TEST_CASE("quadrature: every refusal names only flags that quadrature accepts") {
  const std::set<std::string> accepted = AcceptedFlags();
  REQUIRE(accepted.count("--rules") == 1);
  REQUIRE(accepted.count("--pw-rule") == 0);
  const char* bad[] = {
      "--pw simplex:3",                    // the adaptive rule on a simplex
      "--pw 'uniform:0:1;exclude=train'",  // the adaptive rule with ;exclude=
      "--pw simplex:3 --rules adaptive",   //
      "--rules nope",                      //
      "--points 0",                        //
      "--points 1001",                     //
      "--tolerances 2",                    //
      "--reference-points 5",              //
      "--pw bogus",                        //
      "--pw beta:0.5:1",                   //
      "--theta 100",                       //
      "--w-train 3",                       //
      "--rules gauss --points 2000",       //
  };
  const std::regex token("(^|[^A-Za-z0-9])(--[a-z][a-z0-9-]*)");
  for (const char* args : bad) {
    CAPTURE(args);
    const auto r = RunRdfl(std::string("quadrature --domain toy --domain-option spacing=2 ") + args);
    CHECK(r.status == 2);
    CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
    for (auto it = std::sregex_iterator(r.err.begin(), r.err.end(), token); it != std::sregex_iterator();
         ++it) {
      const std::string named = (*it)[2];
      INFO("stderr: ", r.err);
      CHECK_MESSAGE(accepted.count(named) == 1, named, " is not a flag of rdfl quadrature");
    }
  }
}
