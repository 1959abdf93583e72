// A test plugin with one LQR domain (test/plugin_lqr_test.cc): a scalar linear truth x' =
// 0.9x + u + ε planned with the model x' = θx + u, whose MLE throws (to check that what a
// plugin's LQR domain throws is attributed to it).
#include <stdexcept>

#include "core/affine_linear_gaussian_model.h"
#include "core/lqr_domain.h"
#include "core/plugin_api.h"

namespace {

class ScalarLqrDomain final : public rdfl::BasicLqrDomain<rdfl::AffineLinearGaussianModel> {
 public:
  ScalarLqrDomain() {
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(1, 1), one = Eigen::MatrixXd::Ones(1, 1);
    model_ = std::make_unique<rdfl::AffineLinearGaussianModel>(
        rdfl::LinearGaussian<double>{zero, one, Eigen::VectorXd::Zero(1), 0.01 * one},
        std::vector<rdfl::AffineDirection>{{one, zero, Eigen::VectorXd::Zero(1)}},
        Eigen::VectorXd::Constant(1, 0.5), 2.0);
    rdfl::QuadraticReward state{Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), 0.0};
    rdfl::QuadraticReward effort{Eigen::Matrix2d::Zero(), Eigen::Vector2d::Zero(), 0.0};
    state.H(1, 1) = 0.1;
    effort.H(1, 1) = 1.0;
    setting_.bases = {state, effort};
    setting_.initial = {Eigen::VectorXd::Ones(1), 0.01 * one};
    setting_.horizon = 10;
    setting_.truth.linear =
        rdfl::LinearGaussian<double>{0.9 * one, one, Eigen::VectorXd::Zero(1), 0.01 * one};
  }
  Eigen::VectorXd FitMle(std::uint64_t) const override { throw std::runtime_error("no data in the fixture"); }
};

void Register(rdfl::PluginRegistrar& registrar) {
  registrar.AddLqrDomain("fixture-lqr", "scalar LQR test plugin",
                         [](const rdfl::DomainConfig&) { return std::make_unique<ScalarLqrDomain>(); });
}

}  // namespace

RDFL_PLUGIN("fixture-lqr", Register)
