#pragma once
namespace rdfl {
// Registers rdfl's built-in domains in DomainRegistry::Global(). Idempotent.
void RegisterBuiltinDomains();
}  // namespace rdfl
