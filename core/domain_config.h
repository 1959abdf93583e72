#pragma once
// Construction options of a domain instance: a seed (patients, noise, sampled data:
// anything that varies between the paper's "seeds") and key=value options from
// `--domain-option`. Getters validate ranges; after construction the registry rejects
// keys the domain never asked for, listing the ones it accepts.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rdfl {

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

 private:
  std::string Note(const std::string& key, const std::string& description) const;
  std::map<std::string, std::string> values_;
  mutable std::set<std::string> used_;
  mutable std::map<std::string, std::string> accepted_;  // key -> description, for errors
};

}  // namespace rdfl
