#include "experiments/cli/config_paths.h"

#include <boost/any.hpp>

namespace rdfl::cli {

const std::set<std::string>& ConfigPathKeys() {
  static const std::set<std::string> keys = {"out", "cache", "docs"};
  return keys;
}

void ResolveConfigPaths(const std::string& config_path, const std::set<std::string>& given,
                        boost::program_options::variables_map* vm) {
  const std::size_t slash = config_path.rfind('/');
  if (slash == std::string::npos) return;  // the config file is in the working folder
  const std::string folder = slash == 0 ? "/" : config_path.substr(0, slash);
  for (const auto& key : ConfigPathKeys()) {
    if (given.count(key) || !vm->count(key) || (*vm)[key].defaulted()) continue;
    auto* value = boost::any_cast<std::string>(&(*vm).at(key).value());
    if (value == nullptr || value->empty() || (*value)[0] == '/') continue;
    *value = *value == "." ? folder : (folder == "/" ? "" : folder) + "/" + *value;
  }
}

}  // namespace rdfl::cli
