#include "core/domain_defaults.h"

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

namespace {

int IntField(const std::string& text, const std::string& key) {
  const long long v = ParseInt(text, "--" + key);
  if (v < 1 || v > 1000000) throw InputError(Cat("--", key, ": must be in [1, 1000000] (got ", text, ")"));
  return static_cast<int>(v);
}

}  // namespace

DomainDefaults EngineDefaults(int num_bases) {
  DomainDefaults d;
  if (num_bases <= 2) return d;
  d.w_train = "1";
  for (int k = 1; k < num_bases; ++k) d.w_train += "/0";
  d.pw = "simplex:4";
  return d;
}

DomainDefaults DefaultsValidFor(DomainDefaults d, int num_bases) {
  const DomainDefaults two_bases, engine = EngineDefaults(num_bases);
  if (d.w_train == two_bases.w_train) d.w_train = engine.w_train;
  if (d.pw == two_bases.pw) d.pw = engine.pw;
  return d;
}

bool operator==(const DomainDefaults& a, const DomainDefaults& b) {
  return a.w_train == b.w_train && a.pw == b.pw && a.pw_points == b.pw_points && a.lambda == b.lambda &&
         a.learning_rate == b.learning_rate && a.iterations == b.iterations && a.restarts == b.restarts;
}

std::vector<std::pair<std::string, std::string>> DefaultsFields(const DomainDefaults& d) {
  return {{"w-train", d.w_train},
          {"pw", d.pw},
          {"pw-points", std::to_string(d.pw_points)},
          {"lambda", RoundTripText(d.lambda)},
          {"learning-rate", RoundTripText(d.learning_rate)},
          {"iterations", std::to_string(d.iterations)},
          {"restarts", std::to_string(d.restarts)}};
}

void SetDefaultsField(const std::string& key, const std::string& text, DomainDefaults* d) {
  if (key == "w-train") {
    d->w_train = text;
  } else if (key == "pw") {
    d->pw = text;
  } else if (key == "pw-points") {
    d->pw_points = IntField(text, key);
  } else if (key == "lambda") {
    d->lambda = ParseDouble(text, "--lambda");
  } else if (key == "learning-rate") {
    d->learning_rate = ParseDouble(text, "--learning-rate");
  } else if (key == "iterations") {
    d->iterations = IntField(text, key);
  } else if (key == "restarts") {
    d->restarts = IntField(text, key);
  } else {
    std::string known;
    for (const auto& [k, v] : DefaultsFields({})) known += (known.empty() ? "" : ", ") + k;
    throw InputError(Cat("domain defaults: unknown field '", key, "' (known: ", known, ")"));
  }
}

DomainDefaults DefaultsFrom(const std::vector<std::pair<std::string, std::string>>& fields) {
  DomainDefaults d;
  for (const auto& [key, text] : fields) SetDefaultsField(key, text, &d);
  return d;
}

}  // namespace rdfl
