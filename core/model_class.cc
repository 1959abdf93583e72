#include "core/model_class.h"

#include <cmath>

#include "core/error.h"

namespace rdfl {

std::vector<std::string> ModelClass::param_names() const {
  std::vector<std::string> names;
  for (int j = 0; j < num_params(); ++j) names.push_back(Cat("theta", j));
  return names;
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
    throw InputError(Cat(what, ": the model has ", num_params(), " parameters (got ", theta.size(), " values)"));
  const Eigen::VectorXd lo = lower_bounds(), hi = upper_bounds();
  const auto names = param_names();
  for (int j = 0; j < theta.size(); ++j) {
    if (!std::isfinite(theta[j])) throw InputError(Cat(what, ": ", names[j], " is not finite"));
    if (theta[j] < lo[j] || theta[j] > hi[j])
      throw InputError(Cat(what, ": ", names[j], " = ", theta[j], " is outside its bounds [", lo[j], ", ", hi[j], "]"));
  }
}

}  // namespace rdfl
