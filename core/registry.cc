#include "core/registry.h"

#include "core/error.h"

namespace rdfl {

DomainRegistry& DomainRegistry::Global() {
  static DomainRegistry registry;
  return registry;
}

void DomainRegistry::Register(std::string name, std::string description, DomainFactory factory) {
  if (name.empty()) throw InputError("domain registry: a domain needs a non-empty name");
  if (domains_.count(name))
    throw InputError(Cat("domain registry: domain '", name, "' is already registered"));
  if (!factory) throw InputError(Cat("domain registry: domain '", name, "' has no factory"));
  DomainInfo info{name, std::move(description), std::move(factory)};
  domains_.emplace(std::move(name), std::move(info));
}

bool DomainRegistry::Contains(const std::string& name) const { return domains_.count(name) > 0; }

std::unique_ptr<Domain> DomainRegistry::Create(const std::string& name, const DomainConfig& config) const {
  const auto it = domains_.find(name);
  if (it == domains_.end())
    throw InputError(Cat("--domain: unknown domain ", Quoted(name), " (known: ", KnownNames(), ")"));
  auto domain = it->second.factory(config);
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

std::string DomainRegistry::KnownNames() const {
  std::string names;
  for (const auto& [name, info] : domains_) names += (names.empty() ? "" : ", ") + name;
  return names.empty() ? "none registered" : names;
}

}  // namespace rdfl
