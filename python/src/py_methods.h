#pragma once
// The module's functions: domains, load_plugin, train, evaluate, gradcheck, and the rows
// of a sweep folder. Each resolves its keywords like the CLI command of the same name
// and returns that command's JSON document as Python objects.
#include <pybind11/pybind11.h>

namespace rdfl::python {

void BindMethods(pybind11::module_& m);

}  // namespace rdfl::python
