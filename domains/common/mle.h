#pragma once
// Maximum likelihood (paper Eq 2) for a tabular-support model class from transition
// counts: maximise Σ_e n_e log P_θ,e by projected Adam, with the gradient
// Σ_e (n_e / P_θ,e) ∂P_θ,e/∂θ by the same contraction the decision-focused gradient
// uses (autodiff/model_vjp.h: the model's VJP if it has one, else Jet passes).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/adam.h"
#include "core/model_class.h"
#include "core/transitions.h"

namespace rdfl {

// counts[e]: number of sampled transitions that landed on pattern entry e. Adam starts
// from SeededStart(model, seed), the same seeded start DF and RDF use.
Eigen::VectorXd FitCountsMle(const ModelClass& model, const std::vector<double>& counts,
                             const AdamOptions& options, std::uint64_t seed);

// The limit of many transitions sampled uniformly over (s, a) from `truth`, which lives on
// the model's own pattern: counts ∝ P* (100 per unit of mass), fitted by 200 Adam steps at
// learning rate 0.05. The exact-front domains (deep-sea-treasure, resource-gathering,
// fruit-tree) fit their slip models this way.
Eigen::VectorXd FitExpectedCountsMle(const ModelClass& model, const TransitionsD& truth, std::uint64_t seed);

}  // namespace rdfl
