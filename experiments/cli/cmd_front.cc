// rdfl front: the exact convex coverage set (CCS) of a tabular domain's true MDP under
// linear scalarisation (solvers/exact_front.h, docs/math.md "Exact fronts").
#include <cmath>
#include <iomanip>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/api/settings.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/front_output.h"
#include "experiments/io/file_output.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "solvers/exact_front.h"

namespace rdfl::cli {

int RunFront(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl front: the exact convex coverage set of a tabular domain's true MDP (optimistic linear support "
      "over exact policy iteration)");
  std::string domain, epsilon, out, hv_reference;
  std::vector<std::string> domain_options;
  std::string seed = "0";
  desc.add_options()("domain", po::value(&domain)->required(), "tabular domain name (see `rdfl domains`)")(
      "domain-option", po::value(&domain_options)->composing(),
      "domain construction option key=value (repeatable)")("seed", po::value(&seed)->default_value(seed),
                                                           "domain instance seed")(
      "epsilon", po::value(&epsilon),
      "ε of the ε-CCS: no w has V*(w) more than ε above the set (default: round-off level, "
      "1e-9·(1 + max |V|))")(
      "hv-reference", po::value(&hv_reference),
      "reference point R1/R2/... (one number per reward basis) of the CCS's hypervolume (default: per "
      "basis, the lowest entry minus a tenth of the entries' range, 1 when the range is 0)")(
      "out", po::value(&out), "folder for front.json, policies.json and the figure")(
      "json", po::bool_switch(), "print the JSON document on stdout");
  po::variables_map vm;
  if (!Parse("front", "--domain D [--epsilon E] [--out DIR] [--json]", desc, args, &vm)) return 0;
  auto& registry = DomainRegistry::Global();
  if (registry.Contains(domain) && registry.Family(domain) != DomainFamily::kTabular)
    throw InputError(Cat("--domain: rdfl front needs a tabular domain; ", Quoted(domain),
                         " is planned by soft LQR (accepted: ", TabularDomainNames(), ")"));
  DomainConfig config;
  config.seed = ParseUint64(seed, "--seed");
  for (const auto& kv : domain_options) config.Set(kv);
  const auto instance = registry.Create(domain, config);
  ExactFrontOptions options;
  if (vm.count("epsilon")) {
    options.support.epsilon = ParseDouble(epsilon, "--epsilon");
    if (!(options.support.epsilon > 0.0))
      throw InputError(Cat("--epsilon: must be a positive number, got ", Quoted(epsilon)));
  }
  const Problem& truth = instance->true_problem();
  const ExactFront front = ComputeExactFront(truth, instance->true_transitions(), options);
  nlohmann::json j = FrontJson(front, truth, domain, domain_options);
  const Eigen::VectorXd reference = vm.count("hv-reference") ? ParseHypervolumeReference(hv_reference, truth)
                                                             : DefaultHypervolumeReference(front);
  const FrontHypervolume hv = CcsHypervolume(front, reference);
  if (!std::isfinite(hv.value) && vm.count("hv-reference"))
    throw InputError(Cat("--hv-reference: the CCS's hypervolume above ", Quoted(hv_reference),
                         " overflows a double; give a reference point nearer the entries (the default is the "
                         "lowest entry minus a tenth of the range, per basis)"));
  j["hypervolume"] = hv.value;
  j["hypervolume_reference"] = std::vector<double>(reference.data(), reference.data() + reference.size());
  j["hypervolume_seconds"] = hv.seconds;
  Stamp(j);
  RequireFinite(j, "front");
  if (!out.empty()) {
    CreateFolders(out, "--out");
    j["policies_file"] = "policies.json";
    WriteFileAtomic(out + "/policies.json", PoliciesJson(front, truth).dump() + "\n");
    j["figure"] = RenderFrontFigure(front, truth, domain, out + "/front");
    WriteFileAtomic(out + "/front.json", j.dump(2) + "\n");
  }
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
  } else {
    PrintFrontTable(front, truth, domain, std::cout);
    std::cout << "  hypervolume " << hv.value << " above the reference (" << j["hypervolume_reference"].dump()
              << "), " << hv.seconds << " s\n";
  }
  return 0;
}

}  // namespace rdfl::cli
