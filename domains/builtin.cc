#include "domains/builtin.h"

#include "core/registry.h"
#include "domains/chain/chain_domain.h"
#include "domains/toy/toy_domain.h"

namespace rdfl {

void RegisterBuiltinDomains() {
  auto& registry = DomainRegistry::Global();
  if (!registry.Contains("toy"))
    registry.Register("toy", "the paper's synthetic toy (§5.1): s' = s + c·a against θ* = (1.5, 5), 51×51 grid",
                      [] { return std::make_unique<ToyDomain>(); });
  if (!registry.Contains("slippery-ring"))
    registry.Register("slippery-ring", "8-state stochastic ring, 33 logit parameters (test domain, γ = 0.95)",
                      [] { return std::make_unique<SlipperyRingDomain>(); });
  if (!registry.Contains("aggregated-ring"))
    registry.Register("aggregated-ring",
                      "the slippery ring planned with a 4-state model read through a Q lift (test domain)",
                      [] { return std::make_unique<AggregatedRingDomain>(); });
}

}  // namespace rdfl
