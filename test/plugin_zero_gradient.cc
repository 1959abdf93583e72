// A test plugin with the classic first-plugin mistake: its Jet overload computes in
// double (θ's value only), so every θ-gradient is exactly 0 while every value is right.
// The model validator cannot see it (values agree); training must say it learned nothing
// (test/cli_conventions_test.cc: "improved": false and one warning line).
#include <memory>

#include "core/domain.h"
#include "core/plugin_api.h"

namespace {

using namespace rdfl;

// Two states, two actions, dense rows; P_θ(s' | s, a) = 0.4 ± 0.1 θ.
class CastsToDoubleModel final : public ModelClass {
 public:
  CastsToDoubleModel()
      : pattern_(std::make_shared<SparsityPattern>(SparsityPattern::FromRows(2, {{0, 1}, {0, 1}, {0, 1}, {0, 1}}))) {}
  int num_params() const override { return 1; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(1, 0.2); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  void Transitions(const double* theta, double* values) const override {
    for (int e = 0; e < 8; ++e) values[e] = 0.4 + (e % 2 ? 0.1 : -0.1) * theta[0];
  }
  void Transitions(const Jet* theta, Jet* values) const override {
    double plain[8];
    const double t = theta[0].a;  // the mistake: the derivative part of θ is dropped
    Transitions(&t, plain);
    for (int e = 0; e < 8; ++e) values[e] = Jet(plain[e]);
  }

 private:
  std::shared_ptr<const SparsityPattern> pattern_;
};

class CastsToDoubleDomain final : public Domain {
 public:
  CastsToDoubleDomain() {
    problem_.num_states = 2;
    problem_.num_actions = 2;
    problem_.gamma = 0.9;
    problem_.tau = 0.5;
    problem_.basis_names = {"r1", "r0"};
    problem_.rewards = Eigen::MatrixXd::Identity(4, 2);
    problem_.start = Eigen::Vector2d(0.5, 0.5);
    true_ = TransitionsFromTriplets(4, 2, {{0, 0, 0.5}, {0, 1, 0.4}, {1, 0, 0.3}, {1, 1, 0.6},
                                           {2, 0, 0.4}, {2, 1, 0.4}, {3, 0, 0.2}, {3, 1, 0.7}});
  }
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return true_; }
  Eigen::VectorXd FitMle(std::uint64_t) const override { return Eigen::VectorXd::Constant(1, 0.0); }

 private:
  CastsToDoubleModel model_;
  Problem problem_;
  TransitionsD true_;
};

void Register(PluginRegistrar& registrar) {
  registrar.AddDomain("zero-gradient", "test fixture: Jet code that casts to double",
                      [](const DomainConfig&) { return std::make_unique<CastsToDoubleDomain>(); });
}

}  // namespace

RDFL_PLUGIN("zero-gradient-fixture", Register)
