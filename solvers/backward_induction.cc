#include "solvers/backward_induction.h"

#include "core/error.h"

namespace rdfl {

template <class T>
std::vector<VectorT<T>> SoftBackwardInduction(const Transitions<T>& P, const Eigen::VectorXd& R, double gamma,
                                              double tau, int num_actions, int horizon) {
  if (horizon < 1) throw InputError(Cat("--horizon: must be >= 1 (got ", horizon, ")"));
  std::vector<VectorT<T>> Q(horizon);
  VectorT<T> V = VectorT<T>::Constant(P.cols(), T(0.0));
  for (int t = horizon - 1; t >= 0; --t) {
    SoftBackup(P, R, gamma, V, &Q[t]);
    SoftValue(Q[t], num_actions, tau, &V);
  }
  return Q;
}

double FiniteHorizonReturn(const std::vector<Eigen::VectorXd>& Q, const TransitionsD& P_true,
                           const Eigen::VectorXd& R, const Eigen::VectorXd& d0, double gamma, double tau,
                           int num_actions) {
  const SparsityPattern& pat = *P_true.pattern;
  Eigen::VectorXd d = d0, V, pi;
  double J = 0.0, discount = 1.0;
  for (const auto& Qt : Q) {
    SoftPolicy(Qt, num_actions, tau, &V, &pi);
    Eigen::VectorXd next = Eigen::VectorXd::Zero(d.size());
    for (int i = 0; i < pat.rows; ++i) {
      const double mass = d[i / num_actions] * pi[i];
      J += discount * mass * R[i];
      for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) next[pat.col[e]] += mass * P_true.values[e];
    }
    d = next;
    discount *= gamma;
  }
  return J;
}

template std::vector<VectorT<double>> SoftBackwardInduction<double>(const Transitions<double>&,
                                                                    const Eigen::VectorXd&, double, double,
                                                                    int, int);
template std::vector<VectorT<Jet>> SoftBackwardInduction<Jet>(const Transitions<Jet>&, const Eigen::VectorXd&,
                                                              double, double, int, int);

}  // namespace rdfl
