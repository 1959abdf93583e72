#include "core/domain.h"

#include "core/error.h"

namespace rdfl {

std::optional<double> Domain::SimulatedReturn(const Eigen::VectorXd&, const Preference&, PolicyKind, double,
                                              bool) const {
  return std::nullopt;
}

}  // namespace rdfl
