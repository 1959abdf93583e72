#pragma once
// "slippery-ring": a small stochastic test domain whose gradients are non-trivial in
// every parameter, used by the test suite to exercise dense and row-local seeding,
// γ < 1 and sub-stochastic rows.
//
// n = 8 states on a ring, actions {left, stay, right}; each step the agent lands at
// offset −1, 0 or +1 with probabilities that depend on (s, a) jointly, and the episode
// continues with probability 0.97 (the rest terminates). γ = 0.95, d0 uniform.
// Reward bases: r1 = 1 in the goal state 5; r0 = −0.3 per move (actions left/right)
// − 0.5 in the hazard state 2.
// Model class: offset logits u(s, k) + g(a, k) (24 per-state + 9 per-action
// parameters), which cannot express the true (s, a) interaction. Row (s, a) depends on
// u(s, ·) and g(a, ·) only, 6 parameters, so row-local seeding needs 1 Jet pass where
// dense seeding needs 5.
#include <memory>

#include "core/basic_domain.h"

namespace rdfl {

class SlipperyRingModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  SlipperyRingModel();
  int num_params() const override;
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override;
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  const RowDependence* row_dependence() const override { return &deps_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  RowDependence deps_;
};

class SlipperyRingDomain final : public BasicDomain<SlipperyRingModel> {
 public:
  SlipperyRingDomain();
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
};

// "aggregated-ring": the slippery ring's true MDP planned with a coarser model: 4
// model states, each the pair {2c, 2c+1} of ring states, with free offset logits per
// (model state, action) (36 row-local parameters). The planner's Q is read at the true
// states through an interpolating lift, the test case for true_problem() / q_lift().
class AggregatedRingModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  AggregatedRingModel();
  int num_params() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override;
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  const RowDependence* row_dependence() const override { return &deps_; }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  RowDependence deps_;
};

class AggregatedRingDomain final : public Domain {
 public:
  AggregatedRingDomain();
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return ring_.true_transitions(); }
  const Problem& true_problem() const override { return ring_.problem(); }
  const QLift* q_lift() const override { return &lift_; }
  DomainDefaults defaults() const override { return ring_.defaults(); }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;

 private:
  SlipperyRingDomain ring_;
  Problem problem_;
  AggregatedRingModel model_;
  QLift lift_;
};

}  // namespace rdfl
