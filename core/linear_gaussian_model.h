#pragma once
// A linear-Gaussian model class θ -> (A_θ, B_θ, c_θ, Σ_θ), written once over the scalar T
// (the counterpart of core/model_class.h for the soft-LQR planner family).
//
// A model author derives from LinearGaussianModelClass, puts
// RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS() under `public:`, writes one member template
//     template <class T> void EvaluateT(const T* theta, LinearGaussian<T>* out) const;
// in the .cc and ends the .cc with RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(ClassName).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/scalar.h"

namespace rdfl {

class LinearGaussianModelClass {
 public:
  virtual ~LinearGaussianModelClass() = default;

  virtual int num_params() const = 0;
  virtual int state_dim() const = 0;
  virtual int control_dim() const = 0;
  virtual std::vector<std::string> param_names() const;  // default: theta0, theta1, ...
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  virtual Eigen::VectorXd default_theta() const = 0;

  // Fills *out (resized by the callee) from theta[num_params()].
  virtual void Evaluate(const double* theta, LinearGaussian<double>* out) const = 0;
  virtual void Evaluate(const Jet* theta, LinearGaussian<Jet>* out) const = 0;

  // Checked convenience: θ checked (CheckTheta), the result validated (shapes match
  // state_dim()/control_dim(), finite, Σ symmetric PSD), InputError naming `what`.
  LinearGaussian<double> Evaluate(const Eigen::VectorXd& theta, const std::string& what = "model") const;
  // Throws InputError if theta has the wrong size, is not finite or is out of bounds.
  void CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const;
};

}  // namespace rdfl

#define RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()                                                        \
  void Evaluate(const double* theta, ::rdfl::LinearGaussian<double>* out) const override;           \
  void Evaluate(const ::rdfl::Jet* theta, ::rdfl::LinearGaussian<::rdfl::Jet>* out) const override; \
  using ::rdfl::LinearGaussianModelClass::Evaluate;                                                 \
  template <class T>                                                                                \
  void EvaluateT(const T* theta, ::rdfl::LinearGaussian<T>* out) const;

#define RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(Class)                                           \
  void Class::Evaluate(const double* theta, ::rdfl::LinearGaussian<double>* out) const {           \
    EvaluateT<double>(theta, out);                                                                 \
  }                                                                                                \
  void Class::Evaluate(const ::rdfl::Jet* theta, ::rdfl::LinearGaussian<::rdfl::Jet>* out) const { \
    EvaluateT<::rdfl::Jet>(theta, out);                                                            \
  }
