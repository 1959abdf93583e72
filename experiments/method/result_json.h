#pragma once
// JSON of the method's results: gradient health, deployed evaluations, gradient-check
// reports and the returns of a trained model under both deployed policies.
#include <nlohmann/json.hpp>

#include "experiments/io/json_io.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/training.h"

namespace rdfl {

nlohmann::json ToJson(const GradientHealth& h);
nlohmann::json ToJson(const DeployedEvaluation& e);
nlohmann::json ToJson(const GradientCheckReport& r);
// {"greedy": {"J_train", "J_avg"}, "soft": {...}}: the returns under both deployed policies.
nlohmann::json DeployedByPolicyJson(const TrainSettings& settings, const TrainResult& result);

}  // namespace rdfl
