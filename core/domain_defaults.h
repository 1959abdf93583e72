#pragma once
// The settings a domain suggests for its experiments, as one named struct, and its fields
// as (flag, text) pairs: `rdfl domains --defaults` prints them through DefaultsFields, and
// the text parses back to the same struct (SetDefaultsField; test/domains/domain_defaults_test.cc).
#include <string>
#include <utility>
#include <vector>

namespace rdfl {

// Overridable from the CLI by the flag of the same name. Domains set the fields they
// change by name (`d.restarts = 8`), never by position, so adding or reordering fields
// cannot shift one domain's value into another field.
struct DomainDefaults {
  std::string w_train = "1";         // --w-train
  std::string pw = "uniform:0.5:1";  // --pw
  int pw_points = 11;                // --pw-points
  double lambda = 1.0;               // --lambda
  double learning_rate = 0.05;       // --learning-rate: Adam step, in units of θ
  int iterations = 100;              // --iterations
  int restarts = 4;                  // --restarts
};

// The engine's defaults for K reward bases. K ≤ 2: DomainDefaults{}. K > 2: the same intent
// as a K-vector, w_train all weight on basis 1 ("1/0/0" for K = 3) and P(w) the simplex
// lattice "simplex:4" (15 points for K = 3); the K = 2 texts would be refused by the
// K-preference parser on a flag the user never typed.
DomainDefaults EngineDefaults(int num_bases);
// `d` with every field left at its K = 2 engine default (w_train "1", pw "uniform:0.5:1")
// replaced by EngineDefaults(num_bases)'s; fields the domain set are kept. Every domain's
// defaults() is read through it (Domain, BasicDomain, LqrDomain, the plugin wrappers).
DomainDefaults DefaultsValidFor(DomainDefaults d, int num_bases);

bool operator==(const DomainDefaults& a, const DomainDefaults& b);
inline bool operator!=(const DomainDefaults& a, const DomainDefaults& b) { return !(a == b); }

// A domain's defaults from (flag, text) pairs, the vocabulary of `--config` files and of
// `rdfl domains --defaults`: DefaultsFrom({{"w-train", "0.75"}, {"restarts", "4"}}). Each pair
// is set by SetDefaultsField (by name, parsed, InputError naming an unknown key); fields not
// named keep DomainDefaults{}'s.
DomainDefaults DefaultsFrom(const std::vector<std::pair<std::string, std::string>>& fields);

// Every field, in declaration order, as (flag name without "--", the text the flag takes);
// numbers are written so that they parse back to the same double.
std::vector<std::pair<std::string, std::string>> DefaultsFields(const DomainDefaults& defaults);
// Sets the field of flag `key` from `text`; InputError naming the key (and, for an unknown
// key, the known ones) if either is bad.
void SetDefaultsField(const std::string& key, const std::string& text, DomainDefaults* defaults);

}  // namespace rdfl
