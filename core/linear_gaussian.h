#pragma once
// Linear-Gaussian dynamics and quadratic rewards: the data the soft-LQR planner family
// (solvers/soft_lqr.h) plans with, written over the scalar T like the tabular P_θ.
//
//   x' = A x + B u + c + ε,   ε ~ N(0, Σ)                      (state n, control m)
//   r(x, u) = −½ zᵀ H z + hᵀ z + r0,   z = [x; u]               (one reward basis)
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/preference.h"
#include "core/scalar.h"

namespace rdfl {

template <class T>
using MatrixX = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using VectorX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <class T>
struct LinearGaussian {
  MatrixX<T> A;      // n × n
  MatrixX<T> B;      // n × m
  VectorX<T> c;      // n
  MatrixX<T> Sigma;  // n × n, symmetric positive semi-definite
  int state_dim() const { return static_cast<int>(A.rows()); }
  int control_dim() const { return static_cast<int>(B.cols()); }
};

// Throws InputError naming `what` and the field: wrong shapes, non-finite entries, or a
// Σ that is not symmetric positive semi-definite.
void ValidateLinearGaussian(const LinearGaussian<double>& system, const std::string& what);

struct QuadraticReward {
  Eigen::MatrixXd H;  // (n+m) × (n+m), symmetric
  Eigen::VectorXd h;  // n+m
  double r0 = 0.0;
  // Throws InputError naming `what`: shapes that do not fit (n, m), asymmetric H, non-finite.
  void Validate(int n, int m, const std::string& what) const;
};

// R_w = Σ_k w_k r_k over the bases (same simplex weights as the tabular CombineRewards).
QuadraticReward CombineQuadraticRewards(const std::vector<QuadraticReward>& bases, const Preference& w);

// r(x, u), for any scalar (the Monte Carlo rollouts evaluate it on Jets).
template <class T>
T EvaluateReward(const QuadraticReward& r, const VectorX<T>& x, const VectorX<T>& u) {
  VectorX<T> z(x.size() + u.size());
  z << x, u;
  const VectorX<T> Hz = r.H.cast<T>() * z;
  return T(-0.5) * z.dot(Hz) + r.h.cast<T>().dot(z) + T(r.r0);
}

// The initial state distribution x0 ~ N(mean, covariance) of a deployment.
struct InitialState {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  void Validate(int n, const std::string& what) const;  // InputError
};

}  // namespace rdfl
