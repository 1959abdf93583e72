#include "test/point_mass_lqr_task.h"

namespace rdfl {

LqrTask MakePointMassTask(const PointMassOptions& o) {
  o.Validate();
  LqrTask task;
  task.bases = PointMassBases(o);
  task.planner.tau = o.tau;
  task.planner.gamma = 1.0;
  task.planner.horizon = o.horizon;
  const PointMassModel model(o);
  const double rest_drag = o.linear_drag + o.quadratic_drag * o.speed_floor;
  task.deployment.truth = model.Evaluate(Eigen::Vector3d(rest_drag, rest_drag, 1.0 / o.mass), "point mass");
  task.deployment.initial = PointMassInitialState();
  task.deployment.gamma = 1.0;
  task.deployment.policy = DeployedPolicy::kSoft;
  MonteCarloTruth truth;
  truth.simulator = MakePointMassSimulator(o);
  truth.crn = CommonRandomNumbers::Draw(o.seed, o.rollouts, o.horizon, truth.simulator);
  task.monte_carlo = std::move(truth);
  return task;
}

}  // namespace rdfl
