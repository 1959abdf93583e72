// rdfl pareto: the Pareto front of a small deterministic tabular domain's true MDP
// (solvers/pareto_front.h), each point marked when it is also in the exact CCS.
#include <iomanip>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/api/settings.h"
#include "experiments/cli/commands.h"
#include "experiments/cli/front_output.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "solvers/exact_front.h"
#include "solvers/pareto_front.h"

namespace rdfl::cli {

int RunPareto(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl pareto: the Pareto front of a deterministic tabular domain (multi-objective dynamic programming "
      "over paths), each point marked if it is in the exact CCS");
  std::string domain, seed = "0";
  std::vector<std::string> domain_options;
  desc.add_options()("domain", po::value(&domain)->required(),
                     "tabular domain with deterministic transitions")(
      "domain-option", po::value(&domain_options)->composing(),
      "domain construction option key=value (repeatable)")("seed", po::value(&seed)->default_value(seed),
                                                           "domain instance seed")("json", po::bool_switch(),
                                                                                   "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("pareto", "--domain D [--json]", desc, args, &vm)) return 0;
  auto& registry = DomainRegistry::Global();
  if (registry.Contains(domain) && registry.Family(domain) != DomainFamily::kTabular)
    throw InputError(Cat("--domain: rdfl pareto needs a tabular domain; ", Quoted(domain),
                         " is planned by soft LQR (accepted: ", TabularDomainNames(), ")"));
  DomainConfig config;
  config.seed = ParseUint64(seed, "--seed");
  for (const auto& kv : domain_options) config.Set(kv);
  const auto instance = registry.Create(domain, config);
  const Problem& truth = instance->true_problem();
  const ParetoFront pareto = DeterministicParetoFront(truth, instance->true_transitions());
  const ExactFront front = ComputeExactFront(truth, instance->true_transitions());
  const auto in_ccs = [&](const Eigen::VectorXd& v) {
    for (const auto& e : front.ccs.entries)
      if ((e.value - v).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + v.cwiseAbs().maxCoeff())) return true;
    return false;
  };
  nlohmann::json points = nlohmann::json::array();
  for (const auto& v : pareto.points) {
    nlohmann::json value = nlohmann::json::array();
    for (Eigen::Index k = 0; k < v.size(); ++k) value.push_back(v[k]);
    points.push_back({{"value", value}, {"in_ccs", in_ccs(v)}});
  }
  nlohmann::json j = {{"command", "pareto"},
                      {"domain", domain},
                      {"domain_options", domain_options},
                      {"basis_names", truth.basis_names},
                      {"gamma", truth.gamma},
                      {"points", points},
                      {"ccs_entries", front.ccs.entries.size()},
                      {"sweeps", pareto.sweeps},
                      {"largest_set", pareto.largest_set}};
  Stamp(j);
  RequireFinite(j, "pareto");
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << domain << ": Pareto front of the true MDP, " << pareto.points.size() << " points ("
            << front.ccs.entries.size() << " in the convex coverage set), gamma = " << truth.gamma << "\n"
            << std::setprecision(10);
  for (const auto& v : pareto.points) {
    std::cout << "  (";
    for (Eigen::Index k = 0; k < v.size(); ++k) std::cout << (k ? ", " : "") << v[k];
    std::cout << ")" << (in_ccs(v) ? "  in CCS" : "") << "\n";
  }
  return 0;
}

}  // namespace rdfl::cli
