#pragma once
// linear-lqr (test domain): a 2-state, 1-control linear-Gaussian truth, so that the LQR
// family's paths that need a linear truth (the adjoint gradient, exact returns, the True
// method) are exercised by every test that loops over the registered LQR domains. The
// model class moves two entries of A and one of B (θ = 0 is the truth's structure with
// other values), horizon 20, γ = 0.95; bases: regulate position vs. regulate velocity,
// each with a control cost.
#include "core/affine_linear_gaussian_model.h"
#include "core/lqr_domain.h"

namespace rdfl {

class LinearLqrDomain final : public BasicLqrDomain<AffineLinearGaussianModel> {
 public:
  explicit LinearLqrDomain(std::uint64_t seed);
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
};

}  // namespace rdfl
