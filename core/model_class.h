#pragma once
// A model class θ -> P_θ, written once over the scalar T.
//
// A domain author derives from ModelClass, puts RDFL_MODEL_CLASS_SCALARS() in the
// public part of the class body, writes one member template
//     template <class T> void TransitionsT(const T* theta, TransitionWriter<T>& out) const;
// in the .cc (writing P_θ through the checked `out`, core/transition_writer.h), and ends
// the .cc with RDFL_DEFINE_MODEL_CLASS_SCALARS(ClassName). The two virtual overloads
// (double and Jet) then forward to that one template.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/scalar.h"
#include "core/transition_writer.h"
#include "core/transitions.h"

namespace rdfl {

// Which parameters each row of P_θ depends on, in compressed-row form. Lets the
// gradient code seed only the rows a parameter touches (row-local seeding).
struct RowDependence {
  std::vector<int> row_ptr;  // size rows + 1
  std::vector<int> param;    // parameters of row i: param[row_ptr[i] .. row_ptr[i+1])
};

class ModelClass {
 public:
  virtual ~ModelClass() = default;

  virtual int num_params() const = 0;
  virtual std::vector<std::string> param_names() const;  // default: theta0, theta1, ...
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  // A θ inside the bounds where the model is smooth (used by gradcheck by default).
  virtual Eigen::VectorXd default_theta() const = 0;

  // The fixed sparsity pattern of P_θ, (n*m) x n, valid for every θ in the bounds.
  virtual std::shared_ptr<const SparsityPattern> pattern() const = 0;
  // nullptr means every row may depend on every parameter (dense seeding).
  virtual const RowDependence* row_dependence() const { return nullptr; }

  // Fills values[pattern().nnz()] with P_θ. theta has num_params() entries.
  virtual void Transitions(const double* theta, double* values) const = 0;
  virtual void Transitions(const Jet* theta, Jet* values) const = 0;

  // Optional reverse mode, a vector–Jacobian product: grad[j] = Σ_e z[e] ∂P_θ,e/∂θ_j for
  // z on the pattern (nnz entries, pattern order), grad of num_params() entries. A class
  // that implements it and returns true from has_vector_jacobian_product() is not
  // differentiated by Jet passes in the IFT gradient: the objective calls it once per
  // gradient with z = ∂J/∂P, whatever p is (docs/architecture.md, step 4). The Jet
  // overload above stays required (the validator, gradcheck's unrolled Jets and
  // --grad-mode unroll use it). The validator checks it against central differences of
  // Transitions along random directions (core/vjp_check.h). The default throws.
  virtual bool has_vector_jacobian_product() const { return false; }
  virtual void VectorJacobianProduct(const double* theta, const double* z, double* grad) const;

  // Convenience: P_θ as a TransitionsD.
  TransitionsD Evaluate(const Eigen::VectorXd& theta) const;
  // Throws InputError if theta has the wrong size, is not finite or is out of bounds.
  void CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const;
};

// The seeded starting point every iterative fit begins from (restart 0 of DF and RDF,
// and the counts MLE): default_theta() plus independent uniform noise in ±5% of each
// parameter's box width (infinite bounds count as default ± 1), clipped to the box.
// Derived from `seed` alone, so all methods of one seed share it, and a different seed
// gives a different start (optimisation variability enters the seed-to-seed spread).
inline constexpr double kStartJitter = 0.05;
Eigen::VectorXd SeededStart(const ModelClass& model, std::uint64_t seed);
// The same for any parameter box (the LQR family's model classes use it too).
Eigen::VectorXd SeededStart(const Eigen::VectorXd& default_theta, const Eigen::VectorXd& lower,
                            const Eigen::VectorXd& upper, std::uint64_t seed);

}  // namespace rdfl

// Declares the scalar overloads and the template the author writes. It contains no
// access specifier, so the members take the access in force where it is placed and
// everything after it keeps that access (put it under `public:`).
//
// The overrides are inline and call functions only RDFL_DEFINE_MODEL_CLASS_SCALARS
// defines: a class whose .cc forgets that macro fails to link with an undefined
// reference (or, for a class in an anonymous namespace, "relocation ... against
// undefined symbol ... recompile with -fPIC") whose symbol names the macro, e.g.
// `CorridorModel::TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(double const*, double*)`.
#define RDFL_MODEL_CLASS_SCALARS()                                                                         \
  void Transitions(const double* theta, double* values) const override {                                   \
    TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(theta, values);                                   \
  }                                                                                                        \
  void Transitions(const ::rdfl::Jet* theta, ::rdfl::Jet* values) const override {                         \
    TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(theta, values);                                   \
  }                                                                                                        \
  void TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(const double* theta, double* values) const;    \
  void TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(const ::rdfl::Jet* theta, ::rdfl::Jet* values) \
      const;                                                                                               \
  template <class T>                                                                                       \
  void TransitionsT(const T* theta, ::rdfl::TransitionWriter<T>& out) const;

// Defines the overloads in the .cc that holds TransitionsT's body: each wraps the value
// array in a TransitionWriter over pattern() labelled with the class name.
#define RDFL_DEFINE_MODEL_CLASS_SCALARS(Class)                                                          \
  void Class::TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(const double* theta, double* values) \
      const {                                                                                           \
    const auto pattern_of_model = pattern();                                                            \
    ::rdfl::TransitionWriter<double> out(*pattern_of_model, values, #Class);                            \
    TransitionsT<double>(theta, out);                                                                   \
  }                                                                                                     \
  void Class::TransitionsDefinedBy_RDFL_DEFINE_MODEL_CLASS_SCALARS(const ::rdfl::Jet* theta,            \
                                                                   ::rdfl::Jet* values) const {         \
    const auto pattern_of_model = pattern();                                                            \
    ::rdfl::TransitionWriter<::rdfl::Jet> out(*pattern_of_model, values, #Class);                       \
    TransitionsT<::rdfl::Jet>(theta, out);                                                              \
  }
