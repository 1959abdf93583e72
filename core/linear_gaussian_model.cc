#include "core/linear_gaussian_model.h"

#include "core/error.h"

namespace rdfl {

std::vector<std::string> LinearGaussianModelClass::param_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < num_params(); ++i) names.push_back(Cat("theta", i));
  return names;
}

void LinearGaussianModelClass::CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const {
  if (theta.size() != num_params())
    throw InputError(Cat(what, ": theta has ", theta.size(), " entries, the model has ", num_params()));
  const Eigen::VectorXd lo = lower_bounds(), hi = upper_bounds();
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta(i))) throw InputError(Cat(what, ": theta[", i, "] is not finite"));
    if (theta(i) < lo(i) || theta(i) > hi(i))
      throw InputError(Cat(what, ": theta[", i, "] = ", theta(i), " is outside [", lo(i), ", ", hi(i), "]"));
  }
}

LinearGaussian<double> LinearGaussianModelClass::Evaluate(const Eigen::VectorXd& theta,
                                                          const std::string& what) const {
  CheckTheta(theta, what);
  LinearGaussian<double> out;
  Evaluate(theta.data(), &out);
  ValidateLinearGaussian(out, what);
  if (out.state_dim() != state_dim() || out.control_dim() != control_dim())
    throw InputError(Cat(what, ": the model wrote an ", out.state_dim(), "x", out.control_dim(),
                         " system, it declares state_dim ", state_dim(), " and control_dim ", control_dim()));
  return out;
}

}  // namespace rdfl
