// A plugin-style model class with weights shared by every row — a small MLP from features
// of (s, a) to logits over navigation's 5 candidate cells — written once over T (so Jets
// differentiate it) and with a hand-written reverse pass (VectorJacobianProduct): the
// objective takes the VJP route (no Jet pass), the validator accepts the VJP, its gradient
// equals the Jet route's, gradcheck passes, and DF trained by Adam through it improves J.
#include <doctest/doctest.h>

#include <cmath>

#include "core/adam.h"
#include "core/error.h"
#include "core/model_validation.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/navigation/navigation_domain.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/objective.h"

using namespace rdfl;

namespace {

constexpr int kInputs = 6, kOffsets = NavigationGrid::kOffsets;

// P(s' | s, a) = softmax_k(W2 tanh(W1 φ(s, a) + b1) + b2) over the offsets k (north, east,
// south, west, stay; a wall bounces back to s), φ = (x/(N−1), y/(N−1), one-hot a).
// θ = (W1 [H×6], b1 [H], W2 [5×H], b2 [5]), row-major: p = 12 H + 5, every row on every weight.
class CandidateMlp final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  CandidateMlp(int size, int hidden) : grid_(size), hidden_(hidden) {}
  int num_params() const override { return 12 * hidden_ + kOffsets; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(num_params(), -8.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(num_params(), 8.0); }
  Eigen::VectorXd default_theta() const override {  // a fixed pseudo-random start, weights of size ~0.5
    Eigen::VectorXd theta(num_params());
    for (int j = 0; j < theta.size(); ++j) theta[j] = 0.5 * std::sin(1.7 * j + 0.3);
    return theta;
  }
  std::shared_ptr<const SparsityPattern> pattern() const override { return grid_.pattern(); }
  bool has_vector_jacobian_product() const override { return true; }

  // Backpropagation through each row: ∂/∂logits of Σ_k z_k q_k is q_k (z_k − Σ_j q_j z_j).
  void VectorJacobianProduct(const double* theta, const double* z, double* grad) const override {
    const int H = hidden_;
    std::fill(grad, grad + num_params(), 0.0);
    std::vector<double> hid(H), dhid(H);
    double phi[kInputs], q[kOffsets], dlogit[kOffsets];
    for (int row = 0; row < grid_.num_states() * NavigationGrid::kActions; ++row) {
      Features(row, phi);
      Forward(theta, phi, hid.data(), q);
      double mean = 0.0;
      for (int k = 0; k < kOffsets; ++k) mean += q[k] * z[grid_.slot(row, k)];
      for (int k = 0; k < kOffsets; ++k) dlogit[k] = q[k] * (z[grid_.slot(row, k)] - mean);
      const double* W2 = theta + 7 * H;
      double *gW1 = grad, *gb1 = grad + 6 * H, *gW2 = grad + 7 * H, *gb2 = grad + 12 * H;
      for (int h = 0; h < H; ++h) {
        double back = 0.0;
        for (int k = 0; k < kOffsets; ++k) {
          gW2[k * H + h] += dlogit[k] * hid[h];
          back += W2[k * H + h] * dlogit[k];
        }
        dhid[h] = back * (1.0 - hid[h] * hid[h]);
        for (int i = 0; i < kInputs; ++i) gW1[h * kInputs + i] += dhid[h] * phi[i];
        gb1[h] += dhid[h];
      }
      for (int k = 0; k < kOffsets; ++k) gb2[k] += dlogit[k];
    }
  }

 private:
  void Features(int row, double* phi) const {
    const int N = grid_.size(), s = row / NavigationGrid::kActions, a = row % NavigationGrid::kActions;
    phi[0] = (s % N) / double(N - 1);
    phi[1] = (s / N) / double(N - 1);
    for (int i = 0; i < 4; ++i) phi[2 + i] = i == a ? 1.0 : 0.0;
  }
  // hidden activations and the softmax of the logits, over T.
  template <class T>
  void Forward(const T* theta, const double* phi, T* hid, T* q) const {
    using std::exp;
    using std::tanh;
    const int H = hidden_;
    const T *W1 = theta, *b1 = theta + 6 * H, *W2 = theta + 7 * H, *b2 = theta + 12 * H;
    for (int h = 0; h < H; ++h) {
      T pre = b1[h];
      for (int i = 0; i < kInputs; ++i) pre += W1[h * kInputs + i] * phi[i];
      hid[h] = tanh(pre);
    }
    T logit[kOffsets];
    double shift = -1e300;
    for (int k = 0; k < kOffsets; ++k) {
      logit[k] = b2[k];
      for (int h = 0; h < H; ++h) logit[k] += W2[k * H + h] * hid[h];
      shift = std::max(shift, ValueOf(logit[k]));
    }
    T sum(0.0);
    for (int k = 0; k < kOffsets; ++k) sum += (q[k] = exp(logit[k] - shift));
    for (int k = 0; k < kOffsets; ++k) q[k] /= sum;
  }

  NavigationGrid grid_;
  int hidden_;
};

template <class T>
void CandidateMlp::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  std::vector<T> hid(hidden_);
  T q[kOffsets];
  double phi[kInputs];
  out.Clear();
  for (int row = 0; row < out.rows(); ++row) {
    Features(row, phi);
    Forward(theta, phi, hid.data(), q);
    for (int k = 0; k < kOffsets; ++k) out.Entry(grid_.slot(row, k)) += q[k];
  }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(CandidateMlp)

std::unique_ptr<Domain> Navigation(int size) {
  DomainConfig config;
  config.Set("size", std::to_string(size));
  return DomainRegistry::Global().Create("navigation", config);
}

// navigation with the MLP as its model class.
class MlpNavigation final : public Domain {
 public:
  MlpNavigation(int size, int hidden) : base_(Navigation(size)), model_(size, hidden) {}
  const Problem& problem() const override { return base_->problem(); }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return base_->true_transitions(); }
  DomainDefaults defaults() const override { return base_->defaults(); }
  Eigen::VectorXd FitMle(std::uint64_t) const override { return model_.default_theta(); }

 private:
  std::unique_ptr<Domain> base_;
  CandidateMlp model_;
};

}  // namespace

TEST_CASE("a shared-weights MLP model class by VJP: validated, equal to its Jets, trained by DF") {
  RegisterBuiltinDomains();
  const MlpNavigation nav(4, 4);  // 64 rows, p = 53
  ValidateDomainModel(nav, "mlp-navigation");
  const Preference w = ParsePreference(nav.defaults().w_train, 2, "w");
  ObjectiveOptions jets_options;
  jets_options.model_vjp = false;
  DecisionObjective by_vjp(nav, DfTerms(w), ObjectiveOptions{}), by_jets(nav, DfTerms(w), jets_options);
  for (int seed = 0; seed < 4; ++seed) {
    const Eigen::VectorXd theta = SeededStart(nav.model(), seed);
    const ObjectiveValue a = by_vjp.Evaluate(theta, true), b = by_jets.Evaluate(theta, true);
    CHECK(a.health.jet_passes == 0);
    CHECK(b.health.jet_passes == 7);  // ⌈53 / 8⌉
    CHECK((a.gradient - b.gradient).cwiseAbs().maxCoeff() <= 1e-10 * b.gradient.cwiseAbs().maxCoeff());
  }
  const GradientCheckReport r =
      CheckGradient(nav, DfTerms(w), nav.model().default_theta(), ObjectiveOptions{});
  for (const auto& line : r.log) MESSAGE(line);
  CHECK(r.ok);
  CHECK(r.vjp_route);
  // DF by projected Adam through the VJP route.
  AdamOptions adam;
  adam.iterations = 40;
  adam.learning_rate = 0.05;
  const AdamResult fit = MaximizeAdam(
      [&](const Eigen::VectorXd& theta) {
        const ObjectiveValue v = by_vjp.Evaluate(theta, true);
        return ValueAndGradient{v.value, v.gradient};
      },
      nav.model().default_theta(), nav.model().lower_bounds(), nav.model().upper_bounds(), adam, "MLP DF");
  MESSAGE("MLP DF: J from ", fit.start_value, " to ", fit.value);
  CHECK(fit.value > fit.start_value + 1e-3 * std::abs(fit.start_value));
}
