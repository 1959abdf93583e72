#pragma once
// JSON serialisation of results, and atomic file output (a temporary file in the same
// folder, then rename), so an interrupted run never leaves a truncated result.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/gradcheck.h"
#include "experiments/methods.h"

namespace rdfl {

nlohmann::json ToJson(const Eigen::VectorXd& x);
nlohmann::json ToJson(const GradientHealth& h);
nlohmann::json ToJson(const DeployedEvaluation& e);
nlohmann::json ToJson(const GradientCheckReport& r);
nlohmann::json PreferenceJson(const Preference& w);  // a number for K = 2, else a list

// Creates the missing parent folders of `path` first (file_output.h).
void WriteFileAtomic(const std::string& path, const std::string& contents);

}  // namespace rdfl
