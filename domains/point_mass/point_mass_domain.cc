#include "domains/point_mass/point_mass_domain.h"

#include "core/rng.h"
#include "domains/point_mass/point_mass_task.h"

namespace rdfl {

PointMassDomain::PointMassDomain(std::uint64_t seed, PointMassDomainOptions options) : options_(options) {
  const PointMassOptions& o = options_.physics;
  o.Validate();
  model_ = std::make_unique<PointMassModel>(o);
  setting_.bases = PointMassBases(o);
  setting_.basis_names = {"reach A", "reach B"};
  setting_.initial = PointMassInitialState();
  setting_.horizon = o.horizon;
  setting_.gamma = 1.0;
  setting_.tau = o.tau;
  setting_.truth.simulator = MakePointMassSimulator(o);
  setting_.truth.train_rollouts = o.rollouts;
  setting_.truth.eval_rollouts = options_.eval_rollouts;
  setting_.truth.crn_seed = DeriveSeed(seed, 0x9a55);
  defaults_ = PointMassDefaults();
}

Eigen::VectorXd PointMassDomain::FitMle(std::uint64_t seed) const {
  return PointMassMle(options_.physics, options_.mle_episodes, seed);
}

}  // namespace rdfl
