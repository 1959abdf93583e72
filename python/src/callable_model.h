#pragma once
// rdfl.TabularDomain(model=f, jacobian=df): the user's own model class as two Python
// callables, θ ↦ P_θ and θ ↦ ∂P_θ/∂θ, on the file domain's MDP arrays.
//
// The derivative is the user's: rdfl's gradients are exact (IFT on exact ∂P/∂θ), so a
// model without `jacobian` is refused rather than differentiated by finite differences.
// The Jacobian is checked once at θ0 against central differences of `model`, to catch
// a wrong one (sign, transposition, a missing factor) when the domain is built instead
// of as a wrong gradient later.
//
// P_θ's sparsity pattern is fixed when the domain is built: the non-zeros of model(θ0),
// of every jacobian(θ0)[j] and of `pattern` if given. A later P_θ with a non-zero
// outside it is a ValueError saying so. Both callables are called with the GIL held
// (taken from whichever engine thread asks); the last θ's results are cached, so the
// ⌈p/8⌉ Jet passes of one gradient call each callable once. An exception raised by a
// callable propagates through the engine unchanged (pybind11::error_already_set).
#include <pybind11/pybind11.h>

namespace rdfl::python {

void BindCallableModelDomain(pybind11::module_& m);

}  // namespace rdfl::python
