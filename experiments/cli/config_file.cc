#include "experiments/cli/config_file.h"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace rdfl::cli {

namespace po = boost::program_options;

void RefuseFormatPlaceholders(const std::string& text, const std::string& where) {
  for (const char* name : {"option", "canonical_option", "original_token", "prefix", "value"}) {
    const std::string token = Cat("%", name, "%");
    if (text.find(token) != std::string::npos)
      throw InputError(Cat(where, ": '", token, "' is not accepted in flags or values"));
  }
}

void StoreConfigFile(std::istream& in, const std::string& path, const po::options_description& options,
                     const std::set<std::string>& given_on_command_line, po::variables_map* vm) {
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  RefuseFormatPlaceholders(text, Cat("--config '", path, "'"));
  std::istringstream stream(text);
  try {
    po::parsed_options file = po::parse_config_file(stream, options, /*allow_unregistered=*/false);
    auto& opts = file.options;
    opts.erase(std::remove_if(opts.begin(), opts.end(),
                              [&](const po::option& o) {
                                return given_on_command_line.count(o.string_key) || o.string_key == "config";
                              }),
               opts.end());
    po::store(file, *vm);
  } catch (const po::error& e) {
    throw InputError(Cat("--config '", path, "': ", e.what()));
  }
}

}  // namespace rdfl::cli
