// The linear-point example registered as an LQR domain plugin (docs/writing-a-domain.md,
// "An LQR domain"): the LqrSetting from linear_point.h's problem, θ_MLE by least squares
// on transitions sampled in the truth, and the registration. Only installed headers.
//   rdfl train --plugin ./librdfl_linear_point.so --domain linear-point --method rdf
#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "core/lqr_domain.h"
#include "core/plugin_api.h"
#include "linear_point.h"

namespace linear_point {

class LinearPointDomain final : public BasicLqrDomain<LinearPointModel> {
 public:
  LinearPointDomain() {
    const LinearPointProblem problem = MakeLinearPointProblem();
    model_ = std::make_unique<LinearPointModel>();
    setting_.bases = problem.bases;
    setting_.basis_names = {"reach 1", "stay still"};
    setting_.initial = problem.initial;
    setting_.horizon = problem.horizon;
    setting_.gamma = problem.gamma;
    setting_.tau = problem.tau;
    setting_.truth.linear = problem.truth;  // linear: exact returns, adjoint gradients, True
    defaults_.w_train = "0.8";
    defaults_.pw = "uniform:0.5:1";
  }

  // The model's velocity row is (v' − v)/Δt = gain·u − drag·v: regress it on (−v, u) over
  // transitions of the truth under random forces (the wind, which the model lacks, and the
  // noise go into the residual).
  Eigen::VectorXd FitMle(std::uint64_t seed) const override {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const LinearGaussian<double>& truth = *setting_.truth.linear;
    Eigen::Matrix2d normal_matrix = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    for (int episode = 0; episode < 20; ++episode) {
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      for (int t = 0; t < kHorizon; ++t) {
        const double u = normal(rng);
        const Eigen::Vector2d next = truth.A * x + truth.B * u + truth.c +
                                     Eigen::Vector2d(0.0, std::sqrt(truth.Sigma(1, 1)) * normal(rng));
        const Eigen::Vector2d features(-x[1], u);
        normal_matrix += features * features.transpose();
        rhs += features * (next[1] - x[1]) / kDt;
        x = next;
      }
    }
    const Eigen::Vector2d theta = normal_matrix.ldlt().solve(rhs);
    return theta.cwiseMax(model_->lower_bounds()).cwiseMin(model_->upper_bounds());
  }
};

void Register(PluginRegistrar& registrar) {
  registrar.AddLqrDomain("linear-point", "a cart with drag and gain against a truth with wind (soft LQR)",
                         [](const DomainConfig&) { return std::make_unique<LinearPointDomain>(); });
}

}  // namespace linear_point

RDFL_PLUGIN("linear-point", linear_point::Register)
