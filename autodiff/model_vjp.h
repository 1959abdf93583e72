#pragma once
// zᵀ ∂P_θ/∂θ, the last step of every θ-gradient on P's pattern (the IFT contraction of
// the objective, with z = ∂J/∂P; the MLE's with z = n_e / P_e), by the route the model
// class offers: its own vector–Jacobian product (ModelClass::VectorJacobianProduct, one
// call whatever p is) or the seed plan's Jet passes (⌈p/8⌉, or ⌈colours/8⌉ row-local).
#include <Eigen/Core>
#include <vector>

#include "autodiff/seeding.h"
#include "core/model_class.h"

namespace rdfl {

// The model's VJP when it has one and `use_model_vjp`, else ContractTransitionDerivative.
// `jet_passes` (optional) receives the number of Jet passes run (0 by the VJP route).
// Throws NumericalError when the VJP returns a non-finite entry, naming it.
Eigen::VectorXd TransitionVjp(const ModelClass& model, const SeedPlan& plan, const Eigen::VectorXd& theta,
                              const std::vector<double>& z, bool use_model_vjp, int* jet_passes = nullptr);

// Whether TransitionVjp takes the VJP route for this model and setting.
inline bool UsesModelVjp(const ModelClass& model, bool use_model_vjp) {
  return use_model_vjp && model.has_vector_jacobian_product();
}

}  // namespace rdfl
