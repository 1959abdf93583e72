#include "experiments/method/method_settings.h"

#include <algorithm>

#include "core/error.h"

namespace rdfl {

TrainSettings ForMethod(TrainSettings s, Method m) {
  s.method = m;
  if (m != Method::kRdf) {
    s.delta.reset();
    s.pw_tolerance.reset();
    s.pw_schedule = PwSchedule::kFull;
  }
  if (m != Method::kDf && m != Method::kRdf) s.anneal_tau.reset();
  return s;
}

void CheckSettingsApplyToFamily(const DecisionDomain& domain, const TrainSettings& s) {
  if (s.pw_tolerance && !domain.tabular())
    throw InputError(Cat("--pw-tolerance: applies to tabular domains only (this one is ",
                         ToString(domain.family()), "; choose --pw-points instead)"));
}

void CheckFlagsApplyToMethods(const TrainSettings& s, const std::vector<Method>& methods) {
  const auto has = [&](Method m) { return std::find(methods.begin(), methods.end(), m) != methods.end(); };
  std::string listed;
  for (Method m : methods) listed += (listed.empty() ? "" : ",") + ToString(m);
  if (!has(Method::kRdf)) {
    if (s.delta)
      throw InputError(Cat("--delta: applies to rdf only, which --methods ", listed, " leaves out"));
    if (s.pw_tolerance)
      throw InputError(Cat("--pw-tolerance: applies to rdf only, which --methods ", listed, " leaves out"));
  }
  if (s.anneal_tau && !has(Method::kDf) && !has(Method::kRdf))
    throw InputError(
        Cat("--anneal-tau: applies to df and rdf only, which --methods ", listed, " leaves out"));
}

}  // namespace rdfl
