// The VJP route of the IFT gradient (ModelClass::VectorJacobianProduct, autodiff/model_vjp.h)
// and ∂J/∂P as an output (ObjectiveValue::transition_gradient, core/transition_values.h),
// on every registered tabular domain (Crocoddyl's every-model pattern):
//  - a model class given a VJP computed apart from the objective (Jet passes of one
//    parameter block at a time, no row-local colouring) has its IFT
//    gradient equal the Jet route's to 1e-10 (max norm) at many random θ, DF and RDF,
//    with no Jet pass in the objective;
//  - the objective over transition values at P_θ gives J and ∂J/∂P equal to the model's
//    objective's, and (∂J/∂P)ᵀ ∂P/∂θ is its θ-gradient;
//  - a wrong VJP is refused by the validator, and the gradient checker compares the routes.
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.h"
#include "core/model_validation.h"
#include "core/registry.h"
#include "core/transition_values.h"
#include "domains/builtin.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/objective.h"
#include "test/fixtures/domain_preferences.h"
#include "test/fixtures/forwarding_model.h"

using namespace rdfl;

namespace {

// zᵀ ∂P_θ/∂θ by Jet passes of one block of kJetStride parameters at a time (dense
// seeding: independent of the objective's SeedPlan and its row-local colouring).
Eigen::VectorXd DenseVjp(const ModelClass& model, const Eigen::VectorXd& theta, const double* z) {
  const int p = model.num_params(), nnz = model.pattern()->nnz();
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(p);
  std::vector<Jet> th(p), values(nnz);
  for (int begin = 0; begin < p; begin += kJetStride) {
    for (int j = 0; j < p; ++j) {
      th[j] = Jet(theta[j]);
      if (j >= begin && j < begin + kJetStride) th[j].v[j - begin] = 1.0;
    }
    model.Transitions(th.data(), values.data());
    for (int e = 0; e < nnz; ++e)
      for (int j = begin; j < std::min(p, begin + kJetStride); ++j) grad[j] += z[e] * values[e].v[j - begin];
  }
  return grad;
}

// A registered domain's model class with a VJP: zᵀ (dense Jacobian), optionally wrong by
// a relative `fault` (to prove that the checks catch it).
class VjpModel final : public test::ForwardingModel {
 public:
  VjpModel(const ModelClass& inner, double fault = 0.0) : ForwardingModel(inner), fault_(fault) {}
  bool has_vector_jacobian_product() const override { return true; }
  void VectorJacobianProduct(const double* theta, const double* z, double* grad) const override {
    const Eigen::VectorXd g = DenseVjp(inner(), Eigen::Map<const Eigen::VectorXd>(theta, num_params()), z);
    for (int j = 0; j < num_params(); ++j) grad[j] = g[j] * (1.0 + fault_);
    ++calls;
  }
  mutable int calls = 0;

 private:
  double fault_;
};

// `base` with its model given the VJP above (the model is declared first: the domain refers to it).
class VjpDomain final {
 public:
  explicit VjpDomain(const Domain& base, double fault = 0.0)
      : model_(base.model(), fault), domain_(base, model_) {}
  VjpDomain(const VjpDomain&) = delete;
  const VjpModel& model() const { return model_; }
  operator const Domain&() const { return domain_; }

 private:
  VjpModel model_;
  test::WithModel domain_;
};

double MaxRelative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double size = b.cwiseAbs().maxCoeff();
  return size > 0.0 ? (a - b).cwiseAbs().maxCoeff() / size : (a - b).cwiseAbs().maxCoeff();
}

// The default θ and seeded random θ in the model's box (SeededStart's jitter).
std::vector<Eigen::VectorXd> Thetas(const ModelClass& model, int random) {
  std::vector<Eigen::VectorXd> out{model.default_theta()};
  for (int s = 1; s <= random; ++s) out.push_back(SeededStart(model, 1000 + s));
  return out;
}

}  // namespace

TEST_CASE("every registered tabular domain: the VJP route's gradient equals the Jet route's to 1e-10") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    auto base = DomainRegistry::Global().Create(info.name);
    const VjpDomain vjp(*base);
    ValidateDomainModel(vjp, info.name);  // the validator's VJP check passes a correct one
    const Preference w = ParsePreference(base->defaults().w_train, base->problem().num_bases(), "w");
    for (const auto& terms : {DfTerms(w), test::DefaultRdfTerms(*base, 3)}) {
      DecisionObjective by_jets(*base, terms, ObjectiveOptions{}), by_vjp(vjp, terms, ObjectiveOptions{});
      // Five random θ besides the default; one for mountain-car's 5859 logits (its VJP
      // here is 733 dense Jet passes).
      for (const Eigen::VectorXd& theta : Thetas(base->model(), base->model().num_params() > 1000 ? 1 : 5)) {
        INFO("domain ", info.name, ", ", terms.size(), " terms, theta ", theta.transpose());
        const ObjectiveValue a = by_jets.Evaluate(theta, true);
        const int calls = vjp.model().calls;
        const ObjectiveValue b = by_vjp.Evaluate(theta, true);
        CHECK(vjp.model().calls == calls + 1);
        CHECK(b.health.jet_passes == 0);
        CHECK(a.health.jet_passes > 0);
        CHECK(a.value == b.value);
        CHECK(a.transition_gradient == b.transition_gradient);  // the same z, whatever the route
        CHECK(a.gradient.cwiseAbs().maxCoeff() > 0.0);
        CHECK(MaxRelative(b.gradient, a.gradient) <= 1e-10);
      }
    }
  }
}

TEST_CASE("every registered tabular domain: the objective over transition values gives J and dJ/dP") {
  RegisterBuiltinDomains();
  for (const auto& info : DomainRegistry::Global().List(DomainFamily::kTabular)) {
    auto base = DomainRegistry::Global().Create(info.name);
    const TransitionValuesDomain values(*base);
    const Preference w = ParsePreference(base->defaults().w_train, base->problem().num_bases(), "w");
    for (const auto& terms : {DfTerms(w), test::DefaultRdfTerms(*base, 3)}) {
      DecisionObjective of_theta(*base, terms, ObjectiveOptions{}), of_P(values, terms, ObjectiveOptions{});
      for (const Eigen::VectorXd& theta : Thetas(base->model(), base->model().num_params() > 1000 ? 0 : 2)) {
        INFO("domain ", info.name, ", ", terms.size(), " terms");
        const ObjectiveValue a = of_theta.Evaluate(theta, true);
        const TransitionsD P = base->model().Evaluate(theta);
        const Eigen::VectorXd p_values = Eigen::Map<const Eigen::VectorXd>(P.values.data(), P.values.size());
        const ObjectiveValue b = of_P.Evaluate(p_values, true);
        CHECK(b.health.jet_passes == 0);
        CHECK(std::abs(a.value - b.value) <= 1e-12 * std::max(1.0, std::abs(a.value)));
        const Eigen::VectorXd za =
            Eigen::Map<const Eigen::VectorXd>(a.transition_gradient.data(), P.values.size());
        CHECK(MaxRelative(b.gradient, za) <= 1e-9);  // two solves of one P (warm starts differ)
        // (∂J/∂P)ᵀ ∂P/∂θ is the θ-gradient.
        CHECK(MaxRelative(DenseVjp(base->model(), theta, za.data()), a.gradient) <= 1e-10);
      }
    }
  }
}

TEST_CASE("a wrong vector-Jacobian product is refused by the validator") {
  RegisterBuiltinDomains();
  for (const char* name : {"toy", "navigation", "slippery-ring"}) {
    INFO(name);
    auto base = DomainRegistry::Global().Create(name);
    for (double fault : {1e-2, -2.0}) {  // 1% off; the sign flipped
      const VjpDomain wrong(*base, fault);
      CHECK_THROWS_WITH_AS(ValidateDomainModel(wrong, name),
                           doctest::Contains("vector-Jacobian product disagrees with central differences"),
                           InputError);
    }
  }
}

TEST_CASE("gradcheck compares the VJP route with the Jet route and fails a wrong VJP") {
  RegisterBuiltinDomains();
  auto toy = DomainRegistry::Global().Create("toy");
  const Preference w = ParsePreference(toy->defaults().w_train, toy->problem().num_bases(), "w");
  const Eigen::VectorXd theta = toy->model().default_theta();
  const GradientCheckReport good = CheckGradient(VjpDomain(*toy), DfTerms(w), theta, ObjectiveOptions{});
  for (const auto& line : good.log) MESSAGE(line);
  CHECK(good.ok);
  CHECK(good.vjp_route);
  CHECK(good.rel_error_vjp_jets <= 1e-10);
  const GradientCheckReport plain = CheckGradient(*toy, DfTerms(w), theta, ObjectiveOptions{});
  CHECK_FALSE(plain.vjp_route);
  const GradientCheckReport bad = CheckGradient(VjpDomain(*toy, 1e-6), DfTerms(w), theta, ObjectiveOptions{});
  CHECK_FALSE(bad.ok);
  CHECK(bad.rel_error_vjp_jets > 1e-10);
  bool named = false;
  for (const auto& line : bad.log)
    named |= line.find("vector-Jacobian product vs by Jet passes") != std::string::npos;
  CHECK(named);
}
