#pragma once
// Loading domain plugins (core/plugin_api.h) into the registry at startup: from
// `--plugin PATH` flags and from the colon-separated RDFL_PLUGIN_PATH variable.
#include <string>
#include <vector>

#include "core/registry.h"

namespace rdfl {

// dlopens `path`, checks its entry point and API version, runs its registration and
// commits its domains to `registry`; each domain's factory is wrapped so that every
// instance also passes ValidateDomainModel (core/model_validation.h). Loading the same
// file twice is a no-op. Throws InputError naming the path: the file cannot be loaded,
// it has no entry point, its API version differs from the host's, registration threw,
// or a domain name is empty or already registered.
void LoadPlugin(const std::string& path, DomainRegistry& registry = DomainRegistry::Global());

// The plugin paths in RDFL_PLUGIN_PATH (empty entries skipped), in order.
std::vector<std::string> PluginPathsFromEnvironment();

// Removes every `--plugin PATH` and `--plugin=PATH` from args and returns the paths in
// order. Throws InputError if --plugin has no value.
std::vector<std::string> TakePluginFlags(std::vector<std::string>* args);

// The plugin file a registered domain came from, or "" for a built-in domain.
std::string PluginOrigin(const std::string& domain);

}  // namespace rdfl
