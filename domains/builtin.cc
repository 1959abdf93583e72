#include "domains/builtin.h"

#include "core/registry.h"
#include "domains/chain/chain_domain.h"
#include "domains/toy/toy_domain.h"

namespace rdfl {

void RegisterBuiltinDomains() {
  auto& registry = DomainRegistry::Global();
  if (!registry.Contains("toy"))
    registry.Register("toy",
                      "the paper's synthetic toy (§5.1): s' = s + c·a against θ* = (1.5, 5); option spacing (0.5)",
                      [](const DomainConfig& config) {
                        ToyOptions o;
                        o.spacing = config.GetDouble("spacing", o.spacing, 0.05, 5.0);
                        o.mle_samples = config.GetInt("mle_samples", o.mle_samples, 1, 100000000);
                        return std::make_unique<ToyDomain>(o);
                      });
  if (!registry.Contains("slippery-ring"))
    registry.Register("slippery-ring", "8-state stochastic ring, 33 logit parameters (test domain, γ = 0.95)",
                      [](const DomainConfig&) { return std::make_unique<SlipperyRingDomain>(); });
  if (!registry.Contains("aggregated-ring"))
    registry.Register("aggregated-ring",
                      "the slippery ring planned with a 4-state model read through a Q lift (test domain)",
                      [](const DomainConfig&) { return std::make_unique<AggregatedRingDomain>(); });
}

}  // namespace rdfl
