#include "solvers/gmres.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace rdfl {

void Apply(const CsrMatrix& A, bool transpose, const double* x, double* y) {
  if (transpose) {
    std::fill(y, y + A.n, 0.0);
    for (int i = 0; i < A.n; ++i)
      for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) y[A.col[e]] += A.val[e] * x[i];
  } else {
    for (int i = 0; i < A.n; ++i) {
      double acc = 0.0;
      for (int e = A.row_ptr[i]; e < A.row_ptr[i + 1]; ++e) acc += A.val[e] * x[A.col[e]];
      y[i] = acc;
    }
  }
}

namespace {

using Vec = Eigen::VectorXd;

// r = b − op(A) x; returns ‖r‖₂.
double Residual(const CsrMatrix& A, bool transpose, const Eigen::Map<const Vec>& b, const Vec& x, Vec* r) {
  Apply(A, transpose, x.data(), r->data());
  *r = b - *r;
  return r->norm();
}

}  // namespace

GmresResult Gmres(const CsrMatrix& A, bool transpose, const std::vector<double>& b_in,
                  const Preconditioner& M, const GmresOptions& options, std::vector<double>* x_io,
                  GmresWorkspace* workspace) {
  const int n = A.n;
  if (static_cast<int>(x_io->size()) != n) x_io->assign(n, 0.0);
  GmresResult result;
  const Eigen::Map<const Vec> b(b_in.data(), n);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x_io->assign(n, 0.0);
    result.converged = true;
    return result;
  }
  const double target = options.tolerance * b_norm;
  Vec x = Eigen::Map<const Vec>(x_io->data(), n), r(n), z(n), w(n);
  double beta = Residual(A, transpose, b, x, &r);
  const int m = std::max(1, std::min(options.restart, std::max(1, options.max_iterations)));
  // The Krylov basis, left uninitialised: only the columns an iteration reaches are
  // touched, so a solve that stops early pays for few of the m + 1 columns.
  GmresWorkspace local;
  Eigen::MatrixXd& V = (workspace ? workspace : &local)->V;
  if (V.rows() != n || V.cols() < m + 1) V.resize(n, m + 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);
  Vec cs(m), sn(m), g(m + 1), y(m), h(m + 1);
  while (beta > target && result.iterations < options.max_iterations) {
    V.col(0) = r / beta;
    g.setZero();
    g[0] = beta;
    int j = 0;
    for (; j < m && result.iterations < options.max_iterations; ++j) {
      ++result.iterations;
      M(V.col(j).data(), z.data());
      Apply(A, transpose, z.data(), w.data());
      // Classical Gram–Schmidt applied twice (CGS2): as stable as modified Gram–Schmidt
      // and two matrix–vector products over the basis instead of 2(j + 1) vector passes.
      const auto basis = V.leftCols(j + 1);
      h.head(j + 1).noalias() = basis.transpose() * w;
      w.noalias() -= basis * h.head(j + 1);
      const Vec correction = basis.transpose() * w;
      w.noalias() -= basis * correction;
      H.col(j).head(j + 1) = h.head(j + 1) + correction;
      H(j + 1, j) = w.norm();
      if (H(j + 1, j) > 0.0) V.col(j + 1) = w / H(j + 1, j);
      for (int i = 0; i < j; ++i) {  // previous rotations
        const double t = cs[i] * H(i, j) + sn[i] * H(i + 1, j);
        H(i + 1, j) = -sn[i] * H(i, j) + cs[i] * H(i + 1, j);
        H(i, j) = t;
      }
      const double d = std::hypot(H(j, j), H(j + 1, j));
      cs[j] = d > 0.0 ? H(j, j) / d : 1.0;
      sn[j] = d > 0.0 ? H(j + 1, j) / d : 0.0;
      H(j, j) = d;
      H(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      if (std::abs(g[j + 1]) <= 0.5 * target || H(j, j) == 0.0) {
        ++j;
        break;
      }
    }
    // x += M⁻¹ (V y), H y = g (upper triangular).
    for (int i = j - 1; i >= 0; --i) {
      double s = g[i];
      for (int k = i + 1; k < j; ++k) s -= H(i, k) * y[k];
      y[i] = H(i, i) != 0.0 ? s / H(i, i) : 0.0;
    }
    w.noalias() = V.leftCols(j) * y.head(j);
    M(w.data(), z.data());
    x += z;
    beta = Residual(A, transpose, b, x, &r);  // the true residual decides
  }
  std::copy(x.data(), x.data() + n, x_io->begin());
  result.relative_residual = beta / b_norm;
  result.converged = std::isfinite(beta) && beta <= target;
  return result;
}

}  // namespace rdfl
