#pragma once
// rdfl.TabularDomain: the Matrix Market file domain's MDP and model class (a softmax
// mixture of kernels, domains/file/file_domain.h) built from NumPy / SciPy arrays
// instead of files, then validated like a plugin's domain (core/model_validation.h).
#include <pybind11/pybind11.h>

namespace rdfl::python {

void BindTabularDomain(pybind11::module_& m);

}  // namespace rdfl::python
