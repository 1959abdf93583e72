#include "experiments/cli/sweep_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl::cli {

namespace {

constexpr const char* kDomainPrefix = "domain.";

// Flags TrainFlags::Add registers that are not --axis names (SweepableFlags says why).
const std::set<std::string>& NotAxes() {
  static const std::set<std::string> names = {"domain", "domain-option", "threads",
                                              "pw",     "lambda",        "w-train"};
  return names;
}

// The shorthand axes --axis accepts by name (their flags take the same comma lists).
bool IsShorthand(const std::string& name) {
  return name == "lambda" || name == "w-train" || name == "methods";
}

std::string NumberText(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  return buf;
}

// "LO:HI:N" with two numbers and a count: N values from LO to HI, evenly spaced. Anything
// else (a P(w)-like spec, a path) is not a range and stays one value.
bool ExpandRange(const std::string& text, const std::string& axis, std::vector<std::string>* out) {
  const auto parts = Split(text, ':');
  if (parts.size() != 3) return false;
  double lo = 0, hi = 0;
  long long n = 0;
  try {
    lo = ParseDouble(parts[0], "lo");
    hi = ParseDouble(parts[1], "hi");
    n = ParseInt(parts[2], "n");
  } catch (const InputError&) {
    return false;
  }
  if (n < 1 || n > 10000)
    throw InputError(Cat("--axis ", axis, ": range ", Quoted(text), " needs LO:HI:N with N in [1, 10000]"));
  for (long long i = 0; i < n; ++i)
    out->push_back(NumberText(n == 1 ? lo : lo + (hi - lo) * static_cast<double>(i) / (n - 1)));
  return true;
}

}  // namespace

std::vector<std::string> SweepableFlags() {
  TrainFlags flags;
  po::options_description desc;
  flags.Add(desc, /*pw_repeatable=*/true);
  std::vector<std::string> names;
  for (const auto& option : desc.options())
    if (!NotAxes().count(option->long_name())) names.push_back(option->long_name());
  names.push_back("domain.KEY");
  return names;
}

SweepAxis ParseAxis(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(
        Cat("--axis: expected NAME=V1,V2,… or NAME=LO:HI:N, e.g. tau=0.1,0.2 (got ", Quoted(text), ")"));
  SweepAxis axis;
  axis.name = Trim(text.substr(0, eq));
  if (axis.name == "pw" || axis.name == "eval-pw" || axis.name == "seeds" || axis.name == "domain")
    throw InputError(
        Cat("--axis ", axis.name, ": this axis has its own flag: ",
            axis.name == "domain" ? "--domain toy,chain" : Cat("--", axis.name, " (see --help)")));
  const auto sweepable = SweepableFlags();
  const bool domain_option = axis.name.rfind(kDomainPrefix, 0) == 0 && axis.name.size() > 7;
  if (!domain_option && !IsShorthand(axis.name) &&
      std::find(sweepable.begin(), sweepable.end(), axis.name) == sweepable.end()) {
    std::string list;
    for (const auto& n : sweepable) list += (list.empty() ? "" : ", ") + n;
    throw InputError(Cat("--axis: unknown setting ", Quoted(axis.name), "; sweepable: ", list,
                         ", and the shorthands lambda, w-train, methods"));
  }
  for (const auto& item : Split(text.substr(eq + 1), ',')) {
    const std::string value = Trim(item);
    if (value.empty())
      throw InputError(
          Cat("--axis ", axis.name, ": empty value in ", Quoted(text), "; give V1,V2,… or LO:HI:N"));
    if (!ExpandRange(value, axis.name, &axis.values)) axis.values.push_back(value);
  }
  std::map<std::string, std::size_t> first;  // value -> its position (a set: ranges give 10 000 values)
  for (std::size_t i = 0; i < axis.values.size(); ++i)
    if (const auto [at, fresh] = first.emplace(axis.values[i], i); !fresh)
      throw InputError(Cat("--axis ", axis.name, ": ", Quoted(axis.values[i]), " is given twice (values ",
                           at->second + 1, " and ", i + 1, ")"));
  return axis;
}

void ApplyAxisValue(const std::string& name, const std::string& value, TrainFlags* flags) {
  if (name.rfind(kDomainPrefix, 0) == 0) {
    const std::string key = name.substr(std::string(kDomainPrefix).size());
    auto& options = flags->solver.domain_options;
    options.erase(std::remove_if(options.begin(), options.end(),
                                 [&](const std::string& kv) { return Trim(Split(kv, '=').front()) == key; }),
                  options.end());
    options.push_back(key + "=" + value);
    return;
  }
  // The flag's own Boost semantic parses and stores the value into `flags`, exactly as
  // `--NAME VALUE` on the command line would.
  po::options_description desc;
  flags->Add(desc, /*pw_repeatable=*/true);
  const po::option_description& option = desc.find(name, false);
  boost::any stored;
  try {
    option.semantic()->parse(stored, {value}, true);
    option.semantic()->notify(stored);
  } catch (const po::error& e) {
    throw InputError(Cat("--axis ", name, "=", value, ": ", e.what()));
  }
}

}  // namespace rdfl::cli
