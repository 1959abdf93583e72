#pragma once
// The one document of `rdfl gradcheck --json` (and rdfl.gradcheck) for both planner
// families: the same key for the same concept, every key in both; what a family does not
// compute is null (docs/cli.md lists which). "schema" is kGradcheckJsonSchema
// (experiments/io/version.h; CHANGELOG.md maps the LQR family's older keys).
#include <nlohmann/json.hpp>

#include "experiments/method/gradcheck.h"
#include "experiments/method/lqr_gradcheck.h"

namespace rdfl {

// family "tabular": FD with error estimates per component, unrolled Jets, M·dQ/dθ = B.
nlohmann::json ToJson(const GradientCheckReport& r);
// family "lqr": adjoint (or forward Jets) vs central differences and forward Jets, normwise.
nlohmann::json ToJson(const LqrGradientCheckReport& r, const LqrGradientCheckOptions& options);

}  // namespace rdfl
