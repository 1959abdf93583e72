#pragma once
// The θ-independent constants of a tabular MDP: sizes, reward bases, start
// distribution, discount and planner temperature (math.md "Objects"). The transitions
// P_θ and P* are held separately (core/transitions.h) because only they depend on θ.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rdfl {

// Which state-action rows may sum below one. The missing mass of such a row ends the
// episode (docs/math.md); a deficit in any other row is an error naming the row, since a
// forgotten branch of the dynamics would otherwise end episodes silently and change the
// science (issue 31). A domain declares it in its Problem; P_θ at every θ and P* are
// checked against it (core/transitions.h, CheckTermination).
struct Termination {
  enum class Kind { kNone, kAnyRow, kRows };
  Kind kind = Kind::kNone;  // kNone: every row sums to one (within 1e-9)
  std::vector<int> rows;    // kRows: the rows s·m + a that may terminate

  static Termination None() { return {}; }
  static Termination AnyRow() { return {Kind::kAnyRow, {}}; }
  static Termination Rows(std::vector<int> rows);  // sorted and deduplicated
  bool Allows(int row) const;
  // "none", "any row" or "rows 3, 7, 12" (at most 8 listed), for messages.
  std::string Describe() const;
};

struct Problem {
  int num_states = 0;   // n
  int num_actions = 0;  // m; a state-action pair is row i = s*m + a
  // One column per reward basis r_k, (n*m) x K. For K = 2 the scalar preference w
  // weights column 0 (the paper's r1) and 1 - w weights column 1 (r0), paper Eq 5.
  Eigen::MatrixXd rewards;
  std::vector<std::string> basis_names;  // size K, e.g. {"r1 square wave", "r0 ..."}
  Eigen::VectorXd start;                 // d0, length n, sums to 1
  double gamma = 1.0;                    // discount, (0, 1]
  double tau = 1.0;                      // default soft-Bellman temperature
  Termination termination;               // rows whose missing mass terminates (default: none)

  int num_rows() const { return num_states * num_actions; }
  int num_bases() const { return static_cast<int>(rewards.cols()); }

  // Throws InputError naming the first inconsistent field.
  void Validate() const;
};

}  // namespace rdfl
