#include "core/model_class.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {

std::vector<std::string> ModelClass::param_names() const {
  std::vector<std::string> names;
  for (int j = 0; j < num_params(); ++j) names.push_back(Cat("theta", j));
  return names;
}

void ModelClass::VectorJacobianProduct(const double*, const double*, double*) const {
  throw InputError(
      "this model class has no vector-Jacobian product (has_vector_jacobian_product() is false)");
}

TransitionsD ModelClass::Evaluate(const Eigen::VectorXd& theta) const {
  TransitionsD P;
  P.pattern = pattern();
  P.values.assign(P.pattern->nnz(), 0.0);
  Transitions(theta.data(), P.values.data());
  return P;
}

void ModelClass::CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const {
  if (theta.size() != num_params())
    throw InputError(
        Cat(what, ": the model has ", num_params(), " parameters (got ", theta.size(), " values)"));
  const Eigen::VectorXd lo = lower_bounds(), hi = upper_bounds();
  // The names only for the message: a model of p = 10⁶ values (core/transition_values.h)
  // would otherwise build 10⁶ strings per evaluation.
  for (int j = 0; j < theta.size(); ++j) {
    if (!std::isfinite(theta[j])) throw InputError(Cat(what, ": ", param_names()[j], " is not finite"));
    if (theta[j] < lo[j] || theta[j] > hi[j])
      throw InputError(Cat(what, ": ", param_names()[j], " = ", theta[j], " is outside its bounds [", lo[j],
                           ", ", hi[j], "]"));
  }
}

Eigen::VectorXd SeededStart(const ModelClass& model, std::uint64_t seed) {
  return SeededStart(model.default_theta(), model.lower_bounds(), model.upper_bounds(), seed);
}

Eigen::VectorXd SeededStart(const Eigen::VectorXd& d, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                            std::uint64_t seed) {
  Rng rng(DeriveSeed(seed, 0x57a27));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd theta(d.size());
  for (int j = 0; j < d.size(); ++j) {
    const double l = std::isfinite(lo[j]) ? lo[j] : d[j] - 1.0, h = std::isfinite(hi[j]) ? hi[j] : d[j] + 1.0;
    theta[j] = std::clamp(d[j] + kStartJitter * (h - l) * u(rng), lo[j], hi[j]);
  }
  return theta;
}

}  // namespace rdfl
