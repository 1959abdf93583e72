#pragma once
// The domain registry. Domains are registered explicitly at startup
// (RegisterBuiltinDomains() in domains/, plugins later) rather than through static
// initialisers, which the linker drops from static libraries.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/domain_config.h"

namespace rdfl {

using DomainFactory = std::function<std::unique_ptr<Domain>(const DomainConfig&)>;

struct DomainInfo {
  std::string name;
  std::string description;
  DomainFactory factory;
};

// Checks the domain's shapes and its true MDP; throws InputError naming the domain.
void ValidateDomain(const Domain& domain, const std::string& name);

class DomainRegistry {
 public:
  static DomainRegistry& Global();

  // Throws InputError on an empty or duplicate name.
  void Register(std::string name, std::string description, DomainFactory factory);
  bool Contains(const std::string& name) const;
  // Builds and validates an instance. Throws InputError listing the known names when
  // `name` is unknown, or the accepted options when `config` has one the domain lacks.
  std::unique_ptr<Domain> Create(const std::string& name, const DomainConfig& config = {}) const;
  std::vector<DomainInfo> List() const;  // sorted by name
  std::string KnownNames() const;        // "a, b, c"

 private:
  std::map<std::string, DomainInfo> domains_;
};

}  // namespace rdfl
