#pragma once
// `rdfl bench`'s P(w) quadrature report (docs/cli.md, "rdfl bench"): which rule and nodes
// the RDF gradient used, their estimated error (the estimate --pw-tolerance uses), and,
// with --pw-reference, their error against a fine composite rule. The estimate and the
// reference are of the P(w) term Σ c_w J_w alone (λ = 0): λ J(w_train) has no quadrature error.
#include <nlohmann/json.hpp>
#include <optional>

#include "core/pw_spec.h"
#include "experiments/method/objective.h"

namespace rdfl::cli {

struct BenchQuadratureOptions {
  std::optional<double> tolerance;           // --pw-tolerance: choose the nodes as training does
  bool estimate = false;                     // --pw-estimate: estimate the error of fixed nodes too
  std::optional<int> reference_pieces;       // --pw-reference: composite 15-point Gauss–Kronrod pieces
  void Validate(const PwOptions& pw) const;  // InputError naming the flag
};

struct BenchQuadrature {
  PwOptions used;         // the input, or the choice of --pw-tolerance
  Quadrature quadrature;  // the RDF objective's nodes
  nlohmann::json json;    // the "quadrature" object of the bench JSON
};

// Chooses (with a tolerance: the choice's estimate comes with it) or takes `pw`'s nodes at θ.
BenchQuadrature ChooseBenchQuadrature(const Domain& domain, const PwOptions& pw,
                                      const BenchQuadratureOptions& options, const Preference& w_train,
                                      const Eigen::VectorXd& theta, const ObjectiveOptions& objective);

// After the timings (so they and the peak memory are not the estimate's): with --pw-estimate
// and no tolerance, the estimate of the nodes (the ladder's E(n), or adaptive's summed
// |K15 − G7|; null for fixed-node specs); with --pw-reference, the error against the reference.
void AddBenchQuadratureErrors(const Domain& domain, const PwOptions& pw,
                              const BenchQuadratureOptions& options, const Preference& w_train,
                              const Eigen::VectorXd& theta, const ObjectiveOptions& objective,
                              BenchQuadrature* bench);

}  // namespace rdfl::cli
