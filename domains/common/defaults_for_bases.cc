#include "domains/common/defaults_for_bases.h"

namespace rdfl {

DomainDefaults DefaultsForBases(DomainDefaults d, int num_bases) {
  if (num_bases == 2) return d;
  d.w_train = "1";
  for (int k = 1; k < num_bases; ++k) d.w_train += "/0";
  d.pw = "simplex:4";
  return d;
}

}  // namespace rdfl
