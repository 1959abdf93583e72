#pragma once
// The flags of `rdfl train` (shared with `rdfl compare`), resolved into TrainSettings.
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/api/settings.h"
#include "experiments/method/training.h"

namespace rdfl::cli {

struct TrainFlags {
  SolverFlags solver;
  PwFlags pw;
  std::string w_train, lambda, delta,
      dual_steps = "6", restarts, iterations, learning_rate, grad_mode = "ift", policy = "greedy",
      pw_tolerance, pw_reestimate_every = "20", anneal_tau, anneal_stages = "4", pw_schedule = "full";
  void Add(po::options_description& desc, bool pw_repeatable = false);  // sweep: --pw is an axis
  TrainSettings Resolve(const DecisionDomain& domain, Method method) const;
  TrainSettings Resolve(const Domain& domain, Method method) const;
};

nlohmann::json TrainResultJson(const DecisionDomain& domain, const std::string& domain_name,
                               const std::vector<std::string>& domain_options, const TrainSettings& settings,
                               const TrainResult& result);
nlohmann::json TrainResultJson(const Domain& domain, const std::string& domain_name,
                               const std::vector<std::string>& domain_options, const TrainSettings& settings,
                               const TrainResult& result);

}  // namespace rdfl::cli
