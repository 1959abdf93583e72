#pragma once
// Errors raised inside a plugin's code say which plugin raised them. Every call from
// the engine into a plugin domain (its factory, Domain and ModelClass methods: FitMle,
// Transitions, SimulatedReturn, …) goes through a forwarding wrapper that catches what
// the plugin throws and rethrows it as
//     domain 'NAME': <message> [plugin PATH]
// NumericalError stays NumericalError (exit 3); InputError and every other exception
// (std::runtime_error, std::bad_alloc, a non-standard throw) become InputError (exit 2),
// never the CLI's "internal error" (exit 4). The wrapper adds one virtual call and a
// zero-cost try block per call; the model's inner loops are untouched.
#include <memory>
#include <string>

#include "core/domain.h"
#include "core/registry.h"

namespace rdfl {

// `message` with "domain 'NAME': " in front (unless it starts so) and " [plugin PATH]"
// behind (unless it ends so).
std::string AttributeToPlugin(const std::string& message, const std::string& domain, const std::string& path);

// Call from inside a catch block: rethrows the exception in flight, attributed.
[[noreturn]] void RethrowAttributed(const std::string& domain, const std::string& path);

// Runs `call` (a call into plugin code), attributing whatever it throws: what both
// families' wrappers (plugin_attribution.cc, plugin_attribution_lqr.cc) put around each call.
template <class F>
decltype(auto) Attributed(const std::string& name, const std::string& path, F&& call) {
  try {
    return call();
  } catch (...) {
    RethrowAttributed(name, path);
  }
}

// Wraps a plugin domain so that every call into it is attributed.
std::unique_ptr<Domain> AttributeErrors(std::unique_ptr<Domain> domain, std::string name, std::string path);

// The factory as the registry sees a plugin's: construction attributed, then the
// model validator (core/model_validation.h) on the instance, then the wrapper above.
DomainFactory AttributedValidatingFactory(DomainFactory factory, std::string name, std::string path);

// The same for a plugin's LQR domain (core/plugin_attribution_lqr.cc): construction, the
// model class, FitMle and the simulator's steps attributed; CreateLqr validates it.
LqrDomainFactory AttributedLqrFactory(LqrDomainFactory factory, std::string name, std::string path);

}  // namespace rdfl
