#pragma once
// JSON of the method's results: gradient health, deployed evaluations and the returns of a
// trained model under both deployed policies (gradient checks: gradcheck_report_json.h).
#include <nlohmann/json.hpp>

#include "experiments/io/json_io.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/gradcheck_report_json.h"  // ToJson of both families' gradient checks
#include "experiments/method/training.h"

namespace rdfl {

nlohmann::json ToJson(const GradientHealth& h);
nlohmann::json ToJson(const DeployedEvaluation& e);
// {"greedy": {"J_train", "J_avg"}, "soft": {...}}: the returns under both deployed policies.
nlohmann::json DeployedByPolicyJson(const TrainSettings& settings, const TrainResult& result);

}  // namespace rdfl
