#include "experiments/cli/config_file.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <sstream>

#include "core/error.h"

namespace rdfl::cli {

namespace po = boost::program_options;

void RefuseFormatPlaceholders(const std::string& text, const std::string& where) {
  // Any %name% (letters and '_'): Boost's templates use %option%, %canonical_option%,
  // %value%, %prefix%, %original_token%, %invalid_line%, … and may add more.
  for (std::size_t open = text.find('%'); open != std::string::npos; open = text.find('%', open + 1)) {
    std::size_t end = open + 1;
    while (end < text.size() && (std::islower(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
    if (end > open + 1 && end < text.size() && text[end] == '%')
      throw InputError(Cat(where, ": '", text.substr(open, end - open + 1), "' is not accepted in flags or values"));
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
