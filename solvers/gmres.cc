#include "solvers/gmres.h"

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

double Dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// r = b − op(A) x; returns ‖r‖₂.
double Residual(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const std::vector<double>& x,
                std::vector<double>* r) {
  r->resize(b.size());
  Apply(A, transpose, x.data(), r->data());
  for (std::size_t i = 0; i < b.size(); ++i) (*r)[i] = b[i] - (*r)[i];
  return std::sqrt(Dot(*r, *r));
}

}  // namespace

GmresResult Gmres(const CsrMatrix& A, bool transpose, const std::vector<double>& b, const Preconditioner& M,
                  const GmresOptions& options, std::vector<double>* x) {
  const int n = A.n;
  if (static_cast<int>(x->size()) != n) x->assign(n, 0.0);
  GmresResult result;
  const double b_norm = std::sqrt(Dot(b, b));
  if (b_norm == 0.0) {
    x->assign(n, 0.0);
    result.converged = true;
    return result;
  }
  const double target = options.tolerance * b_norm;
  std::vector<double> r, z(n), w(n);
  double beta = Residual(A, transpose, b, *x, &r);
  const int m = std::max(1, options.restart);
  std::vector<std::vector<double>> V(m + 1, std::vector<double>(n));
  std::vector<double> H((m + 1) * m), cs(m), sn(m), g(m + 1), y(m);
  auto h = [&](int i, int j) -> double& { return H[i * m + j]; };
  while (beta > target && result.iterations < options.max_iterations) {
    for (int i = 0; i < n; ++i) V[0][i] = r[i] / beta;
    std::fill(g.begin(), g.end(), 0.0);
    g[0] = beta;
    int j = 0;
    for (; j < m && result.iterations < options.max_iterations; ++j) {
      ++result.iterations;
      M(V[j].data(), z.data());
      Apply(A, transpose, z.data(), w.data());
      for (int i = 0; i <= j; ++i) {  // modified Gram–Schmidt
        h(i, j) = Dot(w, V[i]);
        for (int k = 0; k < n; ++k) w[k] -= h(i, j) * V[i][k];
      }
      h(j + 1, j) = std::sqrt(Dot(w, w));
      if (h(j + 1, j) > 0.0)
        for (int k = 0; k < n; ++k) V[j + 1][k] = w[k] / h(j + 1, j);
      for (int i = 0; i < j; ++i) {  // previous rotations
        const double t = cs[i] * h(i, j) + sn[i] * h(i + 1, j);
        h(i + 1, j) = -sn[i] * h(i, j) + cs[i] * h(i + 1, j);
        h(i, j) = t;
      }
      const double d = std::hypot(h(j, j), h(j + 1, j));
      cs[j] = d > 0.0 ? h(j, j) / d : 1.0;
      sn[j] = d > 0.0 ? h(j + 1, j) / d : 0.0;
      h(j, j) = d;
      h(j + 1, j) = 0.0;
      g[j + 1] = -sn[j] * g[j];
      g[j] = cs[j] * g[j];
      if (std::abs(g[j + 1]) <= 0.5 * target || h(j, j) == 0.0) {
        ++j;
        break;
      }
    }
    // x += M⁻¹ (V y), H y = g (upper triangular).
    for (int i = j - 1; i >= 0; --i) {
      double s = g[i];
      for (int k = i + 1; k < j; ++k) s -= h(i, k) * y[k];
      y[i] = h(i, i) != 0.0 ? s / h(i, i) : 0.0;
    }
    std::fill(w.begin(), w.end(), 0.0);
    for (int i = 0; i < j; ++i)
      for (int k = 0; k < n; ++k) w[k] += y[i] * V[i][k];
    M(w.data(), z.data());
    for (int k = 0; k < n; ++k) (*x)[k] += z[k];
    beta = Residual(A, transpose, b, *x, &r);  // the true residual decides
  }
  result.relative_residual = beta / b_norm;
  result.converged = std::isfinite(beta) && beta <= target;
  return result;
}

}  // namespace rdfl
