#include "experiments/method/result_json.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace rdfl {

nlohmann::json ToJson(const GradientHealth& h) {
  return {{"max_planner_iterations", h.max_planner_iterations},
          {"max_planner_residual", h.max_planner_residual},
          {"min_rcond", h.min_rcond},
          {"max_adjoint_residual", h.max_adjoint_residual},
          {"jet_passes", h.jet_passes},
          {"max_adjoint_relative_residual", h.max_adjoint_relative_residual},
          {"max_adjoint_cancellation", h.max_adjoint_cancellation},
          {"max_value_offset", h.max_value_offset},
          {"max_condition", h.max_condition},
          {"condition_where", h.condition_where},
          {"estimated_relative_error", h.EstimatedRelativeError()},
          {"precision_ok", h.PrecisionOk()},
          {"precision_cause", h.precision_cause}};
}

nlohmann::json ToJson(const DeployedEvaluation& e) {
  nlohmann::json per_w = nlohmann::json::array();
  for (const auto& r : e.per_w) per_w.push_back({{"w", PreferenceJson(r.w)}, {"J", r.J}});
  return {{"per_w", per_w}, {"J_avg", e.J_avg}};
}

nlohmann::json ToJson(const GradientCheckReport& r) {
  nlohmann::json components = nlohmann::json::array();
  for (const auto& c : r.components)
    components.push_back({{"index", c.index},
                          {"ift", c.ift},
                          {"fd", c.fd},
                          {"unrolled", c.unrolled},
                          {"abs_error", c.abs_error},
                          {"rel_error", c.rel_error},
                          {"fd_error", c.fd_error},
                          {"tolerance", c.tolerance},
                          {"fd_step", c.fd_step},
                          {"fd_evaluations", c.fd_evaluations},
                          {"passed", c.passed},
                          {"inconclusive", c.inconclusive},
                          {"kink", c.kink},
                          {"forward", c.forward},
                          {"backward", c.backward},
                          {"kink_side", c.side}});
  const GradientCheckOptions& o = r.options;
  nlohmann::json fd_step = o.fd_step > 0.0 ? nlohmann::json(o.fd_step) : nlohmann::json("auto");
  return {
      {"ok", r.ok},
      {"theta", ToJson(r.theta)},
      {"value", r.value},
      {"value_noise", r.value_noise},
      {"settings",
       {{"rtol", o.rtol},
        {"atol", o.atol},
        {"fd_step", fd_step},
        {"fd_safety", o.fd_safety},
        {"unroll_tolerance", o.unroll_tolerance},
        {"identity_tolerance", o.identity_tolerance},
        {"vjp_tolerance", o.vjp_tolerance},
        {"max_full_params", o.max_full_params},
        {"directions", o.directions}}},
      {"fd_passed", r.fd_passed},
      {"worst", r.worst},
      // inf when every finite difference is exactly 0 (nothing to resolve against)
      {"resolution", std::isfinite(r.resolution) ? nlohmann::json(r.resolution) : nlohmann::json(nullptr)},
      {"components", components},
      {"max_rel_error", r.rel_error_fd},
      {"max_rel_error_unrolled", r.rel_error_unrolled},
      {"identity_residual", r.identity_residual},
      // a model class with a vector-Jacobian product: its IFT gradient vs the Jet route's (null: no VJP)
      {"max_rel_error_vjp_jets",
       r.vjp_route ? nlohmann::json(r.rel_error_vjp_jets) : nlohmann::json(nullptr)},
      {"directional", r.directional},
      {"gradient_ift", ToJson(r.ift)},
      {"gradient_unrolled", ToJson(r.unrolled)},
      {"gradient_fd", ToJson(r.fd)},
      {"taylor",
       {{"passed", r.taylor.passed},
        {"conclusive", r.taylor.conclusive},
        {"verdict", r.taylor.verdict},
        {"steps", r.taylor.steps},
        {"remainders", r.taylor.remainders}}},
      {"health", ToJson(r.health)},
      {"failures", r.log},
      {"warnings", r.warnings}};
}

nlohmann::json DeployedByPolicyJson(const TrainSettings& s, const TrainResult& r) {
  const PolicyKind headline = s.evaluation.policy;
  const PolicyKind other = headline == PolicyKind::kGreedy ? PolicyKind::kSoft : PolicyKind::kGreedy;
  return {{ToString(headline), {{"J_train", r.J_train}, {"J_avg", r.test.J_avg}}},
          {ToString(other), {{"J_train", r.J_train_other_policy}, {"J_avg", r.test_other_policy.J_avg}}}};
}

}  // namespace rdfl
