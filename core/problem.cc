#include "core/problem.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

Termination Termination::Rows(std::vector<int> rows) {
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return {Kind::kRows, std::move(rows)};
}

bool Termination::Allows(int row) const {
  switch (kind) {
    case Kind::kNone:
      return false;
    case Kind::kAnyRow:
      return true;
    case Kind::kRows:
      return std::binary_search(rows.begin(), rows.end(), row);
  }
  return false;
}

std::string Termination::Describe() const {
  if (kind == Kind::kNone || (kind == Kind::kRows && rows.empty())) return "none";
  if (kind == Kind::kAnyRow) return "any row";
  std::string out = "rows ";
  for (std::size_t k = 0; k < rows.size() && k < 8; ++k) out += Cat(k ? ", " : "", rows[k]);
  return out + (rows.size() > 8 ? Cat(", … (", rows.size(), " rows)") : "");
}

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
  for (int row : termination.rows)
    if (row < 0 || row >= num_rows())
      throw InputError(Cat("problem: termination names row ", row, " outside [0, n*m = ", num_rows(), ")"));
}

}  // namespace rdfl
