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

bool operator==(const DomainDefaults& a, const DomainDefaults& b);
inline bool operator!=(const DomainDefaults& a, const DomainDefaults& b) { return !(a == b); }

// Every field, in declaration order, as (flag name without "--", the text the flag takes);
// numbers are written so that they parse back to the same double.
std::vector<std::pair<std::string, std::string>> DefaultsFields(const DomainDefaults& defaults);
// Sets the field of flag `key` from `text`; InputError naming the key (and, for an unknown
// key, the known ones) if either is bad.
void SetDefaultsField(const std::string& key, const std::string& text, DomainDefaults* defaults);

}  // namespace rdfl
