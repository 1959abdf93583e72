#pragma once
// The objective over transition values alone: "here is P on this pattern, give me J and
// ∂J/∂P". TransitionValuesModel is the identity model class on a fixed pattern (θ = P's
// values in pattern order, p = nnz, each in [0, 1]); its vector–Jacobian product is z
// itself, so the IFT gradient of a DecisionObjective over it is ∂J/∂P with no Jet pass.
// TransitionValuesDomain is any domain with its model class replaced by that identity:
// the same MDP, truth, lift and defaults, so a model of any kind upstream (a neural
// network in PyTorch, python/rdfl/torch.py) only has to produce P's values.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/domain.h"
#include "core/model_class.h"

namespace rdfl {

class TransitionValuesModel final : public ModelClass {
 public:
  // `default_values` (pattern->nnz() entries) is default_theta(): a valid P on the pattern.
  TransitionValuesModel(std::shared_ptr<const SparsityPattern> pattern, Eigen::VectorXd default_values);

  int num_params() const override { return pattern_->nnz(); }
  std::vector<std::string> param_names() const override;  // "P[s*m+a -> s']"
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(num_params()); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Ones(num_params()); }
  Eigen::VectorXd default_theta() const override { return default_values_; }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  // Row i depends on its own entries only: Jet passes (gradcheck, --grad-mode unroll)
  // cost ⌈(largest row) / 8⌉, not ⌈nnz / 8⌉.
  const RowDependence* row_dependence() const override { return &dependence_; }
  void Transitions(const double* theta, double* values) const override;
  void Transitions(const Jet* theta, Jet* values) const override;
  bool has_vector_jacobian_product() const override { return true; }
  void VectorJacobianProduct(const double* theta, const double* z, double* grad) const override;

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
  Eigen::VectorXd default_values_;
  RowDependence dependence_;
};

// `base` with its model class replaced by TransitionValuesModel on `pattern` (default:
// the base model's pattern) starting at `default_values` (default: the base model's P at
// its default θ; required with another pattern). `base` must outlive this domain.
// FitMle is refused (InputError): θ is P itself, there is no model class to fit.
class TransitionValuesDomain final : public Domain {
 public:
  TransitionValuesDomain(const Domain& base, std::shared_ptr<const SparsityPattern> pattern = nullptr,
                         const Eigen::VectorXd* default_values = nullptr);
  // The base's problem with every row terminable: P's values are free in [0, 1] with rows
  // at most one (θ's box), and an optimiser or gradcheck moving entries one at a time moves
  // rows off one; their missing mass ends the episode, as in any terminating domain.
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return *model_; }
  const TransitionsD& true_transitions() const override { return base_.true_transitions(); }
  const Problem& true_problem() const override { return base_.true_problem(); }
  const QLift* q_lift() const override { return base_.q_lift(); }
  DomainDefaults defaults() const override { return base_.defaults(); }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override {
    return base_.SimulatedReturn(Q, w, kind, tau, planned_on_truth);
  }

 private:
  const Domain& base_;
  Problem problem_;
  std::unique_ptr<TransitionValuesModel> model_;
};

}  // namespace rdfl
