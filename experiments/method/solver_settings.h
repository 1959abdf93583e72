#pragma once
// The solver settings of ObjectiveOptions by their flag names: one table that the CLI
// (every command that builds an objective), the Python keywords, the sweep's manifest and
// config hash all read, so a setting is added, parsed and written in one place.
//
// A setting's `set` only parses text into its typed field (a non-number is refused there,
// naming the flag); its range is checked once, by ObjectiveOptions::Validate /
// PlannerOptions::Validate, whose messages name the same flag and the accepted range.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/method/objective.h"

namespace rdfl {

struct SolverSetting {
  // What the setting changes: kPlanner and kReuse change results (kReuse only to the
  // reuse path's 1e-8 agreement), kParallel does not (any thread count is bit-identical).
  enum class Kind { kPlanner, kParallel, kReuse };
  std::string flag;  // without "--"; the Python keyword is the same with '_' for '-'
  std::string value_name;
  std::string help;
  Kind kind;
  std::function<void(const std::string& text, ObjectiveOptions* options)> set;
  std::function<std::string(const ObjectiveOptions& options)> get;  // text that sets it again
};

// Every setting, in the order --help lists them.
const std::vector<SolverSetting>& SolverSettings();
// Sets the setting named `flag`; InputError naming the flag (or, if unknown, the known ones).
void SetSolverSetting(const std::string& flag, const std::string& text, ObjectiveOptions* options);
// (flag, text) of every setting of `kind` whose value differs from ObjectiveOptions{}'s.
std::vector<std::pair<std::string, std::string>> NonDefaultSolverSettings(const ObjectiveOptions& options,
                                                                          SolverSetting::Kind kind);

}  // namespace rdfl
