#include "experiments/sweep/input_fingerprint.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/parse.h"
#include "core/plugin_api.h"
#include "core/plugin_loader.h"
#include "core/regular_file.h"

namespace rdfl {

namespace {

enum class Kind { kNone, kFile, kFolder };

Kind KindOf(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return Kind::kNone;
  if (S_ISREG(st.st_mode)) return Kind::kFile;
  return S_ISDIR(st.st_mode) ? Kind::kFolder : Kind::kNone;
}

}  // namespace

std::string FileContentHash(const std::string& path, const std::string& what) {
  // A FIFO or device named by a domain option would block or never end: refused by type.
  if (const std::string kind = FileKind(path); kind == "missing")
    throw InputError(Cat(what, ": cannot read '", path, "'"));
  else if (!kind.empty())
    throw InputError(Cat(what, ": '", path, "' is ", kind, ", not a regular file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Cat(what, ": cannot read '", path, "'"));
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, as the cell keys
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ULL;
    }
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + text;
}

nlohmann::json DomainInputs(const std::string& domain, const std::vector<std::string>& domain_options) {
  nlohmann::json inputs;
  const std::string plugin = PluginOrigin(domain);
  if (!plugin.empty())
    inputs["plugin"] = {{"api_version", kPluginApiVersion}, {"content", FileContentHash(plugin, "--plugin")}};
  for (const auto& kv : domain_options) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = Trim(kv.substr(0, eq)), value = Trim(kv.substr(eq + 1)),
                      what = "--domain-option " + key;
    const Kind kind = KindOf(value);
    if (kind == Kind::kFile) inputs["options"][key] = FileContentHash(value, what);
    if (kind != Kind::kFolder) continue;
    std::vector<std::string> names;
    if (DIR* d = ::opendir(value.c_str())) {
      while (const dirent* e = ::readdir(d))
        if (e->d_name[0] != '.' && KindOf(value + "/" + e->d_name) == Kind::kFile) names.push_back(e->d_name);
      ::closedir(d);
    }
    std::sort(names.begin(), names.end());
    nlohmann::json files = nlohmann::json::object();
    for (const auto& name : names) files[name] = FileContentHash(value + "/" + name, what);
    inputs["options"][key] = files;
  }
  return inputs;
}

}  // namespace rdfl
