#pragma once
// rdfl.Domain: one domain instance (registered by name, from a plugin, or built from
// arrays by rdfl.TabularDomain), with what a caller needs to know about it. Python holds
// it by shared_ptr, so an Objective keeps its domain alive.
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/domain.h"

namespace rdfl::python {

struct PyDomain {
  std::unique_ptr<Domain> domain;
  std::string name;                  // the registry name ("tabular" for arrays)
  std::vector<std::string> options;  // "key=value", as --domain-option gives them
  std::uint64_t seed = 0;            // the instance seed; the default seed of train()
};

// DomainRegistry::Global().Create(name, {seed, options}), as `--domain` does.
// Option values become text like keywords do (flags.h).
std::shared_ptr<PyDomain> MakeRegisteredDomain(const std::string& name, pybind11::handle seed,
                                               const pybind11::kwargs& options);

void BindDomain(pybind11::module_& m);

}  // namespace rdfl::python
