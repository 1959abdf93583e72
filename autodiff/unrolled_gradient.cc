#include "autodiff/unrolled_gradient.h"

#include <cmath>

#include "core/soft_bellman.h"

namespace rdfl {

UnrolledJacobian UnrolledQJacobian(const ModelClass& model, const Eigen::VectorXd& theta,
                                   const Problem& problem, const Eigen::VectorXd& R, double tau,
                                   const Eigen::VectorXd& Q_star, const UnrollOptions& options,
                                   const Eigen::MatrixXd* directions) {
  const int p = model.num_params();
  const int k_total = directions ? static_cast<int>(directions->cols()) : p;
  const int rows = static_cast<int>(Q_star.size());
  UnrolledJacobian out;
  out.dQ = Eigen::MatrixXd::Zero(rows, k_total);
  out.converged = true;
  Transitions<Jet> P;
  P.pattern = model.pattern();
  P.values.assign(P.pattern->nnz(), Jet(0.0));
  std::vector<Jet> theta_jet;
  // Unrolling propagates every parameter into every row, so passes are always dense.
  for (int begin = 0; begin < k_total; begin += kJetStride) {
    const int end = std::min(k_total, begin + kJetStride);
    theta_jet.assign(p, Jet(0.0));
    for (int j = 0; j < p; ++j) {
      theta_jet[j] = Jet(theta[j]);
      for (int c = begin; c < end; ++c)
        theta_jet[j].v[c - begin] = directions ? (*directions)(j, c) : (j == c ? 1.0 : 0.0);
    }
    model.Transitions(theta_jet.data(), P.values.data());
    VectorT<Jet> Q(rows), Qnext, V;
    for (int i = 0; i < rows; ++i) Q[i] = Jet(Q_star[i]);
    int it = 0;
    bool converged = false;
    while (it < options.max_iterations) {
      SoftValue(Q, problem.num_actions, tau, &V);
      SoftBackup(P, R, problem.gamma, V, &Qnext);
      ++it;
      double change = 0.0, scale = 1.0;
      for (int i = 0; i < rows; ++i)
        for (int k = 0; k < end - begin; ++k) {
          change = std::max(change, std::abs(Qnext[i].v[k] - Q[i].v[k]));
          scale = std::max(scale, std::abs(Qnext[i].v[k]));
        }
      Q.swap(Qnext);
      if (change <= options.tolerance * scale) {
        converged = true;
        break;
      }
    }
    out.iterations = std::max(out.iterations, it);
    out.converged = out.converged && converged;
    for (int i = 0; i < rows; ++i)
      for (int j = begin; j < end; ++j) out.dQ(i, j) = Q[i].v[j - begin];
  }
  return out;
}

}  // namespace rdfl
