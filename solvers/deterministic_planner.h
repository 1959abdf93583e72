#pragma once
// An exact planner for deterministic stationary policies of a tabular MDP with K reward
// bases (docs/math.md "Exact fronts"): policy iteration at a preference w, every policy
// evaluated by one sparse LU of A = I − γ P_π and K solves (one per basis), so that a
// policy's value vector V^π = (d0ᵀ V_1^π, …, d0ᵀ V_K^π) comes with it. The greedy step
// keeps the current action unless another beats it by more than the round-off
// tolerance, and then takes the lowest-indexed action within a quarter of that
// tolerance of the best: the result is deterministic and the returns increase strictly,
// so policy iteration cannot cycle.
//
// γ = 1 needs a proper policy to start from (one that terminates with probability one
// from every state): ProperPolicy builds one by a backward search from the rows that
// lose mass, and throws InputError when some state cannot terminate under any action.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/preference.h"
#include "core/problem.h"
#include "core/transitions.h"
#include "solvers/sparse_lu.h"
#include "solvers/state_system.h"

namespace rdfl {

struct DeterministicPolicy {
  std::vector<int> action;       // one action per state
  Eigen::VectorXd value;         // K: d0ᵀ V_k^π, the policy's value vector
  Eigen::MatrixXd state_values;  // n × K: V_k^π per state
  int iterations = 0;            // policy-improvement steps that changed the policy
  double bellman_residual = 0;   // max_s (max_a Q_w(s, a) − V_w(s)) ≥ 0 at the end
};

struct DeterministicPlannerOptions {
  int max_iterations = 100000;  // policy-improvement steps before NumericalError
  // An action replaces the current one only if its Q_w is larger by more than
  // relative_tolerance · (1 + max |Q_w|): round-off level.
  double relative_tolerance = 1e-11;
  void Validate() const;  // InputError naming the field
};

class DeterministicPlanner {
 public:
  DeterministicPlanner(const Problem& problem, const TransitionsD& P,
                       DeterministicPlannerOptions options = {});

  // The optimal deterministic policy at w, by policy iteration from `start` (a previous
  // solution; empty: the one-step greedy policy for γ < 1, ProperPolicy for γ = 1).
  DeterministicPolicy Solve(const Preference& w, const std::vector<int>& start = {});
  // Exact evaluation of a deterministic policy in all K bases.
  DeterministicPolicy Evaluate(const std::vector<int>& action, const std::string& where);
  // A policy terminating with probability one from every state (γ = 1's start).
  std::vector<int> ProperPolicy() const;

  int planner_calls() const { return calls_; }
  int evaluations() const { return evaluations_; }

 private:
  const Problem& problem_;
  const TransitionsD& P_;
  DeterministicPlannerOptions options_;
  StateSystem system_;
  std::unique_ptr<SparseLu> lu_;
  int calls_ = 0;
  int evaluations_ = 0;
};

// π as the n·m vector of one-hot action probabilities that StateSystem and
// EvaluatePolicy take.
Eigen::VectorXd OneHotPolicy(const std::vector<int>& action, int num_actions);

}  // namespace rdfl
