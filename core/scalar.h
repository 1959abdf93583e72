#pragma once
// The closed set of scalars rdfl's numeric code is written over (Drake's
// default_scalars.h pattern): `double` and one fixed-stride forward-mode Jet.
// Template bodies live in .cc files and are explicitly instantiated there for both
// scalars, so editing a planner does not rebuild everything that includes it.
#include <ceres/jet.h>

namespace rdfl {

// Number of derivative slots of one Jet pass. A parameter vector of any size p is
// differentiated in ceil(p / kJetStride) passes (Ceres' DynamicAutoDiffCostFunction
// idea), or fewer when parameters touch disjoint rows (see autodiff/seeding.h).
inline constexpr int kJetStride = 8;
using Jet = ceres::Jet<double, kJetStride>;

inline double ValueOf(double x) { return x; }
inline double ValueOf(const Jet& x) { return x.a; }

}  // namespace rdfl
