#pragma once
// The paper's synthetic toy (§5.1, Fig 1, Table 2; facts in shared/domains.md §1).
//
// True environment: s ∈ R²₊ from (0,0); action 0 moves s1, action 1 moves s2;
// s' = s + θ*⊙a with θ* = (1.5, 5); the step whose next state has a component above
// 25.1 ends the episode and pays nothing; every other step pays R_w of the state it
// leaves (R_w = w·r1(s1) + (1−w)·r0(s2)); γ = 1.
// Model class: s' = s + c·a with one parameter c (θ = c·[1,1]), which cannot hold θ*.
// Planner: the box discretised with spacing h (default 0.5, so every true state is a
// node) and s + c·a interpolated linearly onto the nodes, which makes P_c
// differentiable in c; interpolation mass beyond the last node inside the box
// terminates. Rewards are given per (s, a): r(s) if the true step stays in the box,
// else 0 (the reward function is known; only the dynamics are learned).
#include <memory>

#include "core/basic_domain.h"
#include "domains/common/grid.h"

namespace rdfl {

struct ToyOptions {
  double spacing = 0.5;  // h
  double box = 25.1;     // the episode ends past this in either coordinate
  double c_lower = 0.5;
  double c_upper = 6.0;
  double theta_true[2] = {1.5, 5.0};
  int mle_samples = 1000;
  // 3 adds a third reward basis r2 = −1 per step that stays in the box (a time cost), a
  // K = 3 variant of the paper's toy; 2 is the paper's.
  int bases = 2;
};

double ToySquareWave(double s1);       // r1: +5 on [0,2.5), −1 on [2.5,5), period 5
double ToyQuadratic(double s2);        // r0: 200 (s2/13)² − 1 for s2 ≤ 13, else −201
constexpr double kToyStepCost = -1.0;  // r2 of the bases = 3 variant, per step

class ToyModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  explicit ToyModel(const ToyOptions& options);
  int num_params() const override { return 1; }
  std::vector<std::string> param_names() const override { return {"c"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, options_.c_lower); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, options_.c_upper); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(1, 2.3); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

  // Adds row `row`'s interpolation weights of s + step·a into out.
  template <class T>
  void FillRow(int row, const T& step, TransitionWriter<T>& out) const;

 private:
  Grid grid_;  // the planner's nodes in units of the spacing (toy_domain.cc: MakeIndexGrid)
  ToyOptions options_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

class ToyDomain final : public BasicDomain<ToyModel> {
 public:
  explicit ToyDomain(ToyOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override;

 private:
  ToyOptions options_;
  Grid grid_;
};

}  // namespace rdfl
