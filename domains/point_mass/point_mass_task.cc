#include "domains/point_mass/point_mass_task.h"

#include "domains/common/lqr_mle.h"

namespace rdfl {

std::vector<QuadraticReward> PointMassBases(const PointMassOptions& o) {
  o.Validate();
  Eigen::VectorXd diag(6);
  diag << o.position_weight, o.position_weight, o.velocity_weight, o.velocity_weight, o.control_weight,
      o.control_weight;
  const Eigen::MatrixXd D = diag.asDiagonal();
  std::vector<QuadraticReward> bases;
  for (const Eigen::Vector2d& target : {o.target_a, o.target_b}) {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(6);
    z.head(2) = target;
    bases.push_back({D, D * z, -0.5 * z.dot(D * z)});  // −½ (z − z*)ᵀ D (z − z*)
  }
  return bases;
}

InitialState PointMassInitialState() {
  Eigen::VectorXd sd(4);
  sd << 0.05, 0.05, 0.02, 0.02;
  return {Eigen::VectorXd::Zero(4), Eigen::MatrixXd(sd.cwiseAbs2().asDiagonal())};
}

Eigen::VectorXd PointMassMle(const PointMassOptions& o, int episodes, std::uint64_t seed) {
  const Simulator truth = MakePointMassSimulator(o);
  const std::vector<LqrTransition> data =
      SampleTransitions(truth, PointMassInitialState(), GaussianBehaviour(1.0, truth.control_dim), episodes,
                        o.horizon, seed, EpisodeStreams::kPerEpisode);
  return FitAffineLeastSquares(PointMassModel(o), data, "point mass MLE");
}

DomainDefaults PointMassDefaults() {
  return DefaultsFrom({{"w-train", "0.75"},
                       {"pw", "uniform:0:1"},
                       {"pw-points", "11"},
                       {"lambda", "1"},
                       {"learning-rate", "0.05"},
                       {"iterations", "100"},
                       {"restarts", "4"}});
}

}  // namespace rdfl
