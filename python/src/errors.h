#pragma once
// How rdfl's errors reach Python: InputError -> ValueError, NumericalError ->
// rdfl.NumericalError (a RuntimeError), with the engine's one-line messages unchanged.
#include <pybind11/pybind11.h>

namespace rdfl::python {

void RegisterErrors(pybind11::module_& m);

}  // namespace rdfl::python
