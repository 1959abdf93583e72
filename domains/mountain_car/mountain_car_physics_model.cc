#include "domains/mountain_car/mountain_car_physics_model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "domains/mountain_car/mountain_car_domain.h"

namespace rdfl {

namespace {

// θ is dimensionless where the physics has a scale, so one Adam step means the same
// relative change for each parameter: force = kForceUnit·θ₀, spring = kSpringUnit·θ₁.
constexpr double kForceUnit = 0.001;    // Gymnasium's force
constexpr double kSpringUnit = 0.0075;  // 3 · gravity 0.0025: d/dx of −0.0025·cos(3x) at x = −π/6
constexpr double kValleyFloor = -0.5235987755982988;  // −π/6, where cos(3x) = 0
constexpr double kKernelCells = 0.5;                  // Gaussian kernel width in grid cells per axis

}  // namespace

MountainCarPhysicsModel::MountainCarPhysicsModel(const Grid& grid,
                                                 std::shared_ptr<const SparsityPattern> stencil)
    : pattern_(std::move(stencil)), cell_x_(grid.axis(0).step), cell_v_(grid.axis(1).step) {
  row_x_.resize(pattern_->rows);
  row_v_.resize(pattern_->rows);
  for (int row = 0; row < pattern_->rows; ++row) {
    const auto x = grid.Coordinates(row / kMountainCarActions);
    row_x_[row] = x[0];
    row_v_[row] = x[1];
  }
  entry_x_.resize(pattern_->nnz());
  entry_v_.resize(pattern_->nnz());
  for (int e = 0; e < pattern_->nnz(); ++e) {
    const auto x = grid.Coordinates(pattern_->col[e]);
    entry_x_[e] = x[0];
    entry_v_[e] = x[1];
  }
}

std::vector<std::string> MountainCarPhysicsModel::param_names() const {
  return {"force/0.001", "spring/0.0075", "valley_position"};
}
Eigen::VectorXd MountainCarPhysicsModel::lower_bounds() const { return Eigen::Vector3d(0.0, 0.0, -1.2); }
Eigen::VectorXd MountainCarPhysicsModel::upper_bounds() const { return Eigen::Vector3d(3.0, 3.0, 0.5); }
// The true physics linearised at the valley floor.
Eigen::VectorXd MountainCarPhysicsModel::default_theta() const {
  return Eigen::Vector3d(1.0, 1.0, kValleyFloor);
}

template <class T>
void MountainCarPhysicsModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  const double inv = 1.0 / (2.0 * kKernelCells * kKernelCells);
  std::vector<T> logit;
  for (int row = 0; row < pattern_->rows; ++row) {
    const int begin = pattern_->row_ptr[row], end = pattern_->row_ptr[row + 1];
    if (begin == end) continue;  // goal node: the episode is over
    const int a = row % kMountainCarActions;
    // No clipping: a prediction outside the box puts its mass on the stencil's border
    // nodes through the kernel, and clipping would make P_θ kinked in θ.
    const T v = row_v_[row] + kForceUnit * theta[0] * double(a - 1) -
                kSpringUnit * theta[1] * (row_x_[row] - theta[2]);
    const T x = row_x_[row] + v;
    logit.resize(end - begin);
    double shift = -1e300;  // the max logit, a double: exact derivatives, no overflow
    for (int e = begin; e < end; ++e) {
      const T dx = (entry_x_[e] - x) / cell_x_, dv = (entry_v_[e] - v) / cell_v_;
      logit[e - begin] = -(dx * dx + dv * dv) * inv;
      shift = std::max(shift, ValueOf(logit[e - begin]));
    }
    T sum(0.0);
    for (int e = begin; e < end; ++e) sum += (out.Entry(e) = exp(logit[e - begin] - shift));
    for (int e = begin; e < end; ++e) out.Entry(e) /= sum;
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(MountainCarPhysicsModel)

}  // namespace rdfl
