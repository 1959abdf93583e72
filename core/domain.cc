#include "core/domain.h"

#include "core/error.h"

namespace rdfl {

PolicyKind ParsePolicyKind(const std::string& text) {
  if (text == "greedy") return PolicyKind::kGreedy;
  if (text == "soft") return PolicyKind::kSoft;
  throw InputError(Cat("--policy: unknown policy '", text, "' (accepted: greedy, soft)"));
}

std::string ToString(PolicyKind kind) { return kind == PolicyKind::kGreedy ? "greedy" : "soft"; }

std::optional<double> Domain::SimulatedReturn(const Eigen::VectorXd&, const Preference&, PolicyKind, double,
                                              bool) const {
  return std::nullopt;
}

}  // namespace rdfl
