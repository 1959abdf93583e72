#include "errors.h"

#include <cctype>
#include <string>

#include "core/error.h"

namespace py = pybind11;

namespace rdfl::python {

// The engine's messages name the CLI's flags (`--lambda: must be in …`); from Python the
// same setting is a keyword (`lam`, `w_train`, `pw_points`): every `--flag-name` token
// reads as its keyword, '-' spelled '_', and --lambda as lam (docs/python.md); text
// between backquotes (a shell command to run instead) is kept as written.
std::string PythonSpelling(const std::string& message) {
  std::string out;
  out.reserve(message.size());
  bool quoted = false;
  for (std::size_t i = 0; i < message.size();) {
    if (message[i] == '`') quoted = !quoted;
    const bool starts = !quoted && message.compare(i, 2, "--") == 0 && i + 2 < message.size() &&
                        std::islower(static_cast<unsigned char>(message[i + 2])) &&
                        (i == 0 || !std::isalnum(static_cast<unsigned char>(message[i - 1])));
    if (!starts) {
      out += message[i++];
      continue;
    }
    std::size_t j = i + 2;
    std::string key;
    while (j < message.size() && (std::isalnum(static_cast<unsigned char>(message[j])) || message[j] == '-'))
      key += message[j] == '-' ? '_' : message[j], ++j;
    out += key == "lambda" ? "lam" : key;
    i = j;
  }
  return out;
}

void RegisterErrors(py::module_& m) {
  static py::exception<NumericalError> numerical(m, "NumericalError", PyExc_RuntimeError);
  numerical.attr("__doc__") =
      "A numerical failure (non-convergence, a singular system, NaN), with where it happened; a "
      "RuntimeError. Bad input is ValueError.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, PythonSpelling(e.what()).c_str());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical.ptr(), PythonSpelling(e.what()).c_str());
    }
  });
}

}  // namespace rdfl::python
