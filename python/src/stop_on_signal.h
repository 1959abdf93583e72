#pragma once
// Ctrl-C during a long call of the binding (rdfl.train). The call runs without the GIL, so
// Python's signal handlers (KeyboardInterrupt) would only run once it returned, long
// after the key was pressed and with the result thrown away. The token takes the GIL back
// for a moment at each poll (between Adam steps, core/stop_token.h), runs the handlers
// (PyErr_CheckSignals) and turns what they raise into a stop request: the first a stop
// whose partial result is scored, the second a stop without scoring. Python's wrapper
// then raises rdfl.TrainingInterrupted (a KeyboardInterrupt) carrying the partial result.
#include <pybind11/pybind11.h>

#include <memory>

#include "core/stop_token.h"

namespace rdfl::python {

class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  // Polled from the thread that released the GIL; lives as long as this object.
  StopToken Token();

  // With the GIL held, after the call: a handler's exception other than KeyboardInterrupt
  // (a SIGTERM handler raising SystemExit, say) is raised again, with `result` attached as
  // its attribute `result`; KeyboardInterrupt is left to the wrapper (result["interrupted"]).
  void RaiseOther(const pybind11::object& result);

  // Python code of the user's that runs inside training (a TabularDomain's model
  // function) runs the signal handlers itself, so Ctrl-C raises KeyboardInterrupt there.
  // With `error` such a KeyboardInterrupt, called with the GIL held: true if a training
  // is running (a StopOnSignal is alive) and takes it as its stop request, in which case
  // the callback is to be called again (a model function is pure: θ ↦ P_θ); false, to
  // let it propagate, otherwise and from the third on.
  static bool Absorb(const pybind11::error_already_set& error);

 private:
  StopToken::Level Poll();
  int raised_ = 0;                                      // exceptions the handlers raised
  std::unique_ptr<pybind11::error_already_set> other_;  // the first that was not KeyboardInterrupt
};

// call() (a Python callback, the GIL held), made again after a KeyboardInterrupt that a
// running training takes as its stop request (StopOnSignal::Absorb); other errors propagate.
template <class Call>
pybind11::object CallAgainAfterStop(const Call& call) {
  for (;;) {
    try {
      return call();
    } catch (const pybind11::error_already_set& error) {
      if (!StopOnSignal::Absorb(error)) throw;
    }
  }
}

}  // namespace rdfl::python
