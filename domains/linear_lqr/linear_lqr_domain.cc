#include "domains/linear_lqr/linear_lqr_domain.h"

#include "domains/common/lqr_mle.h"
#include "solvers/monte_carlo_return.h"

namespace rdfl {

namespace {

LinearGaussian<double> Base() {
  LinearGaussian<double> s;
  s.A = (Eigen::MatrixXd(2, 2) << 1.0, 0.1, 0.0, 1.0).finished();
  s.B = (Eigen::MatrixXd(2, 1) << 0.0, 0.1).finished();
  s.c = Eigen::VectorXd::Zero(2);
  s.Sigma = 1e-4 * Eigen::MatrixXd::Identity(2, 2);
  return s;
}

AffineDirection Entry(int i, int j, bool control) {
  AffineDirection d{Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1), Eigen::VectorXd::Zero(2)};
  (control ? d.B : d.A)(i, j) = 1.0;
  return d;
}

}  // namespace

LinearLqrDomain::LinearLqrDomain(std::uint64_t seed) {
  model_ = std::make_unique<AffineLinearGaussianModel>(
      Base(), std::vector<AffineDirection>{Entry(1, 0, false), Entry(1, 1, false), Entry(1, 0, true)},
      Eigen::Vector3d(-0.05, -0.05, 0.0), 0.5);
  QuadraticReward position{Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3), 0.0};
  QuadraticReward velocity = position;
  position.H(0, 0) = 1.0;
  velocity.H(1, 1) = 1.0;
  position.H(2, 2) = velocity.H(2, 2) = 0.1;
  setting_.bases = {position, velocity};
  setting_.basis_names = {"position", "velocity"};
  setting_.initial.mean = Eigen::Vector2d(1.0, 0.0 + 0.1 * static_cast<double>(seed % 3));
  setting_.initial.covariance = 0.01 * Eigen::MatrixXd::Identity(2, 2);
  setting_.horizon = 20;
  setting_.gamma = 0.95;
  setting_.tau = 0.1;
  LinearGaussian<double> truth;
  model_->Evaluate(Eigen::Vector3d(-0.2, -0.1, 0.05).eval().data(), &truth);
  setting_.truth.linear = truth;
  defaults_.w_train = "0.5";
  defaults_.pw = "uniform:0:1";
  defaults_.pw_points = 5;
  defaults_.iterations = 30;
  defaults_.restarts = 2;
}

Eigen::VectorXd LinearLqrDomain::FitMle(std::uint64_t seed) const {
  const auto behaviour = [](int, const Eigen::VectorXd& x, double uniform) {
    return Eigen::VectorXd::Constant(1, 2.0 * uniform - 1.0 - x[0]);
  };
  return FitAffineLeastSquares(*model_, SampleTransitions(LinearGaussianSimulator(*setting_.truth.linear),
                                                          setting_.initial, behaviour, 20, 20, seed));
}

}  // namespace rdfl
