// libFuzzer harness: the --config INI reader (experiments/cli/config_file.h) and the
// strict value parsers every command then applies to what it read. The options are the
// kinds rdfl's commands declare: text values, repeatable (composing) values and switches.
// Bad input must throw InputError; an accepted empty value, a non-finite number, another
// exception or a crash is a finding.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/domain_config.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/preference.h"
#include "core/pw_spec.h"
#include "experiments/cli/config_file.h"

namespace po = boost::program_options;

namespace {

[[noreturn]] void Fail(const char* what) {
  std::fprintf(stderr, "fuzz_config: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string domain, lambda, w_train = "0.5", seeds = "1", pw_points = "5", pw_rule = "trapezoid",
                              learning_rate = "0.1";
  std::vector<std::string> domain_options, pw, eval_pw;
  po::options_description options;
  options.add_options()("domain", po::value(&domain))(
      "domain-option", po::value(&domain_options)->composing())("lambda", po::value(&lambda))(
      "w-train", po::value(&w_train))("seeds", po::value(&seeds))("pw", po::value(&pw)->composing())(
      "eval-pw", po::value(&eval_pw)->composing())("pw-points", po::value(&pw_points))(
      "pw-rule", po::value(&pw_rule))("learning-rate", po::value(&learning_rate))(
      "resume", po::bool_switch())("config", po::value<std::string>());
  const std::set<std::string> given =
      size > 0 && data[0] % 2 ? std::set<std::string>{"lambda", "pw"} : std::set<std::string>{};
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  po::variables_map vm;
  try {
    try {
      rdfl::cli::StoreConfigFile(in, "fuzz.ini", options, given, &vm);
      po::notify(vm);
    } catch (const po::error& e) {  // notify's errors; the CLI turns them into InputError too
      throw rdfl::InputError(e.what());
    }
    // An accepted file holds no empty value: empty is input, never "use the default".
    for (const auto& [key, value] : vm) {
      const auto* text = boost::any_cast<std::string>(&value.value());
      const auto* list = boost::any_cast<std::vector<std::string>>(&value.value());
      if ((text && text->empty() && !value.defaulted()) ||
          (list && std::count(list->begin(), list->end(), "")))
        Fail(("config key '" + key + "' was accepted with an empty value").c_str());
    }
    if (!lambda.empty())
      for (double l : rdfl::ParseDoubleList(lambda, "--lambda"))
        if (!std::isfinite(l)) Fail("--lambda accepted a non-finite number");
    std::vector<rdfl::Preference> w_trains;
    for (const auto& w : rdfl::Split(w_train, ','))
      w_trains.push_back(rdfl::ParsePreference(w, 2, "--w-train"));
    rdfl::ParseInt(seeds, "--seeds");
    rdfl::PwOptions o;
    const long long points = rdfl::ParseInt(pw_points, "--pw-points");
    o.points = points >= 1 && points <= 64 ? static_cast<int>(points) : 5;
    o.rule = rdfl::ParseQuadratureRule(pw_rule);
    for (const auto* list : {&pw, &eval_pw})
      for (const auto& spec : *list) {
        o.spec = spec;
        rdfl::MakeQuadrature(o, &w_trains.front());
      }
    if (!std::isfinite(rdfl::ParseDouble(learning_rate, "--learning-rate")))
      Fail("a non-finite --learning-rate");
    rdfl::DomainConfig config;
    for (const auto& kv : domain_options) config.Set(kv);
  } catch (const rdfl::InputError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
