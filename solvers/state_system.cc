#include "solvers/state_system.h"

#include <algorithm>

#include "core/error.h"

namespace rdfl {

StateSystem::StateSystem(std::shared_ptr<const SparsityPattern> pattern, int num_actions)
    : pattern_(std::move(pattern)), num_actions_(num_actions) {
  const SparsityPattern& P = *pattern_;
  if (P.rows % num_actions != 0 || P.rows / num_actions != P.cols)
    throw InputError(
        Cat("transitions must be (n*m) x n: got ", P.rows, " x ", P.cols, " with m = ", num_actions));
  const int n = P.cols;
  std::vector<std::vector<int>> cols(n);
  for (int s = 0; s < n; ++s) {
    cols[s].push_back(s);
    for (int a = 0; a < num_actions; ++a) {
      const int i = s * num_actions + a;
      cols[s].insert(cols[s].end(), P.col.begin() + P.row_ptr[i], P.col.begin() + P.row_ptr[i + 1]);
    }
  }
  const SparsityPattern A = SparsityPattern::FromRows(n, std::move(cols));
  skeleton_.n = n;
  skeleton_.row_ptr = A.row_ptr;
  skeleton_.col = A.col;
  skeleton_.val.assign(A.nnz(), 0.0);
  auto position = [&](int s, int c) {
    const auto begin = skeleton_.col.begin() + skeleton_.row_ptr[s];
    const auto end = skeleton_.col.begin() + skeleton_.row_ptr[s + 1];
    return static_cast<int>(std::lower_bound(begin, end, c) - skeleton_.col.begin());
  };
  diag_.resize(n);
  for (int s = 0; s < n; ++s) diag_[s] = position(s, s);
  dest_.resize(P.nnz());
  for (int i = 0; i < P.rows; ++i)
    for (int e = P.row_ptr[i]; e < P.row_ptr[i + 1]; ++e) dest_[e] = position(i / num_actions, P.col[e]);
}

void StateSystem::Assemble(const TransitionsD& P, const Eigen::VectorXd& pi, double gamma,
                           CsrMatrix* A) const {
  if (A->row_ptr != skeleton_.row_ptr) *A = skeleton_;
  std::fill(A->val.begin(), A->val.end(), 0.0);
  for (int s = 0; s < skeleton_.n; ++s) A->val[diag_[s]] = 1.0;
  const SparsityPattern& pat = *pattern_;
  for (int i = 0; i < pat.rows; ++i) {
    const double g = gamma * pi[i];
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) A->val[dest_[e]] -= g * P.values[e];
  }
}

Eigen::VectorXd ApplyPolicy(const Eigen::VectorXd& pi, int m, const Eigen::VectorXd& x) {
  const Eigen::Index n = pi.size() / m;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < pi.size(); ++i) out[i / m] += pi[i] * x[i];
  return out;
}

Eigen::VectorXd ApplyPolicyTranspose(const Eigen::VectorXd& pi, int m, const Eigen::VectorXd& v) {
  Eigen::VectorXd out(pi.size());
  for (Eigen::Index i = 0; i < pi.size(); ++i) out[i] = pi[i] * v[i / m];
  return out;
}

Eigen::VectorXd Multiply(const TransitionsD& P, const Eigen::VectorXd& x) {
  const SparsityPattern& pat = *P.pattern;
  Eigen::VectorXd out(pat.rows);
  for (int i = 0; i < pat.rows; ++i) {
    double acc = 0.0;
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) acc += P.values[e] * x[pat.col[e]];
    out[i] = acc;
  }
  return out;
}

Eigen::VectorXd MultiplyTranspose(const TransitionsD& P, const Eigen::VectorXd& y) {
  const SparsityPattern& pat = *P.pattern;
  Eigen::VectorXd out = Eigen::VectorXd::Zero(pat.cols);
  for (int i = 0; i < pat.rows; ++i)
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) out[pat.col[e]] += P.values[e] * y[i];
  return out;
}

}  // namespace rdfl
