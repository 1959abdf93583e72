#pragma once
// The Pareto front of a deterministic tabular MDP with K reward bases, by multi-objective
// dynamic programming over paths (the vector-valued Bellman recursion of White 1982 /
// Van Moffaert & Nowé 2014's Pareto Q-sets, with sets of vectors in place of values):
//   F_t(s) = ND( ∪_a  { r(s,a) }                   if row (s, a) terminates,
//                     r(s,a) + γ F_{t−1}(s')        if it moves to s' ),   F_0(s) = ∅,
// ND keeping the non-dominated vectors. F_t(d0's state) is the front of the returns of
// the paths that terminate within t moves; t runs to the number of states, which covers
// every path that visits no state twice. For deep-sea-treasure that is the whole front
// (a revisit only adds −1 steps). Deterministic means: every row has at most one entry,
// of probability 1 (or none: termination), and d0 is one state; InputError otherwise.
#include <Eigen/Core>
#include <vector>

#include "core/problem.h"
#include "core/transitions.h"

namespace rdfl {

struct ParetoFront {
  std::vector<Eigen::VectorXd> points;  // sorted lexicographically by decreasing basis 0
  int sweeps = 0;                       // t reached
  int largest_set = 0;                  // max |F_t(s)| seen
};

// `max_set`: InputError beyond this many vectors in one state's set (a front that grows
// without bound, e.g. a cycle with a positive reward).
ParetoFront DeterministicParetoFront(const Problem& problem, const TransitionsD& P, int max_set = 100000);

// Whether u dominates v: u ≥ v − tol in every basis and u > v + tol in one.
bool Dominates(const Eigen::VectorXd& u, const Eigen::VectorXd& v, double tol);

}  // namespace rdfl
