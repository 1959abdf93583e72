#pragma once
// point-mass: the nonlinear continuous-control reward-transfer domain planned by soft LQR
// (docs/domains/point-mass.md). The truth is the puck with quadratic drag
// (point_mass_simulator.h), the model class the 3-parameter linear one
// (point_mass_model.h), the bases "reach A" and "reach B" (point_mass_task.h); returns
// are Monte Carlo over common random numbers, differentiated pathwise by Jets.
#include "core/lqr_domain.h"
#include "domains/point_mass/point_mass_model.h"
#include "domains/point_mass/point_mass_simulator.h"

namespace rdfl {

struct PointMassDomainOptions {
  PointMassOptions physics;  // physics.rollouts: the training objective's rollouts
  int eval_rollouts = 256;   // rollouts of every reported return (another draw)
  int mle_episodes = 20;     // MLE data: episodes of random forces
};

class PointMassDomain final : public BasicLqrDomain<PointMassModel> {
 public:
  PointMassDomain(std::uint64_t seed, PointMassDomainOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;

 private:
  PointMassDomainOptions options_;
};

}  // namespace rdfl
