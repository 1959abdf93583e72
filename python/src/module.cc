// rdfl._rdfl, the extension behind `import rdfl` (docs/python.md). The public API, with
// keyword arguments and NumPy/SciPy conveniences, is rdfl/__init__.py on top of it.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "callable_model.h"
#include "core/plugin_loader.h"
#include "domains/builtin.h"
#include "errors.h"
#include "experiments/api/allocator.h"
#include "flags.h"
#include "malloc_priming.h"
#include "py_domain.h"
#include "py_methods.h"
#include "py_objective.h"
#include "tabular_domain.h"

PYBIND11_MODULE(_rdfl, m) {
  m.doc() = "rdfl's engine (robust decision-focused model-based RL); use the rdfl package";
  m.attr("malloc_primed") = rdfl::python::PrimeMallocThresholds();
  rdfl::python::RegisterErrors(m);
  rdfl::RegisterBuiltinDomains();
  rdfl::python::BindDomain(m);
  rdfl::python::BindObjective(m);
  rdfl::python::BindMethods(m);
  rdfl::python::BindTabularDomain(m);
  rdfl::python::BindCallableModelDomain(m);
  m.def("plugin_paths_from_environment", &rdfl::PluginPathsFromEnvironment);
  m.def("configure_allocator", &rdfl::cli::ConfigureAllocator);
  m.def("_flag_text", &rdfl::python::FlagText, pybind11::arg("value"), pybind11::arg("key"));
}
