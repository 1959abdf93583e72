// rdfl domains: the registered domains, and with --defaults what each one's defaults resolve to.
#include <iostream>

#include "core/registry.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/help.h"

namespace rdfl::cli {

int RunDomains(const std::vector<std::string>& args) {
  po::options_description desc("rdfl domains: list the registered domains");
  desc.add_options()(
      "defaults", po::bool_switch(),
      "also print each domain's resolved defaults (w_train, P(w), λ, Adam, τ, γ, sizes, θ box), "
      "built with its default options, and its --domain-option keys with their ranges");
  po::variables_map vm;
  if (!Parse("domains", "[--defaults]", desc, args, &vm)) return 0;
  const bool defaults = vm["defaults"].as<bool>();
  for (const auto& info : DomainRegistry::Global().List()) {
    std::cout << info.name << "\t" << ToString(info.family) << "\t" << info.description << "\n";
    if (!defaults) continue;
    DomainConfig config;  // records the options the factory reads
    if (info.family == DomainFamily::kTabular)
      std::cout << DescribeDefaults(*DomainRegistry::Global().Create(info.name, config));
    else
      std::cout << DescribeDefaults(*DomainRegistry::Global().CreateLqr(info.name, config));
    for (const DomainOption& option : config.OptionsRead())
      std::cout << "  --domain-option " << option.key << ": " << option.description << "\n";
  }
  return 0;
}

}  // namespace rdfl::cli
