#include "core/soft_bellman.h"

#include <algorithm>
#include <cmath>

namespace rdfl {

template <class T>
void SoftValue(const VectorT<T>& Q, int num_actions, double tau, VectorT<T>* V) {
  using std::exp;
  using std::log;
  const int n = static_cast<int>(Q.size()) / num_actions;
  V->resize(n);
  for (int s = 0; s < n; ++s) {
    const T* q = Q.data() + static_cast<std::ptrdiff_t>(s) * num_actions;
    double shift = ValueOf(q[0]);
    for (int a = 1; a < num_actions; ++a) shift = std::max(shift, ValueOf(q[a]));
    T sum(0.0);
    for (int a = 0; a < num_actions; ++a) sum += exp((q[a] - shift) / tau);
    (*V)[s] = shift + tau * log(sum);
  }
}

template <class T>
void SoftBackup(const Transitions<T>& P, const Eigen::VectorXd& R, double gamma, const VectorT<T>& V,
                VectorT<T>* Q) {
  const SparsityPattern& pat = *P.pattern;
  Q->resize(pat.rows);
  for (int i = 0; i < pat.rows; ++i) {
    T acc(0.0);
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) acc += P.values[e] * V[pat.col[e]];
    (*Q)[i] = R[i] + gamma * acc;
  }
}

void SoftPolicy(const Eigen::VectorXd& Q, int num_actions, double tau, Eigen::VectorXd* V,
                Eigen::VectorXd* pi) {
  const int n = static_cast<int>(Q.size()) / num_actions;
  if (V) V->resize(n);
  pi->resize(Q.size());
  for (int s = 0; s < n; ++s) {
    const double* q = Q.data() + static_cast<std::ptrdiff_t>(s) * num_actions;
    double* p = pi->data() + static_cast<std::ptrdiff_t>(s) * num_actions;
    const double shift = *std::max_element(q, q + num_actions);
    double sum = 0.0;
    for (int a = 0; a < num_actions; ++a) sum += (p[a] = std::exp((q[a] - shift) / tau));
    for (int a = 0; a < num_actions; ++a) p[a] /= sum;
    if (V) (*V)[s] = shift + tau * std::log(sum);
  }
}

Eigen::VectorXd GreedyPolicy(const Eigen::VectorXd& Q, int num_actions) {
  const int n = static_cast<int>(Q.size()) / num_actions;
  Eigen::VectorXd pi = Eigen::VectorXd::Zero(Q.size());
  for (int s = 0; s < n; ++s) {
    const double* q = Q.data() + static_cast<std::ptrdiff_t>(s) * num_actions;
    pi[static_cast<std::ptrdiff_t>(s) * num_actions + (std::max_element(q, q + num_actions) - q)] = 1.0;
  }
  return pi;
}

template void SoftValue<double>(const VectorT<double>&, int, double, VectorT<double>*);
template void SoftValue<Jet>(const VectorT<Jet>&, int, double, VectorT<Jet>*);
template void SoftBackup<double>(const Transitions<double>&, const Eigen::VectorXd&, double,
                                 const VectorT<double>&, VectorT<double>*);
template void SoftBackup<Jet>(const Transitions<Jet>&, const Eigen::VectorXd&, double, const VectorT<Jet>&,
                              VectorT<Jet>*);

}  // namespace rdfl
