#include <doctest/doctest.h>

#include "core/parse.h"
#include "core/preference.h"
#include "test/test_util.h"

using namespace rdfl;

TEST_CASE("strict number parsing names the flag and rejects trailing junk, NaN and Inf") {
  CHECK(ParseDouble(" 2.5 ", "--x") == 2.5);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "1e999"}) {
    const std::string msg = test::MessageOf<InputError>([&] { ParseDouble(bad, "--lambda"); });
    INFO(bad);
    CHECK(msg.find("--lambda") == 0);
  }
  CHECK(ParseInt("42", "--seed") == 42);
  CHECK(test::MessageOf<InputError>([] { ParseInt("4.2", "--restarts"); }).find("--restarts") == 0);
  CHECK(test::MessageOf<InputError>([] { ParseUint64("-3", "--seed"); }).find("non-negative") !=
        std::string::npos);
  CHECK(ParseDoubleList("1,2.5,3", "--theta") == std::vector<double>{1, 2.5, 3});
}

TEST_CASE("preferences: scalar w for two bases, slash-separated weights for K bases") {
  const Preference w = ParsePreference("0.25", 2, "--w");
  CHECK(w[0] == 0.25);
  CHECK(w[1] == 0.75);
  const Preference v = ParsePreference("0.2/0.3/0.5", 3, "--w");
  CHECK(v.size() == 3);
  CHECK(test::MessageOf<InputError>([] { ParsePreference("1.5", 2, "--w-train"); }).find("[0, 1]") !=
        std::string::npos);
  CHECK(test::MessageOf<InputError>([] { ParsePreference("0.2/0.3", 3, "--w"); }).find("3 weights") !=
        std::string::npos);
  CHECK(test::MessageOf<InputError>([] { ParsePreference("0.2/0.3/0.6", 3, "--w"); }).find("sum to 1") !=
        std::string::npos);
}
