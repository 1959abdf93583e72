#include "core/plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/plugin_api.h"
#include "core/plugin_attribution.h"
#include "core/regular_file.h"

namespace rdfl {

namespace {

// Loaded files (by canonical path) and the origin of every plugin domain. Handles are
// never dlclose'd: the registry keeps factories whose code lives in the plugin.
std::set<std::string>& LoadedFiles() {
  static std::set<std::string> files;
  return files;
}
std::map<std::string, std::string>& Origins() {
  static std::map<std::string, std::string> origins;
  return origins;
}

std::string Canonical(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (!real) return path;
  std::string out(real);
  std::free(real);
  return out;
}

}  // namespace

void PluginRegistrar::AddLqrDomain(std::string name, std::string, LqrDomainFactory) {
  throw InputError(Cat("domain '", name, "': this registrar takes tabular domains only (AddDomain)"));
}

namespace {

struct PendingDomain {
  std::string name, description;
  DomainFactory factory;
  LqrDomainFactory lqr_factory;  // an LQR domain instead (factory empty)
};

class CollectingRegistrar final : public PluginRegistrar {
 public:
  void AddDomain(std::string name, std::string description, DomainFactory factory) override {
    pending.push_back({std::move(name), std::move(description), std::move(factory), nullptr});
  }
  void AddLqrDomain(std::string name, std::string description, LqrDomainFactory factory) override {
    pending.push_back({std::move(name), std::move(description), nullptr, std::move(factory)});
  }
  std::vector<PendingDomain> pending;
};

}  // namespace

void LoadPlugin(const std::string& path, DomainRegistry& registry) {
  const std::string where = Cat("plugin '", path, "'");
  const std::string canonical = Canonical(path);
  if (LoadedFiles().count(canonical)) return;
  // RTLD_NOW: an unresolved symbol is an error here, not a crash mid-training.
  // RTLD_LOCAL: two plugins cannot clash through their own symbols.
  // dlopen treats a name without '/' as a library to search for; we mean a file.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  // dlopen(3) of a FIFO waits for a writer forever, and of a device reads it: check first.
  if (const std::string kind = FileKind(file); !kind.empty() && kind != "missing")
    throw InputError(Cat(where, ": it is ", kind, ", not a shared library file"));
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw InputError(Cat(where, ": cannot load it (", why ? why : "unknown dlopen error", ")"));
  }
  using InfoFunction = const RdflPluginInfo* (*)();
  ::dlerror();
  auto info_fn = reinterpret_cast<InfoFunction>(::dlsym(handle, RDFL_PLUGIN_ENTRY_POINT));
  if (!info_fn)
    throw InputError(Cat(where, ": no entry point '", RDFL_PLUGIN_ENTRY_POINT,
                         "' (define one with RDFL_PLUGIN(name, function) from core/plugin_api.h)"));
  const RdflPluginInfo* info = info_fn();
  if (!info) throw InputError(Cat(where, ": ", RDFL_PLUGIN_ENTRY_POINT, "() returned null"));
  if (info->api_version != kPluginApiVersion)
    throw InputError(Cat(where, ": built for plugin API version ", info->api_version,
                         " but this rdfl has version ", kPluginApiVersion,
                         "; rebuild the plugin against this rdfl's headers"));
  if (!info->register_domains) throw InputError(Cat(where, ": its registration function is null"));

  CollectingRegistrar registrar;
  try {
    info->register_domains(registrar);
  } catch (const std::exception& e) {
    throw InputError(Cat(where, ": registration threw: ", e.what()));
  } catch (...) {
    throw InputError(Cat(where, ": registration threw a non-standard exception"));
  }
  if (registrar.pending.empty()) throw InputError(Cat(where, ": registered no domains"));
  // Check every name before committing any, so a refused plugin leaves no trace.
  std::set<std::string> names;
  for (const auto& d : registrar.pending) {
    if (d.name.empty()) throw InputError(Cat(where, ": a domain has an empty name"));
    if (!d.factory && !d.lqr_factory) throw InputError(Cat(where, ": domain '", d.name, "' has no factory"));
    if (!names.insert(d.name).second) throw InputError(Cat(where, ": registers domain '", d.name, "' twice"));
    if (registry.Contains(d.name)) {
      const std::string other = PluginOrigin(d.name);
      throw InputError(Cat(where, ": domain '", d.name, "' is already registered (",
                           other.empty() ? "a built-in domain" : Cat("by plugin '", other, "'"),
                           "); rename it in the plugin"));
    }
  }
  for (auto& d : registrar.pending) {
    Origins()[d.name] = path;
    if (d.lqr_factory)
      registry.RegisterLqr(d.name, Cat(d.description, " [plugin ", path, "]"),
                           AttributedLqrFactory(std::move(d.lqr_factory), d.name, path));
    else
      registry.Register(d.name, Cat(d.description, " [plugin ", path, "]"),
                        AttributedValidatingFactory(std::move(d.factory), d.name, path));
  }
  LoadedFiles().insert(canonical);
}

std::vector<std::string> PluginPathsFromEnvironment() {
  std::vector<std::string> out;
  const char* value = std::getenv("RDFL_PLUGIN_PATH");
  if (!value) return out;
  std::stringstream in(value);
  std::string item;
  while (std::getline(in, item, ':'))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<std::string> TakePluginFlags(std::vector<std::string>* args) {
  std::vector<std::string> paths, rest;
  for (std::size_t i = 0; i < args->size(); ++i) {
    const std::string& a = (*args)[i];
    if (a == "--plugin") {
      if (i + 1 >= args->size() || (*args)[i + 1].empty())
        throw InputError("--plugin: expected the path of a plugin shared library");
      paths.push_back((*args)[++i]);
    } else if (a.rfind("--plugin=", 0) == 0) {
      if (a.size() == 9) throw InputError("--plugin: expected the path of a plugin shared library");
      paths.push_back(a.substr(9));
    } else {
      rest.push_back(a);
    }
  }
  *args = std::move(rest);
  return paths;
}

std::string PluginOrigin(const std::string& domain) {
  const auto it = Origins().find(domain);
  return it == Origins().end() ? "" : it->second;
}

}  // namespace rdfl
