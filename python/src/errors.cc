#include "errors.h"

#include "core/error.h"

namespace py = pybind11;

namespace rdfl::python {

void RegisterErrors(py::module_& m) {
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace rdfl::python
