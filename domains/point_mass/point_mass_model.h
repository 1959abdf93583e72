#pragma once
// The point-mass domain's model class: linear-Gaussian, three parameters,
//   θ = (d_x, d_y, g):   p' = p + Δt v,   v'_i = (1 − Δt d_i) v_i + Δt g u_i + σ_v ε_i
// i.e. a linear drag d_i per axis and an actuator gain g. The truth's drag grows with the
// speed (point_mass_simulator.h), so no θ is right everywhere: the model is misspecified,
// and which linear drag is best depends on how fast the planned policy moves, hence on w.
#include "core/linear_gaussian_model.h"
#include "domains/point_mass/point_mass_simulator.h"

namespace rdfl {

class PointMassModel : public LinearGaussianModelClass {
 public:
  explicit PointMassModel(const PointMassOptions& options);  // InputError if options are invalid

  int num_params() const override { return 3; }
  int state_dim() const override { return 4; }
  int control_dim() const override { return 2; }
  std::vector<std::string> param_names() const override { return {"drag_x", "drag_y", "gain"}; }
  // d_i in [0, 5] 1/s (Δt d_i ≤ 0.5 at Δt = 0.1), g in [0.2, 3] 1/kg.
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  // (0.5, 0.5, 1/mass): the known mass and a guessed drag.
  Eigen::VectorXd default_theta() const override;
  RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()

 private:
  double dt_, mass_, velocity_noise_;
};

}  // namespace rdfl
