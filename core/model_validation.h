#pragma once
// The automatic checks every plugin domain gets when it is created: the model class is
// evaluated at its default θ and at a few θ inside its bounds, in double and in Jet,
// and must return probabilities on its declared pattern. Catches the usual mistakes of
// a hand-written TransitionsT (a negative weight, a row summing above or, undeclared,
// below one, a NaN, an entry never written, never filled or written past the end, sizes
// that disagree) at startup, naming the row, instead of as a confusing planner failure.
#include <string>

#include "core/domain.h"
#include "core/model_class.h"

namespace rdfl {

// Throws InputError naming `what`, the θ tried and the row (as s, a) on the first
// failure: also a row summing below one that `problem.termination` does not declare, and
// with `require_filled` (plugins and Python domains, ValidateDomainModel), a pattern entry
// that is 0 (value and derivative) at every θ tried in a row that loses mass at one of them.
void ValidateModelClass(const ModelClass& model, const Problem& problem, const std::string& what,
                        bool require_filled = false);

// ValidateDomain (core/registry.h) followed by ValidateModelClass on the domain's model;
// messages start "domain 'NAME'". `require_filled` is false where the pattern was widened
// on purpose (Python's pattern=: entries P_θ may also use, so some may stay empty).
void ValidateDomainModel(const Domain& domain, const std::string& name, bool require_filled = true);

}  // namespace rdfl
