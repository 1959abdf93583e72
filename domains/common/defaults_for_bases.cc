#include "domains/common/defaults_for_bases.h"

namespace rdfl {

DomainDefaults DefaultsForBases(DomainDefaults d, int num_bases) {
  if (num_bases == 2) return d;
  const DomainDefaults engine = EngineDefaults(num_bases);
  d.w_train = engine.w_train;
  d.pw = engine.pw;
  return d;
}

}  // namespace rdfl
