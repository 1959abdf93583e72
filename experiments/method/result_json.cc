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

nlohmann::json DeployedByPolicyJson(const TrainSettings& s, const TrainResult& r) {
  const PolicyKind headline = s.evaluation.policy;
  const PolicyKind other = headline == PolicyKind::kGreedy ? PolicyKind::kSoft : PolicyKind::kGreedy;
  return {{ToString(headline), {{"J_train", r.J_train}, {"J_avg", r.test.J_avg}}},
          {ToString(other), {{"J_train", r.J_train_other_policy}, {"J_avg", r.test_other_policy.J_avg}}}};
}

}  // namespace rdfl
