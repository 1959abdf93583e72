#include "core/vjp_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {

void CheckVectorJacobianProduct(const ModelClass& model, const Eigen::VectorXd& theta, int directions,
                                std::uint64_t seed, const std::string& what) {
  const int p = model.num_params(), nnz = model.pattern()->nnz();
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  const double eps = std::numeric_limits<double>::epsilon();
  const double h = std::cbrt(eps) * std::max(1.0, theta.cwiseAbs().maxCoeff());
  Rng rng(DeriveSeed(seed, 0x7b1c));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> plus(nnz), minus(nnz), grad(p);
  for (int k = 0; k < directions; ++k) {
    std::vector<double> z(nnz);
    for (double& v : z) v = u(rng);
    Eigen::VectorXd d(p);
    for (int j = 0; j < p; ++j) d[j] = theta[j] - h >= lo[j] && theta[j] + h <= hi[j] ? u(rng) : 0.0;
    if (d.cwiseAbs().maxCoeff() == 0.0) continue;  // θ on the box's boundary everywhere
    const Eigen::VectorXd th_plus = theta + h * d, th_minus = theta - h * d;
    model.Transitions(th_plus.data(), plus.data());
    model.Transitions(th_minus.data(), minus.data());
    double fd = 0.0, scale = 0.0;
    for (int e = 0; e < nnz; ++e) {
      const double diff = z[e] * (plus[e] - minus[e]) / (2 * h);
      fd += diff;
      scale += std::abs(diff);
    }
    std::fill(grad.begin(), grad.end(), 0.0);
    model.VectorJacobianProduct(theta.data(), z.data(), grad.data());
    const double vjp = Eigen::Map<const Eigen::VectorXd>(grad.data(), p).dot(d);
    const double tolerance = 1e-5 * scale + 8.0 * nnz * eps / h + 1e-12;
    if (!std::isfinite(vjp) || std::abs(vjp - fd) > tolerance)
      throw InputError(Cat(what, ": the vector-Jacobian product disagrees with central differences of ",
                           "the transitions along random direction ", k, ": VJP(theta, z)·d = ", vjp,
                           " but z'(P(theta + h d) - P(theta - h d))/2h = ", fd, " (h = ", h, ", tolerance ",
                           tolerance, "; is it z' dP/dtheta?)"));
  }
}

}  // namespace rdfl
