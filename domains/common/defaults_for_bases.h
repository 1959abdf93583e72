#pragma once
// Defaults that are valid for a domain's number of reward bases K. The engine's and most
// domains' defaults are written for K = 2 (w_train "1" is the scalar w of basis 1, P(w)
// an interval of that w), which a K = 3 preference parser rejects. For K > 2 the same
// intent is written as a K-vector: w_train all weight on basis 1 ("1/0/0"), P(w) the
// simplex lattice simplex:4 (15 points for K = 3).
#include "core/domain.h"

namespace rdfl {

DomainDefaults DefaultsForBases(DomainDefaults two_bases, int num_bases);

}  // namespace rdfl
