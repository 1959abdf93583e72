#pragma once
// Construction options of a domain instance: a seed (patients, noise, sampled data:
// anything that varies between the paper's "seeds") and key=value options from
// `--domain-option`. Getters validate ranges; after construction the registry rejects
// keys the domain never asked for, listing the ones it accepts.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rdfl {

// One option a domain's factory read: what `rdfl domains --defaults` prints and what
// test/domains/domain_options_test.cc builds at both ends of its range.
struct DomainOption {
  enum class Kind { kNumber, kInteger, kChoice, kText };
  std::string key;
  Kind kind = Kind::kText;
  double lo = 0.0, hi = 0.0;         // kNumber, kInteger: the accepted closed range
  std::string default_text;          // the value when the option is not given ("" for kText)
  std::vector<std::string> choices;  // kChoice: the accepted values
  std::string description;           // "integer in [4, 60], default 9"
};

class DomainConfig {
 public:
  std::uint64_t seed = 0;

  // Parses "key=value"; throws InputError naming --domain-option.
  void Set(const std::string& key_equals_value);
  void Set(const std::string& key, const std::string& value);

  double GetDouble(const std::string& key, double fallback, double lo, double hi) const;
  int GetInt(const std::string& key, int fallback, int lo, int hi) const;
  std::string GetString(const std::string& key, const std::string& fallback,
                        const std::vector<std::string>& accepted) const;
  // Free-form text (e.g. a directory); "" when the option is absent.
  std::string GetText(const std::string& key, const std::string& description) const;

  // Throws InputError if an option was given that the domain did not read.
  void CheckAllUsed(const std::string& domain) const;

  // Every option read so far, in the order first read (a factory's options, after Create).
  const std::vector<DomainOption>& OptionsRead() const { return read_; }

 private:
  // Records the option (once) and returns its given value, "" when absent.
  std::string Note(DomainOption option) const;
  std::map<std::string, std::string> values_;
  mutable std::vector<DomainOption> read_;
};

}  // namespace rdfl
