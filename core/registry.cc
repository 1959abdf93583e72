#include "core/registry.h"

#include "core/error.h"

namespace rdfl {

DomainRegistry& DomainRegistry::Global() {
  static DomainRegistry registry;
  return registry;
}

void DomainRegistry::Register(std::string name, std::string description, DomainFactory factory) {
  if (name.empty()) throw InputError("domain registry: a domain needs a non-empty name");
  if (domains_.count(name)) throw InputError(Cat("domain registry: domain '", name, "' is already registered"));
  if (!factory) throw InputError(Cat("domain registry: domain '", name, "' has no factory"));
  DomainInfo info{name, std::move(description), std::move(factory)};
  domains_.emplace(std::move(name), std::move(info));
}

bool DomainRegistry::Contains(const std::string& name) const { return domains_.count(name) > 0; }

std::unique_ptr<Domain> DomainRegistry::Create(const std::string& name) const {
  const auto it = domains_.find(name);
  if (it == domains_.end())
    throw InputError(Cat("--domain: unknown domain '", name, "' (known: ", KnownNames(), ")"));
  auto domain = it->second.factory();
  domain->problem().Validate();
  return domain;
}

std::vector<DomainInfo> DomainRegistry::List() const {
  std::vector<DomainInfo> out;
  for (const auto& [name, info] : domains_) out.push_back(info);
  return out;
}

std::string DomainRegistry::KnownNames() const {
  std::string names;
  for (const auto& [name, info] : domains_) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "none registered" : names;
}

}  // namespace rdfl
