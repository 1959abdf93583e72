#pragma once
// The θ-independent constants of a tabular MDP: sizes, reward bases, start
// distribution, discount and planner temperature (math.md "Objects"). The transitions
// P_θ and P* are held separately (core/transitions.h) because only they depend on θ.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rdfl {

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

  int num_rows() const { return num_states * num_actions; }
  int num_bases() const { return static_cast<int>(rewards.cols()); }

  // Throws InputError naming the first inconsistent field.
  void Validate() const;
};

}  // namespace rdfl
