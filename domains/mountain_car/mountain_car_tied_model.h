#pragma once
// The 15 × 15 mountain-car model with tied logits (`--domain-option model=tied`; why:
// docs/domains/mountain-car.md, "Misspecified model classes"): the rows keep the
// tabular model's 3 × 3 stencils (placed around the node nearest to the true
// successor), but all rows share one set of 9 logits, one per position in the block.
// The class knows which node the car is heading for, not where in that cell: a row
// cannot move its own mass, so no θ is right for every state.
#include <memory>
#include <vector>

#include "core/model_class.h"
#include "domains/common/grid.h"

namespace rdfl {

class MountainCarTiedModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  // `stencil`: the tabular model's pattern on `grid`; `tabular_default`: its default θ
  // (one logit per entry), whose row-averaged probabilities give this model's default.
  MountainCarTiedModel(const Grid& grid, std::shared_ptr<const SparsityPattern> stencil,
                       const Eigen::VectorXd& tabular_default);
  int num_params() const override { return kBlock; }
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override { return default_theta_; }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

  static constexpr int kBlock = 9;  // 3 × 3 positions in a stencil
  // The block position (0 … 8, position-major) of each pattern entry.
  const std::vector<int>& entry_offset() const { return offset_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  std::vector<int> offset_;
  Eigen::VectorXd default_theta_;
};

}  // namespace rdfl
