#include "solvers/deterministic_planner.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/error.h"

namespace rdfl {

void DeterministicPlannerOptions::Validate() const {
  if (max_iterations < 1) throw InputError(Cat("max_iterations: must be >= 1, got ", max_iterations));
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1e-3))
    throw InputError(Cat("relative_tolerance: must be in (0, 1e-3), got ", relative_tolerance));
}

Eigen::VectorXd OneHotPolicy(const std::vector<int>& action, int num_actions) {
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(action.size()) * num_actions);
  for (std::size_t s = 0; s < action.size(); ++s)
    pi[static_cast<Eigen::Index>(s) * num_actions + action[s]] = 1.0;
  return pi;
}

DeterministicPlanner::DeterministicPlanner(const Problem& problem, const TransitionsD& P,
                                           DeterministicPlannerOptions options)
    : problem_(problem),
      P_(P),
      options_(options),
      system_(P.pattern, problem.num_actions),
      lu_(MakeSparseLu(LuBackend::kUmfpack)) {
  options_.Validate();
  if (P.rows() != problem.num_rows() || P.cols() != problem.num_states)
    throw InputError(Cat("deterministic planner: P is ", P.rows(), " x ", P.cols(), ", the problem has ",
                         problem.num_rows(), " rows and ", problem.num_states, " states"));
}

std::vector<int> DeterministicPlanner::ProperPolicy() const {
  // Backward search from termination: a state is marked once one of its actions either
  // loses mass (terminates with positive probability) or reaches a marked state with
  // positive probability; that action is its choice. Under the resulting policy every
  // state reaches termination with positive probability, hence with probability one.
  const int n = problem_.num_states, m = problem_.num_actions;
  const auto& pat = *P_.pattern;
  std::vector<int> action(n, -1);
  std::vector<std::vector<int>> predecessors(n);  // rows (s·m + a) with an entry into a state
  std::deque<int> frontier;
  for (int row = 0; row < n * m; ++row) {
    double sum = 0.0;
    for (int e = pat.row_ptr[row]; e < pat.row_ptr[row + 1]; ++e) {
      sum += P_.values[e];
      if (P_.values[e] > 0.0) predecessors[pat.col[e]].push_back(row);
    }
    const int s = row / m;
    if (sum < 1.0 - 1e-12 && action[s] < 0) {
      action[s] = row % m;
      frontier.push_back(s);
    }
  }
  while (!frontier.empty()) {
    const int t = frontier.front();
    frontier.pop_front();
    for (const int row : predecessors[t]) {
      const int s = row / m;
      if (action[s] >= 0) continue;
      action[s] = row % m;
      frontier.push_back(s);
    }
  }
  for (int s = 0; s < n; ++s)
    if (action[s] < 0)
      throw InputError(Cat("deterministic planner: gamma = 1 but state ", s,
                           " cannot terminate under any action (the undiscounted return is not defined)"));
  return action;
}

DeterministicPolicy DeterministicPlanner::Evaluate(const std::vector<int>& action, const std::string& where) {
  const int n = problem_.num_states, m = problem_.num_actions, K = problem_.num_bases();
  ++evaluations_;
  CsrMatrix A;
  system_.Assemble(P_, OneHotPolicy(action, m), problem_.gamma, &A);
  lu_->Factorize(A, where);
  DeterministicPolicy out;
  out.action = action;
  out.state_values.resize(n, K);
  out.value.resize(K);
  std::vector<double> b(n), x(n);
  for (int k = 0; k < K; ++k) {
    for (int s = 0; s < n; ++s) b[s] = problem_.rewards(s * m + action[s], k);
    lu_->Solve(b, &x, false);
    for (int s = 0; s < n; ++s) out.state_values(s, k) = x[s];
    out.value[k] = problem_.start.dot(out.state_values.col(k));
    if (!std::isfinite(out.value[k]))
      throw NumericalError(Cat(where, ": value of basis ", k, " is not finite"));
  }
  return out;
}

DeterministicPolicy DeterministicPlanner::Solve(const Preference& w, const std::vector<int>& start) {
  const int n = problem_.num_states, m = problem_.num_actions;
  if (w.size() != problem_.num_bases())
    throw InputError(Cat("deterministic planner: preference has ", w.size(), " weights, the problem has ",
                         problem_.num_bases(), " bases"));
  ++calls_;
  const std::string where = Cat("deterministic planner at w = ", FormatPreference(w));
  const Eigen::VectorXd R = CombineRewards(problem_.rewards, w);
  std::vector<int> action = start;
  if (action.empty()) {
    if (problem_.gamma < 1.0) {
      action.assign(n, 0);
      for (int s = 0; s < n; ++s)
        for (int a = 1; a < m; ++a)
          if (R[s * m + a] > R[s * m + action[s]]) action[s] = a;
    } else {
      action = ProperPolicy();
    }
  }
  if (static_cast<int>(action.size()) != n)
    throw InputError(Cat(where, ": start policy has ", action.size(), " states, expected ", n));
  for (int iteration = 0;; ++iteration) {
    DeterministicPolicy eval = Evaluate(action, where);
    const Eigen::VectorXd Vw = eval.state_values * w;
    const Eigen::VectorXd Q = R + problem_.gamma * Multiply(P_, Vw);
    const double tol = options_.relative_tolerance * (1.0 + Q.cwiseAbs().maxCoeff());
    bool changed = false;
    double residual = 0.0;
    for (int s = 0; s < n; ++s) {
      const double current = Q[s * m + action[s]];
      double best = current;
      for (int a = 0; a < m; ++a) best = std::max(best, Q[s * m + a]);
      residual = std::max(residual, best - current);
      if (best <= current + tol) continue;
      for (int a = 0; a < m; ++a)
        if (Q[s * m + a] >= best - 0.25 * tol) {
          action[s] = a;
          break;
        }
      changed = true;
    }
    if (!changed) {
      eval.iterations = iteration;
      eval.bellman_residual = residual;
      return eval;
    }
    if (iteration + 1 >= options_.max_iterations)
      throw NumericalError(Cat(where, ": policy iteration did not converge in ", options_.max_iterations,
                               " improvement steps"));
  }
}

}  // namespace rdfl
