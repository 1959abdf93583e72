#include "core/q_lift.h"

#include <cmath>

#include "core/error.h"

namespace rdfl {

namespace {
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}

Eigen::VectorXd LiftQ(const QLift* L, const Eigen::VectorXd& Q, int m) {
  if (!L) return Q;
  const Eigen::Map<const RowMajorMatrix> q(Q.data(), Q.size() / m, m);
  RowMajorMatrix out = (*L) * q;
  return Eigen::Map<const Eigen::VectorXd>(out.data(), out.size());
}

Eigen::VectorXd PullBackQGradient(const QLift* L, const Eigen::VectorXd& g_true, int m) {
  if (!L) return g_true;
  const Eigen::Map<const RowMajorMatrix> g(g_true.data(), g_true.size() / m, m);
  RowMajorMatrix out = L->transpose() * g;
  return Eigen::Map<const Eigen::VectorXd>(out.data(), out.size());
}

void ValidateQLift(const QLift& L, int n_true, int n_model, const std::string& what) {
  if (L.rows() != n_true || L.cols() != n_model)
    throw InputError(
        Cat(what, ": Q lift must be ", n_true, " x ", n_model, " (got ", L.rows(), " x ", L.cols(), ")"));
  for (int x = 0; x < L.outerSize(); ++x) {
    double sum = 0.0;
    for (QLift::InnerIterator it(L, x); it; ++it) {
      if (!(it.value() >= 0.0) || !std::isfinite(it.value()))
        throw InputError(Cat(what, ": Q lift row ", x, " has a negative or non-finite weight"));
      sum += it.value();
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw InputError(Cat(what, ": Q lift row ", x, " sums to ", sum, ", not 1"));
  }
}

}  // namespace rdfl
