#include "core/domain_config.h"

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

void DomainConfig::Set(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(Cat("--domain-option: expected key=value (got ", Quoted(kv), ")"));
  Set(Trim(kv.substr(0, eq)), Trim(kv.substr(eq + 1)));
}

void DomainConfig::Set(const std::string& key, const std::string& value) {
  // An empty value is input, not absence: `dir=` must not mean "the built-in example".
  if (key.empty())
    throw InputError(
        Cat("--domain-option: expected key=value with a non-empty key (got =", Quoted(value), ")"));
  if (value.empty())
    throw InputError(Cat("--domain-option ", Quoted(key),
                         ": empty value (give key=VALUE, or leave the option out for its "
                         "default)"));
  if (values_.count(key)) throw InputError(Cat("--domain-option: ", Quoted(key), " is given twice"));
  values_[key] = value;
}

std::string DomainConfig::Note(DomainOption option) const {
  bool known = false;
  for (const DomainOption& o : read_) known = known || o.key == option.key;
  const auto it = values_.find(option.key);
  const std::string value = it == values_.end() ? std::string() : it->second;
  if (!known) read_.push_back(std::move(option));
  return value;
}

double DomainConfig::GetDouble(const std::string& key, double fallback, double lo, double hi) const {
  const std::string range = Cat("[", lo, ", ", hi, "]");
  const std::string v = Note({key,
                              DomainOption::Kind::kNumber,
                              lo,
                              hi,
                              Cat(fallback),
                              {},
                              Cat("number in ", range, ", default ", fallback)});
  if (v.empty()) return fallback;
  const double x = ParseDouble(v, Cat("--domain-option ", key));
  if (x < lo || x > hi)
    throw InputError(Cat("--domain-option ", key, ": must be in ", range, " (got ", v, ")"));
  return x;
}

int DomainConfig::GetInt(const std::string& key, int fallback, int lo, int hi) const {
  const std::string range = Cat("[", lo, ", ", hi, "]");
  const std::string v = Note({key,
                              DomainOption::Kind::kInteger,
                              static_cast<double>(lo),
                              static_cast<double>(hi),
                              Cat(fallback),
                              {},
                              Cat("integer in ", range, ", default ", fallback)});
  if (v.empty()) return fallback;
  const long long x = ParseInt(v, Cat("--domain-option ", key));
  if (x < lo || x > hi)
    throw InputError(Cat("--domain-option ", key, ": must be in ", range, " (got ", v, ")"));
  return static_cast<int>(x);
}

std::string DomainConfig::GetString(const std::string& key, const std::string& fallback,
                                    const std::vector<std::string>& accepted) const {
  std::string list;
  for (const auto& a : accepted) list += (list.empty() ? "" : ", ") + a;
  const std::string v = Note({key, DomainOption::Kind::kChoice, 0.0, 0.0, fallback, accepted,
                              Cat("one of ", list, ", default ", fallback)});
  if (v.empty()) return fallback;
  for (const auto& a : accepted)
    if (a == v) return v;
  throw InputError(Cat("--domain-option ", key, ": unknown value ", Quoted(v), " (accepted: ", list, ")"));
}

std::string DomainConfig::GetText(const std::string& key, const std::string& description) const {
  return Note({key, DomainOption::Kind::kText, 0.0, 0.0, "", {}, description});
}

void DomainConfig::CheckAllUsed(const std::string& domain) const {
  for (const auto& [key, value] : values_) {
    bool used = false;
    for (const DomainOption& o : read_) used = used || o.key == key;
    if (used) continue;
    std::string known;
    for (const DomainOption& o : read_)
      known += Cat(known.empty() ? "" : "; ", o.key, " (", o.description, ")");
    throw InputError(Cat("--domain-option: domain ", Quoted(domain), " has no option ", Quoted(key),
                         " (accepted: ", known.empty() ? "none" : known, ")"));
  }
}

}  // namespace rdfl
