#include "core/registry.h"

#include "core/error.h"

namespace rdfl {

DomainRegistry& DomainRegistry::Global() {
  static DomainRegistry registry;
  return registry;
}

void DomainRegistry::Insert(DomainInfo info) {
  if (info.name.empty()) throw InputError("domain registry: a domain needs a non-empty name");
  if (domains_.count(info.name))
    throw InputError(Cat("domain registry: domain '", info.name, "' is already registered"));
  if (!info.factory && !info.lqr_factory)
    throw InputError(Cat("domain registry: domain '", info.name, "' has no factory"));
  std::string name = info.name;
  domains_.emplace(std::move(name), std::move(info));
}

void DomainRegistry::Register(std::string name, std::string description, DomainFactory factory) {
  Insert({std::move(name), std::move(description), std::move(factory), DomainFamily::kTabular, nullptr});
}

void DomainRegistry::RegisterLqr(std::string name, std::string description, LqrDomainFactory factory) {
  Insert({std::move(name), std::move(description), nullptr, DomainFamily::kLqr, std::move(factory)});
}

bool DomainRegistry::Contains(const std::string& name) const { return domains_.count(name) > 0; }

const DomainInfo& DomainRegistry::Find(const std::string& name) const {
  const auto it = domains_.find(name);
  if (it == domains_.end())
    throw InputError(Cat("--domain: unknown domain ", Quoted(name), " (known: ", KnownNames(), ")"));
  return it->second;
}

DomainFamily DomainRegistry::Family(const std::string& name) const { return Find(name).family; }

std::unique_ptr<LqrDomain> DomainRegistry::CreateLqr(const std::string& name,
                                                     const DomainConfig& config) const {
  const DomainInfo& info = Find(name);
  if (info.family != DomainFamily::kLqr)
    throw InputError(Cat("--domain: ", Quoted(name), " is a tabular domain; this needs an LQR domain"));
  auto domain = info.lqr_factory(config);
  if (!domain) throw InputError(Cat("domain '", name, "': its factory returned nothing"));
  config.CheckAllUsed(name);
  ValidateLqrDomain(*domain, name);
  return domain;
}

std::unique_ptr<Domain> DomainRegistry::Create(const std::string& name, const DomainConfig& config) const {
  const DomainInfo& info = Find(name);
  if (info.family != DomainFamily::kTabular)
    throw InputError(Cat("--domain: ", Quoted(name),
                         " is an LQR domain (family lqr); this command or "
                         "option needs a tabular domain"));
  auto domain = info.factory(config);
  if (!domain) throw InputError(Cat("domain '", name, "': its factory returned nothing"));
  config.CheckAllUsed(name);
  ValidateDomain(*domain, name);
  return domain;
}

void ValidateDomain(const Domain& domain, const std::string& name) {
  const Problem& model = domain.problem();
  const Problem& truth = domain.true_problem();
  model.Validate();
  if (&truth != &model) truth.Validate();
  const std::string what = Cat("domain '", name, "'");
  if (truth.num_actions != model.num_actions || truth.num_bases() != model.num_bases())
    throw InputError(Cat(what, ": the true MDP must have the model's actions and reward bases"));
  const auto pattern = domain.model().pattern();
  pattern->Validate(Cat(what, " model pattern"));
  if (pattern->rows != model.num_rows() || pattern->cols != model.num_states)
    throw InputError(Cat(what, ": the model's transitions must be (n*m) x n = ", model.num_rows(), " x ",
                         model.num_states, " (got ", pattern->rows, " x ", pattern->cols, ")"));
  const TransitionsD& P = domain.true_transitions();
  if (P.rows() != truth.num_rows() || P.cols() != truth.num_states)
    throw InputError(Cat(what, ": the true transitions must be ", truth.num_rows(), " x ", truth.num_states));
  ValidateTransitions(P, truth.num_actions, Cat(what, " true transitions"));
  try {
    CheckTermination(P, truth.termination, truth.num_actions, Cat(what, " true transitions"));
  } catch (const NumericalError& e) {
    throw InputError(e.what());  // the domain's P* or its declaration is wrong: the author's to fix
  }
  if (const QLift* L = domain.q_lift())
    ValidateQLift(*L, truth.num_states, model.num_states, what);
  else if (truth.num_states != model.num_states)
    throw InputError(Cat(what, ": a true MDP with other states than the model's needs a q_lift()"));
}

std::vector<DomainInfo> DomainRegistry::List() const {
  std::vector<DomainInfo> out;
  for (const auto& [name, info] : domains_) out.push_back(info);
  return out;
}

std::vector<DomainInfo> DomainRegistry::List(DomainFamily family) const {
  std::vector<DomainInfo> out;
  for (const auto& [name, info] : domains_)
    if (info.family == family) out.push_back(info);
  return out;
}

std::string DomainRegistry::KnownNames() const {
  std::string names;
  for (const auto& [name, info] : domains_) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "none registered" : names;
}

}  // namespace rdfl
