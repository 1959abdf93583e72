#include "core/policy_kind.h"

#include "core/enum_names.h"

namespace rdfl {

namespace {
constexpr EnumName<PolicyKind> kPolicyKindNames[] = {{PolicyKind::kGreedy, "greedy"},
                                                     {PolicyKind::kSoft, "soft"}};
}  // namespace

PolicyKind ParsePolicyKind(const std::string& text) {
  return ParseEnum(text, kPolicyKindNames, "--policy", "policy");
}

std::string ToString(PolicyKind kind) { return EnumToString(kind, kPolicyKindNames); }

}  // namespace rdfl
