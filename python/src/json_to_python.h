#pragma once
// nlohmann::json -> Python objects (dict, list, str, int, float, bool, None), so that the
// binding's results are the CLI's JSON documents themselves, built by the same code
// (experiments/io/json_io.h, experiments/api/train_settings.h), not a second serialiser.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace rdfl::python {

pybind11::object ToPython(const nlohmann::json& j);

}  // namespace rdfl::python
