#include "stop_on_signal.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {
// The StopOnSignal of the training now running, if any (read and written with the GIL held).
StopOnSignal* g_active = nullptr;
}  // namespace

StopOnSignal::StopOnSignal() {
  if (!g_active) g_active = this;
}

StopOnSignal::~StopOnSignal() {
  if (g_active == this) g_active = nullptr;
}

bool StopOnSignal::Absorb(const py::error_already_set& error) {
  if (!g_active || !error.matches(PyExc_KeyboardInterrupt) || g_active->raised_ >= 2) return false;
  ++g_active->raised_;
  return true;
}

StopToken StopOnSignal::Token() {
  return StopToken([this] { return Poll(); });
}

StopToken::Level StopOnSignal::Poll() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) {
    ++raised_;
    if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt) || other_)
      PyErr_Clear();
    else
      other_ = std::make_unique<py::error_already_set>();  // fetches (and clears) it
  }
  return raised_ >= 2 ? StopToken::kStopUnscored : raised_ == 1 ? StopToken::kStop : StopToken::kRun;
}

void StopOnSignal::RaiseOther(const py::object& result) {
  if (!other_) return;
  py::error_already_set error = std::move(*other_);
  other_.reset();
  if (PyObject_SetAttrString(error.value().ptr(), "result", result.ptr()) != 0) PyErr_Clear();
  throw error;
}

}  // namespace rdfl::python
