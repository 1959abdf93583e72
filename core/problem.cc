#include "core/problem.h"

#include <cmath>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

void Problem::Validate() const {
  if (num_states <= 0) throw InputError(Cat("problem: num_states must be > 0 (got ", num_states, ")"));
  if (num_actions <= 0) throw InputError(Cat("problem: num_actions must be > 0 (got ", num_actions, ")"));
  if (rewards.rows() != num_rows())
    throw InputError(
        Cat("problem: rewards must have n*m = ", num_rows(), " rows (got ", rewards.rows(), ")"));
  if (rewards.cols() < 1) throw InputError("problem: rewards need at least one basis column");
  if (!rewards.allFinite()) throw InputError("problem: rewards contain NaN or Inf");
  if (static_cast<int>(basis_names.size()) != rewards.cols())
    throw InputError(
        Cat("problem: ", rewards.cols(), " reward bases but ", basis_names.size(), " basis names"));
  if (start.size() != num_states)
    throw InputError(
        Cat("problem: start distribution must have n = ", num_states, " entries (got ", start.size(), ")"));
  if (!start.allFinite() || start.minCoeff() < 0.0 || std::abs(start.sum() - 1.0) > 1e-9)
    throw InputError(
        Cat("problem: start distribution must be non-negative and sum to 1 (sum ", start.sum(), ")"));
  if (!(gamma > 0.0 && gamma <= 1.0))
    throw InputError(Cat("problem: gamma must be in (0, 1] (got ", RoundTripText(gamma), ")"));
  if (!(tau > 0.0 && std::isfinite(tau)))
    throw InputError(Cat("problem: tau must be > 0 (got ", RoundTripText(tau), ")"));
}

}  // namespace rdfl
