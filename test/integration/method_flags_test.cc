// `compare` and `sweep` take every train flag that applies to one of their --methods (issue
// 31, class 3: `compare --methods rdf --pw-tolerance 1e-2` was refused as "applies to
// --method rdf only"), train each method with the flags that apply to it, and name
// --methods when a flag applies to none of them.
#include <doctest/doctest.h>

#include <string>

#include "core/error.h"
#include "test/test_util.h"

using namespace rdfl;
using test::RunRdfl;

namespace {

// Flags that apply to RDF only (or DF and RDF), each with what it needs beside it.
const char* const kMethodFlags[] = {
    "--pw-tolerance 1e-3 --pw-rule gauss",
    "--delta 0.5 --dual-steps 2",
    "--anneal-tau 0.05 --anneal-stages 2",
};

const std::string kShort = " --domain file --iterations 2 --restarts 1";

}  // namespace

TEST_CASE("compare and sweep: a flag of rdf applies to the rdf runs, and names --methods when none is rdf") {
  for (const char* flag : kMethodFlags) {
    CAPTURE(flag);
    const auto compare = RunRdfl(std::string("compare --methods mle,df,rdf") + kShort + " " + flag);
    CHECK(compare.status == 0);
    CHECK(compare.out.find("rdf") != std::string::npos);
    const std::string dir = test::Scratch("method_flags_sweep");
    test::RunCommand("rm -rf " + dir);
    const auto sweep =
        RunRdfl(std::string("sweep --methods df,rdf --seeds 1 --jobs 1 --out ") + dir + kShort + " " + flag);
    CHECK(sweep.status == 0);
    // Each row records the settings its method trained with: the rdf row has the flag; the df
    // row has it only where it applies to df too (--anneal-tau).
    const std::string rows = test::ReadText(dir + "/results.jsonl");
    const std::string f = flag;
    const bool df_too = f.find("anneal") != std::string::npos;
    const std::string key = f.find("tolerance") != std::string::npos ? "\"pw_tolerance\""
                            : f.find("delta") != std::string::npos   ? "\"delta\":0.5"
                                                                     : "\"anneal_tau\"";
    int rdf_rows = 0, df_rows = 0;
    for (std::size_t start = 0, end = 0; start < rows.size(); start = end + 1) {
      end = rows.find('\n', start);
      if (end == std::string::npos) end = rows.size();
      const std::string row = rows.substr(start, end - start);
      if (row.find("\"method\":\"rdf\"") != std::string::npos) {
        ++rdf_rows;
        CHECK(row.find(key) != std::string::npos);
      } else if (row.find("\"method\":\"df\"") != std::string::npos) {
        ++df_rows;
        CHECK((row.find(key) != std::string::npos) == df_too);
      }
    }
    CHECK(rdf_rows == 1);
    CHECK(df_rows == 1);
  }
  // A flag that applies to none of the methods is one line naming --methods.
  test::CheckOneLineInputError(RunRdfl("compare --methods mle,df" + kShort + " --pw-tolerance 1e-3"),
                               "--pw-tolerance: applies to rdf only, which --methods mle,df leaves out");
  test::CheckOneLineInputError(
      RunRdfl("sweep --methods df --seeds 1 --out " + test::Scratch("mf2") + kShort + " --delta 0.5"),
      "--delta: applies to rdf only, which --methods df leaves out");
  test::CheckOneLineInputError(
      RunRdfl("compare --methods mle,true" + kShort + " --anneal-tau 0.05 --anneal-stages 2"),
      "--anneal-tau: applies to df and rdf only, which --methods mle,true leaves out");
}

TEST_CASE("gradcheck: --rtol has one range (from 0 to below 1) and one message on either family") {
  for (const std::string domain : {"toy --domain-option spacing=2", "linear-lqr"}) {
    CAPTURE(domain);
    for (const char* bad : {"1", "-1", "2", "1.5"})
      test::CheckOneLineInputError(RunRdfl("gradcheck --domain " + domain + " --rtol " + bad),
                                   Cat("--rtol: must be a number in [0, 1) (got ", bad, ")"));
    for (const char* good : {"0", "0.5"}) {
      const auto r = RunRdfl("gradcheck --domain " + domain + " --rtol " + good);
      CHECK((r.status == 0 || r.status == 1));  // accepted: checked (1 = a comparison failed)
      CHECK(r.err.find("--rtol") == std::string::npos);
    }
  }
}
