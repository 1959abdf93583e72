#include "domains/mountain_car/mountain_car_tied_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rdfl {

namespace {
constexpr double kLogitLower = -8.0, kLogitUpper = 8.0;  // the tabular model's box
}  // namespace

MountainCarTiedModel::MountainCarTiedModel(const Grid& grid, std::shared_ptr<const SparsityPattern> stencil,
                                           const Eigen::VectorXd& tabular_default)
    : pattern_(std::move(stencil)), offset_(pattern_->nnz(), -1) {
  if (tabular_default.size() != pattern_->nnz())
    throw InputError(Cat("mountain car tied model: the tabular default has ", tabular_default.size(),
                         " logits, the stencil ", pattern_->nnz(), " entries"));
  // Block position of each entry: relative to the block's lowest corner (its first entry).
  Eigen::VectorXd mean_probability = Eigen::VectorXd::Zero(kBlock);
  int rows = 0;
  for (int row = 0; row < pattern_->rows; ++row) {
    const int begin = pattern_->row_ptr[row], end = pattern_->row_ptr[row + 1];
    if (begin == end) continue;
    if (end - begin != kBlock)
      throw NumericalError(
          Cat("mountain car tied model: row ", row, " has ", end - begin, " entries, not 9"));
    const auto lo = grid.Unravel(pattern_->col[begin]);
    double sum = 0.0;
    for (int e = begin; e < end; ++e) sum += std::exp(tabular_default[e]);
    for (int e = begin; e < end; ++e) {
      const auto k = grid.Unravel(pattern_->col[e]);
      const int dx = k[0] - lo[0], dv = k[1] - lo[1];
      if (dx < 0 || dx > 2 || dv < 0 || dv > 2)
        throw NumericalError(Cat("mountain car tied model: the stencil of row ", row, " is not a 3x3 block"));
      offset_[e] = 3 * dx + dv;
      mean_probability[offset_[e]] += std::exp(tabular_default[e]) / sum;
    }
    ++rows;
  }
  // Default: the tabular default's probabilities averaged over rows, as logits.
  default_theta_ = (mean_probability / std::max(rows, 1)).array().log().cwiseMax(kLogitLower);
}

std::vector<std::string> MountainCarTiedModel::param_names() const {
  std::vector<std::string> names;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dv = -1; dv <= 1; ++dv) names.push_back(Cat("logit[block x", dx, ",v", dv, "]"));
  return names;
}
Eigen::VectorXd MountainCarTiedModel::lower_bounds() const {
  return Eigen::VectorXd::Constant(kBlock, kLogitLower);
}
Eigen::VectorXd MountainCarTiedModel::upper_bounds() const {
  return Eigen::VectorXd::Constant(kBlock, kLogitUpper);
}

template <class T>
void MountainCarTiedModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  double shift = -1e300;  // the max logit, a double: exact derivatives, no overflow
  for (int k = 0; k < kBlock; ++k) shift = std::max(shift, ValueOf(theta[k]));
  // Every non-goal row has the same 9 block positions, so one softmax serves all rows.
  T p[kBlock], sum(0.0);
  for (int k = 0; k < kBlock; ++k) sum += (p[k] = exp(theta[k] - shift));
  for (int k = 0; k < kBlock; ++k) p[k] /= sum;
  for (int row = 0; row < pattern_->rows; ++row)
    for (int e = pattern_->row_ptr[row]; e < pattern_->row_ptr[row + 1]; ++e) out.Entry(e) = p[offset_[e]];
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(MountainCarTiedModel)

}  // namespace rdfl
