#pragma once
// How rdfl's errors reach Python: InputError -> ValueError, NumericalError ->
// rdfl.NumericalError (a RuntimeError), with the engine's one-line messages, their CLI flags
// spelled as the Python keywords (`--lambda` -> `lam`, `--w-train` -> `w_train`).
#include <pybind11/pybind11.h>

namespace rdfl::python {

void RegisterErrors(pybind11::module_& m);

}  // namespace rdfl::python
