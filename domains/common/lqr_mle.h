#pragma once
// θ_MLE of an LQR domain (paper Eq 2): transitions sampled in the truth under a
// behaviour policy, then least squares for a model class that is affine in θ,
//   x' ≈ A_θ x + B_θ u + c_θ,   (A, B, c)(θ) = (A, B, c)(0) + Σ_i θ_i ∂(A, B, c)/∂θ_i,
// i.e. argmin_θ Σ ‖x' − A_θ x − B_θ u − c_θ‖², the Gaussian likelihood's mean with an
// isotropic Σ. The directions are read off the model class itself (θ = 0 and unit
// vectors), so an author writes no fitting code; a model that is not affine is refused.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/linear_gaussian_model.h"
#include "core/simulator.h"

namespace rdfl {

struct LqrTransition {
  Eigen::VectorXd x, u, next;
};

// `episodes` rollouts of `horizon` steps from `initial` in `simulator` (noise N(0, I)
// from the seed), the control at each step from behaviour(t, x, rng_uniform01()).
using BehaviourPolicy = std::function<Eigen::VectorXd(int t, const Eigen::VectorXd& x, double uniform01)>;
std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const BehaviourPolicy& behaviour, int episodes, int horizon,
                                             std::uint64_t seed);

// Least squares of the transitions for an affine model class, clamped to its box.
// InputError if the model is not affine in θ (checked at a second point) or the data
// do not determine θ (rank-deficient), naming which.
Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<LqrTransition>& data);

}  // namespace rdfl
