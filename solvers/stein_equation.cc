#include "solvers/stein_equation.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace rdfl {

double SpectralRadius(const Eigen::MatrixXd& A) {
  if (A.size() == 0) return 0.0;
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

template <class T>
MatrixX<T> SolveStein(const MatrixX<T>& A, const MatrixX<T>& Q, double gamma, const std::string& where) {
  const Eigen::Index n = A.rows();
  // vec(Aᵀ X A) = (Aᵀ ⊗ Aᵀ) vec X, column-major vec: entry (i + n j, k + n l) = A(k, i) A(l, j).
  MatrixX<T> system = MatrixX<T>::Identity(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index l = 0; l < n; ++l)
        for (Eigen::Index k = 0; k < n; ++k) system(i + n * j, k + n * l) -= T(gamma) * A(k, i) * A(l, j);
  const VectorX<T> rhs = Eigen::Map<const VectorX<T>>(Q.data(), n * n);
  Eigen::PartialPivLU<MatrixX<T>> lu(system);
  const VectorX<T> x = lu.solve(rhs);
  MatrixX<T> X = Eigen::Map<const MatrixX<T>>(x.data(), n, n);
  for (Eigen::Index i = 0; i < X.size(); ++i)
    if (!std::isfinite(ValueOf(X.data()[i])))
      throw NumericalError(
          Cat(where, ": the Stein equation X = Q + gamma A'XA is singular (gamma rho(A)^2 >= 1?)"));
  return X;
}

template MatrixX<double> SolveStein(const MatrixX<double>&, const MatrixX<double>&, double,
                                    const std::string&);
template MatrixX<Jet> SolveStein(const MatrixX<Jet>&, const MatrixX<Jet>&, double, const std::string&);

}  // namespace rdfl
