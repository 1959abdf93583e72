#include "autodiff/model_vjp.h"

#include <cmath>

#include "autodiff/implicit_gradient.h"
#include "core/error.h"

namespace rdfl {

Eigen::VectorXd TransitionVjp(const ModelClass& model, const SeedPlan& plan, const Eigen::VectorXd& theta,
                              const std::vector<double>& z, bool use_model_vjp, int* jet_passes) {
  if (!UsesModelVjp(model, use_model_vjp)) {
    if (jet_passes) *jet_passes = plan.num_passes();
    return ContractTransitionDerivative(model, plan, theta, z);
  }
  if (static_cast<int>(z.size()) != model.pattern()->nnz())
    throw InputError(
        Cat("adjoint weights have ", z.size(), " entries for a pattern of ", model.pattern()->nnz()));
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(model.num_params());
  model.VectorJacobianProduct(theta.data(), z.data(), grad.data());
  for (Eigen::Index j = 0; j < grad.size(); ++j)
    if (!std::isfinite(grad[j]))
      throw NumericalError(Cat("the model's vector-Jacobian product: entry ", j, " is ", grad[j]));
  if (jet_passes) *jet_passes = 0;
  return grad;
}

}  // namespace rdfl
