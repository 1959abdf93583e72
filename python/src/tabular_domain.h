#pragma once
// rdfl.TabularDomain: the Matrix Market file domain's MDP and model class (a softmax
// mixture of kernels, domains/file/file_domain.h) built from NumPy / SciPy arrays
// instead of files, then validated like a plugin's domain (core/model_validation.h).
#include <pybind11/pybind11.h>

#include "domains/file/file_domain.h"

namespace rdfl::python {

void BindTabularDomain(pybind11::module_& m);

// The MDP part of a tabular domain from arrays (P_true, rewards, d0, γ, τ; no kernels),
// each argument checked and named: shared by kernels= and model= (callable_model.cc).
// `terminates`: None or "none" (every row sums to one), "any", or a sequence of rows s*m + a
// whose missing mass terminates (Problem::termination).
FileDomainInput TabularMdpInput(pybind11::handle P_true, pybind11::handle rewards, pybind11::handle d0,
                                double gamma, double tau, pybind11::handle terminates);

}  // namespace rdfl::python
