#pragma once
// The plugin ABI: what a shared library must export so that `rdfl --plugin PATH` (or
// RDFL_PLUGIN_PATH) can add its domains to the registry at startup.
//
// A plugin defines one function that registers its domains and names it with
// RDFL_PLUGIN, which emits the single extern "C" entry point `rdfl_plugin_info`:
//
//     void RegisterMyDomains(rdfl::PluginRegistrar& registrar) {
//       registrar.AddDomain("my-domain", "what it is", [](const rdfl::DomainConfig& c) {
//         return std::make_unique<MyDomain>(c);
//       });
//     }
//     RDFL_PLUGIN("my-plugin", RegisterMyDomains)
//
// Why a C struct behind one C symbol: the host reads `api_version` (the first member,
// whose layout never changes) before it touches anything C++, so a plugin built
// against other headers is refused with a message instead of crashing in a vtable.
// Bump RDFL_PLUGIN_API_VERSION whenever Domain, ModelClass, Problem, Transitions,
// LqrDomain, LinearGaussianModelClass, LqrSetting, DomainConfig or PluginRegistrar change
// layout or virtual functions (2: AddLqrDomain, LQR domains; 3: ModelClass's
// has_vector_jacobian_product / VectorJacobianProduct; 4: Problem::termination; 5: DomainConfig
// records the options read, DomainConfig::OptionsRead).
// CHANGELOG.md has every version and its migration note.
#include <string>

#include "core/registry.h"

#define RDFL_PLUGIN_API_VERSION 5

namespace rdfl {

inline constexpr int kPluginApiVersion = RDFL_PLUGIN_API_VERSION;

// Handed to the plugin's registration function. Domains are collected first and
// committed to the registry only if registration returns normally and every name is
// new, so a failing plugin leaves the registry untouched.
class PluginRegistrar {
 public:
  virtual ~PluginRegistrar() = default;
  virtual void AddDomain(std::string name, std::string description, DomainFactory factory) = 0;
  // An LQR domain (core/lqr_domain.h), registered as DomainRegistry::RegisterLqr does. The
  // default (for registrars that collect tabular domains only) throws InputError.
  virtual void AddLqrDomain(std::string name, std::string description, LqrDomainFactory factory);
};

using PluginRegisterFunction = void (*)(PluginRegistrar& registrar);

}  // namespace rdfl

extern "C" {
// Plain data with C layout; api_version first.
struct RdflPluginInfo {
  int api_version;
  const char* name;
  rdfl::PluginRegisterFunction register_domains;
};
}

// The name of the entry point the loader looks up with dlsym.
#define RDFL_PLUGIN_ENTRY_POINT "rdfl_plugin_info"

#define RDFL_PLUGIN(plugin_name, register_function)                                             \
  extern "C" __attribute__((visibility("default"))) const RdflPluginInfo* rdfl_plugin_info() {  \
    static const RdflPluginInfo info{RDFL_PLUGIN_API_VERSION, plugin_name, &register_function}; \
    return &info;                                                                               \
  }
