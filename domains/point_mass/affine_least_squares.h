#pragma once
// θ_MLE for a linear-Gaussian model class that is affine in θ, by least squares on
// transitions sampled from a (possibly nonlinear) true simulator. Generic: it needs only
// LinearGaussianModelClass::Evaluate, from which it reads the affine structure.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/linear_gaussian_model.h"
#include "solvers/monte_carlo_return.h"

namespace rdfl {

struct ContinuousTransition {
  Eigen::VectorXd x, u, next;
};

// `episodes` rollouts of `steps` steps from x0 ~ initial, the behaviour policy drawing
// u ~ N(0, control_std² I) at every step; reproducible from `seed`. InputError on bad sizes.
std::vector<ContinuousTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                                    double control_std, int episodes, int steps,
                                                    std::uint64_t seed);

// argmin_θ Σ ‖x' − (A_θ x + B_θ u + c_θ)‖², the Gaussian MLE of (A, B, c) when Σ is
// isotropic over the rows θ moves (Σ_θ itself is not fitted), clipped to the model's
// bounds. Throws InputError naming `where` if the model is not affine in θ (checked at
// its default θ) or the transitions do not identify θ (rank-deficient design).
Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<ContinuousTransition>& transitions,
                                      const std::string& where);

}  // namespace rdfl
