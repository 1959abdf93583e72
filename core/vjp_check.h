#pragma once
// The check of a model class's vector–Jacobian product (ModelClass::VectorJacobianProduct)
// against central differences of its double Transitions along a few random directions:
// for a random cotangent z on the pattern and a random direction d in θ,
//     VJP(θ, z) · d   vs   zᵀ (P(θ + h d) − P(θ − h d)) / 2h,   h = ∛ε · max(1, ‖θ‖∞),
// 2 model evaluations per direction instead of the 2p of a per-coordinate Jacobian check.
// A VJP that is not zᵀ ∂P/∂θ (a sign, a factor, a transposed or shifted index) is caught
// with probability one; the tolerance is 10⁻⁵ of Σ_e |z_e ΔP_e/2h| (the sum without the
// credit of cancellation) plus the rounding of the differences.
#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "core/model_class.h"

namespace rdfl {

// Throws InputError naming `what`, θ's direction and both numbers when they disagree.
// Directions leave the box's coordinates alone where θ ± h would cross a bound.
void CheckVectorJacobianProduct(const ModelClass& model, const Eigen::VectorXd& theta, int directions,
                                std::uint64_t seed, const std::string& what);

}  // namespace rdfl
