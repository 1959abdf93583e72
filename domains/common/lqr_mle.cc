#include "domains/common/lqr_mle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {

std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const BehaviourPolicy& behaviour, int episodes, int horizon,
                                             std::uint64_t seed) {
  Rng rng(DeriveSeed(seed, 0x1a5));
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  // x0 = mean + L z with L Lᵀ = covariance (a point mass when the covariance is zero).
  const bool point = initial.covariance.isZero(0.0);
  const Eigen::MatrixXd L = point
                                ? Eigen::MatrixXd(initial.covariance)
                                : Eigen::MatrixXd(Eigen::LLT<Eigen::MatrixXd>(initial.covariance).matrixL());
  std::vector<LqrTransition> data;
  for (int e = 0; e < episodes; ++e) {
    Eigen::VectorXd z(initial.mean.size());
    for (Eigen::Index j = 0; j < z.size(); ++j) z[j] = normal(rng);
    Eigen::VectorXd x = initial.mean + L * z;
    for (int t = 0; t < horizon; ++t) {
      const Eigen::VectorXd u = behaviour(t, x, uniform(rng));
      Eigen::VectorXd eps(simulator.noise_dim);
      for (Eigen::Index j = 0; j < eps.size(); ++j) eps[j] = normal(rng);
      Eigen::VectorXd next = simulator.step(x, u, eps);
      data.push_back({x, u, next});
      x = std::move(next);
    }
  }
  return data;
}

namespace {

// x' predicted by (A, B, c) at one transition.
Eigen::VectorXd Predict(const LinearGaussian<double>& s, const LqrTransition& d) {
  return s.A * d.x + s.B * d.u + s.c;
}

}  // namespace

Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<LqrTransition>& data) {
  const int p = model.num_params(), n = model.state_dim();
  if (data.empty()) throw InputError("MLE: no transitions to fit");
  auto at = [&](const Eigen::VectorXd& theta) {
    LinearGaussian<double> s;
    model.Evaluate(theta.data(), &s);
    return s;
  };
  const LinearGaussian<double> base = at(Eigen::VectorXd::Zero(p));
  std::vector<LinearGaussian<double>> direction;
  for (int i = 0; i < p; ++i) {
    LinearGaussian<double> s = at(Eigen::VectorXd::Unit(p, i));
    s.A -= base.A;
    s.B -= base.B;
    s.c -= base.c;
    direction.push_back(std::move(s));
  }
  // Affinity, at the default θ: (A, B, c)(θ) must equal base + Σ θ_i direction_i.
  const Eigen::VectorXd theta0 = model.default_theta();
  const LinearGaussian<double> check = at(theta0);
  LinearGaussian<double> affine = base;
  for (int i = 0; i < p; ++i) {
    affine.A += theta0[i] * direction[i].A;
    affine.B += theta0[i] * direction[i].B;
    affine.c += theta0[i] * direction[i].c;
  }
  const double scale = 1.0 + check.A.cwiseAbs().maxCoeff() + check.B.cwiseAbs().maxCoeff();
  if ((check.A - affine.A).cwiseAbs().maxCoeff() > 1e-9 * scale ||
      (check.B - affine.B).cwiseAbs().maxCoeff() > 1e-9 * scale ||
      (check.c - affine.c).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + check.c.cwiseAbs().maxCoeff()))
    throw InputError("MLE: FitAffineLeastSquares needs a model class affine in theta (this one is not)");
  const Eigen::Index rows = static_cast<Eigen::Index>(data.size()) * n;
  Eigen::MatrixXd X(rows, p);
  Eigen::VectorXd y(rows);
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Eigen::Index r = static_cast<Eigen::Index>(k) * n;
    y.segment(r, n) = data[k].next - Predict(base, data[k]);
    for (int i = 0; i < p; ++i) X.block(r, i, n, 1) = Predict(direction[i], data[k]);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < p)
    throw InputError(Cat("MLE: the transitions determine only ", qr.rank(), " of the ", p,
                         " parameters (a behaviour policy that varies the controls more is needed)"));
  const Eigen::VectorXd theta = qr.solve(y);
  if (!theta.allFinite()) throw NumericalError("MLE: the least-squares solution is not finite");
  return theta.cwiseMax(model.lower_bounds()).cwiseMin(model.upper_bounds());
}

}  // namespace rdfl
