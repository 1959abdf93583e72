#pragma once
// What a deployed policy does with the planner's values, for both families: soft draws an
// action from the Boltzmann policy at τ (Eq 3), greedy takes the best action (the tabular
// family's argmax of Q; the LQR family's mean control of the soft policy).
#include <string>

namespace rdfl {

enum class PolicyKind { kGreedy, kSoft };
PolicyKind ParsePolicyKind(const std::string& text);  // "greedy" | "soft"; InputError naming --policy
std::string ToString(PolicyKind kind);

}  // namespace rdfl
