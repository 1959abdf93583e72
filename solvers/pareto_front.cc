#include "solvers/pareto_front.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rdfl {

bool Dominates(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double tol) {
  bool strictly = false;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    if (u[k] < v[k] - tol) return false;
    if (u[k] > v[k] + tol) strictly = true;
  }
  return strictly;
}

namespace {

constexpr double kTolerance = 1e-12;

// The non-dominated vectors of `in`, duplicates (within the tolerance) once, sorted.
std::vector<Eigen::VectorXd> NonDominated(std::vector<Eigen::VectorXd> in) {
  std::sort(in.begin(), in.end(), [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    for (Eigen::Index k = 0; k < a.size(); ++k)
      if (a[k] != b[k]) return a[k] > b[k];
    return false;
  });
  std::vector<Eigen::VectorXd> out;
  for (const auto& v : in) {
    bool keep = true;
    for (const auto& u : out)
      if (Dominates(u, v, kTolerance) || (u - v).cwiseAbs().maxCoeff() <= kTolerance) {
        keep = false;
        break;
      }
    if (!keep) continue;
    // Sorted by decreasing basis 0, a later vector can still dominate an earlier one
    // within the tolerance: drop those.
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](const Eigen::VectorXd& u) { return Dominates(v, u, kTolerance); }),
              out.end());
    out.push_back(v);
  }
  return out;
}

}  // namespace

ParetoFront DeterministicParetoFront(const Problem& problem, const TransitionsD& P, int max_set) {
  const int n = problem.num_states, m = problem.num_actions;
  const auto& pat = *P.pattern;
  std::vector<int> next(n * m, -1);
  for (int row = 0; row < n * m; ++row) {
    const int count = pat.row_ptr[row + 1] - pat.row_ptr[row];
    double mass = 0.0;
    for (int e = pat.row_ptr[row]; e < pat.row_ptr[row + 1]; ++e) {
      mass += P.values[e];
      if (P.values[e] == 1.0) next[row] = pat.col[e];
    }
    const bool deterministic = (mass == 0.0) || (mass == 1.0 && next[row] >= 0 && count >= 1);
    if (!deterministic)
      throw InputError(Cat("rdfl pareto: needs deterministic transitions; row (state ", row / m, ", action ",
                           row % m, ") moves with total probability ", mass, " over ", count, " entries"));
  }
  int start = -1;
  for (int s = 0; s < n; ++s)
    if (problem.start[s] != 0.0) {
      if (start >= 0 || problem.start[s] != 1.0)
        throw InputError("rdfl pareto: needs a deterministic start (d0 on one state)");
      start = s;
    }
  if (start < 0) throw InputError("rdfl pareto: the start distribution is empty");
  std::vector<std::vector<Eigen::VectorXd>> F(n), G(n);
  ParetoFront out;
  for (int t = 1; t <= n; ++t) {
    for (int s = 0; s < n; ++s) {
      std::vector<Eigen::VectorXd> candidates;
      for (int a = 0; a < m; ++a) {
        const int row = s * m + a;
        const Eigen::VectorXd r = problem.rewards.row(row).transpose();
        if (next[row] < 0) {
          candidates.push_back(r);
        } else {
          for (const auto& v : F[next[row]]) candidates.push_back(r + problem.gamma * v);
        }
      }
      G[s] = NonDominated(std::move(candidates));
      out.largest_set = std::max(out.largest_set, static_cast<int>(G[s].size()));
      if (static_cast<int>(G[s].size()) > max_set)
        throw InputError(Cat("rdfl pareto: state ", s, "'s front holds more than ", max_set,
                             " vectors after ", t, " moves (a cycle with a positive reward?)"));
    }
    std::swap(F, G);
    out.sweeps = t;
  }
  out.points = F[start];
  return out;
}

}  // namespace rdfl
