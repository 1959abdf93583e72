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
#include "core/lqr_domain.h"

namespace rdfl {

using DomainFactory = std::function<std::unique_ptr<Domain>(const DomainConfig&)>;
using LqrDomainFactory = std::function<std::unique_ptr<LqrDomain>(const DomainConfig&)>;

// One registered name: a tabular domain (factory) or an LQR domain (lqr_factory).
struct DomainInfo {
  std::string name;
  std::string description;
  DomainFactory factory;
  DomainFamily family = DomainFamily::kTabular;
  LqrDomainFactory lqr_factory;
};

// Checks the domain's shapes and its true MDP; throws InputError naming the domain.
void ValidateDomain(const Domain& domain, const std::string& name);

class DomainRegistry {
 public:
  static DomainRegistry& Global();

  // Throws InputError on an empty or duplicate name.
  void Register(std::string name, std::string description, DomainFactory factory);
  void RegisterLqr(std::string name, std::string description, LqrDomainFactory factory);
  bool Contains(const std::string& name) const;
  // InputError listing the known names when `name` is unknown.
  DomainFamily Family(const std::string& name) const;
  // Builds and validates an instance. Throws InputError listing the known names when
  // `name` is unknown, or the accepted options when `config` has one the domain lacks;
  // Create on an LQR domain (and CreateLqr on a tabular one) names the family it needs.
  std::unique_ptr<Domain> Create(const std::string& name, const DomainConfig& config = {}) const;
  std::unique_ptr<LqrDomain> CreateLqr(const std::string& name, const DomainConfig& config = {}) const;
  std::vector<DomainInfo> List() const;                     // sorted by name, every family
  std::vector<DomainInfo> List(DomainFamily family) const;  // sorted by name, one family
  std::string KnownNames() const;                           // "a, b, c"

 private:
  const DomainInfo& Find(const std::string& name) const;
  void Insert(DomainInfo info);
  std::map<std::string, DomainInfo> domains_;
};

}  // namespace rdfl
