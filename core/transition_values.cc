#include "core/transition_values.h"

#include <algorithm>

#include "core/error.h"

namespace rdfl {

TransitionValuesModel::TransitionValuesModel(std::shared_ptr<const SparsityPattern> pattern,
                                             Eigen::VectorXd default_values)
    : pattern_(std::move(pattern)), default_values_(std::move(default_values)) {
  if (!pattern_) throw InputError("transition values: no pattern");
  if (default_values_.size() != pattern_->nnz())
    throw InputError(Cat("transition values: ", default_values_.size(), " default values for a pattern of ",
                         pattern_->nnz(), " entries"));
  dependence_.row_ptr = pattern_->row_ptr;
  dependence_.param.resize(pattern_->nnz());
  for (int e = 0; e < pattern_->nnz(); ++e) dependence_.param[e] = e;
}

std::vector<std::string> TransitionValuesModel::param_names() const {
  std::vector<std::string> names;
  names.reserve(pattern_->nnz());
  for (int i = 0; i < pattern_->rows; ++i)
    for (int e = pattern_->row_ptr[i]; e < pattern_->row_ptr[i + 1]; ++e)
      names.push_back(Cat("P[", i, "->", pattern_->col[e], "]"));
  return names;
}

void TransitionValuesModel::Transitions(const double* theta, double* values) const {
  std::copy(theta, theta + pattern_->nnz(), values);
}

void TransitionValuesModel::Transitions(const Jet* theta, Jet* values) const {
  std::copy(theta, theta + pattern_->nnz(), values);
}

void TransitionValuesModel::VectorJacobianProduct(const double*, const double* z, double* grad) const {
  std::copy(z, z + pattern_->nnz(), grad);  // ∂P_e/∂θ_f = δ_ef
}

TransitionValuesDomain::TransitionValuesDomain(const Domain& base,
                                               std::shared_ptr<const SparsityPattern> pattern,
                                               const Eigen::VectorXd* default_values)
    : base_(base), problem_(base.problem()) {
  problem_.termination = Termination::AnyRow();
  const ModelClass& inner = base.model();
  if (!pattern) pattern = inner.pattern();
  const SparsityPattern& own = *inner.pattern();
  if (pattern->rows != own.rows || pattern->cols != own.cols)
    throw InputError(Cat("pattern: expected a ", own.rows, " x ", own.cols, " matrix (n*m x n) (got ",
                         pattern->rows, " x ", pattern->cols, ")"));
  Eigen::VectorXd values;
  if (default_values) {
    values = *default_values;
  } else if (pattern.get() == inner.pattern().get()) {
    const TransitionsD P = inner.Evaluate(inner.default_theta());
    values = Eigen::Map<const Eigen::VectorXd>(P.values.data(), static_cast<Eigen::Index>(P.values.size()));
  } else {
    throw InputError("transition values: a pattern other than the model's needs its default values");
  }
  model_ = std::make_unique<TransitionValuesModel>(std::move(pattern), std::move(values));
}

Eigen::VectorXd TransitionValuesDomain::FitMle(std::uint64_t) const {
  throw InputError("the objective over transition values has no MLE (theta is P itself; fit a model class)");
}

}  // namespace rdfl
