#pragma once
// A mountain-car model class with three physical parameters and the wrong form
// (`--domain-option model=physics`; why it was chosen: docs/domains/mountain-car.md,
// "Misspecified model classes"). Gravity is linearised into a spring towards a valley:
//     v̂' = v + 0.001·θ₀·(a − 1) − 0.0075·θ₁·(x − θ₂),   x̂' = x + v̂',
// where the true force is −0.0025·cos(3x); at θ = (1, 1, −π/6) this is the true
// physics linearised at the valley floor. No θ matches cos(3x) on both hills, so
// the best θ for one preference need not be the best for another. The predicted
// successor is spread over the row's 3 × 3 stencil (the tabular model's) by a Gaussian
// kernel of half a cell per axis, which keeps P_θ smooth in θ and every entry positive
// (MLE takes log P_θ at every sampled entry).
#include <memory>
#include <vector>

#include "core/model_class.h"
#include "domains/common/grid.h"

namespace rdfl {

class MountainCarPhysicsModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  // `stencil`: the tabular model's pattern on `grid` (each non-goal row a 3 × 3 block).
  MountainCarPhysicsModel(const Grid& grid, std::shared_ptr<const SparsityPattern> stencil);
  int num_params() const override { return 3; }
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override;
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  double cell_x_, cell_v_;                 // grid steps per axis (the kernel's unit)
  std::vector<double> row_x_, row_v_;      // the state of each row (node coordinates)
  std::vector<double> entry_x_, entry_v_;  // the node of each pattern entry
};

}  // namespace rdfl
