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

namespace rdfl {

// counts[e]: number of sampled transitions that landed on pattern entry e. Adam starts
// from SeededStart(model, seed), the same seeded start DF and RDF use.
Eigen::VectorXd FitCountsMle(const ModelClass& model, const std::vector<double>& counts,
                             const AdamOptions& options, std::uint64_t seed);

}  // namespace rdfl
