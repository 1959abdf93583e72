// `rdfl CMD --help`, --config files and strict flag values: the one parser every command calls.
#include <iostream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/config_file.h"
#include "experiments/cli/config_paths.h"
#include "experiments/cli/help.h"

namespace rdfl::cli {

namespace {

// `rdfl CMD --help --domain D`: what the defaults resolve to for that domain.
void PrintDomainDefaultsForHelp(const std::vector<std::string>& args) {
  std::string name;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--domain" && i + 1 < args.size()) name = args[i + 1];
    if (args[i].rfind("--domain=", 0) == 0) name = args[i].substr(9);
  }
  if (name.empty()) return;
  try {
    const auto domain = DomainRegistry::Global().Create(name);
    std::cout << "\ndefaults of --domain " << name << ":\n" << DescribeDefaults(*domain);
  } catch (const std::exception& e) {
    std::cout << "\n(--domain " << name << ": " << e.what() << ")\n";
  }
}

}  // namespace

bool Parse(const std::string& command, const std::string& synopsis, const po::options_description& desc,
           const std::vector<std::string>& args, po::variables_map* vm,
           const po::positional_options_description* positional) {
  std::string config_path;
  po::options_description config_desc("Configuration");
  config_desc.add_options()("config", po::value(&config_path),
                            "read flags from this INI file (key = value per line); command-line flags win");
  po::options_description all;
  all.add(desc).add(config_desc);
  for (const auto& a : args)
    if (a == "--help" || a == "-h") {
      PrintHelp(std::cout, Cat("usage: rdfl ", command, " ", synopsis), desc, &config_desc);
      PrintDomainDefaultsForHelp(args);
      return false;
    }
  RefuseRenamedFlags(command, args);
  for (const auto& a : args) RefuseFormatPlaceholders(a, Cat("rdfl ", command, " ", Quoted(a)));
  try {
    po::positional_options_description none;
    const po::parsed_options cmdline =
        po::command_line_parser(args).options(all).positional(positional ? *positional : none).run();
    RefuseEmptyValues(cmdline);
    // A second value of a single-valued flag is refused by Boost's store (multiple
    // occurrences); list-valued flags are the ones whose help says "(repeatable)".
    po::store(cmdline, *vm);
    if (vm->count("config")) {
      const std::string path = (*vm)["config"].as<std::string>();
      std::istringstream in(ReadConfigText(path));
      std::set<std::string> given;
      for (const auto& o : cmdline.options) given.insert(o.string_key);
      StoreConfigFile(in, path, all, given, vm);
      ResolveConfigPaths(path, given, vm);  // out = … is relative to the config file's folder
    }
    po::notify(*vm);
  } catch (const po::error& e) {
    throw InputError(Cat(OneLine(e.what(), 300), " (see `rdfl ", command, " --help`)"));
  }
  return true;
}

}  // namespace rdfl::cli
