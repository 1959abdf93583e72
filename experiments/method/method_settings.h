#pragma once
// `compare` and `sweep` train several methods from one set of flags. The flags are resolved
// once for RDF, the method every train flag applies to; each method then trains with the
// settings that apply to it (docs/cli.md, "compare" and "sweep").
#include <vector>

#include "experiments/method/decision_domain.h"
#include "experiments/method/training.h"

namespace rdfl {

// `rdf_settings` for method m: --delta, --pw-tolerance and --pw-schedule (RDF only) are
// dropped for the other methods, --anneal-tau (DF and RDF) for MLE and True.
TrainSettings ForMethod(TrainSettings rdf_settings, Method m);

// The settings' family checks (--pw-tolerance needs a tabular domain), at resolve time so
// that compare and sweep refuse before any method trains, and again in Train.
void CheckSettingsApplyToFamily(const DecisionDomain& domain, const TrainSettings& s);

// An RDF-only flag given while `methods` has no rdf is refused, naming --methods.
void CheckFlagsApplyToMethods(const TrainSettings& rdf_settings, const std::vector<Method>& methods);

}  // namespace rdfl
