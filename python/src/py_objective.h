#pragma once
// rdfl.Objective: the DF or RDF objective J(θ) of one domain as a Python callable with
// its θ-gradient (experiments/method/objective.h), for any optimiser. J is maximised by rdfl;
// minimisers take (-J, -∇J) (docs/python.md).
#include <pybind11/pybind11.h>

namespace rdfl::python {

void BindObjective(pybind11::module_& m);

}  // namespace rdfl::python
