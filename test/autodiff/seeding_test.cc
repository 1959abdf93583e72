#include <doctest/doctest.h>

#include "autodiff/implicit_gradient.h"
#include "autodiff/seeding.h"
#include "core/registry.h"
#include "domains/builtin.h"

using namespace rdfl;

namespace {

// The same model with its row dependence hidden, which forces dense seeding.
class DenseView final : public ModelClass {
 public:
  explicit DenseView(const ModelClass& inner) : inner_(inner) {}
  int num_params() const override { return inner_.num_params(); }
  Eigen::VectorXd lower_bounds() const override { return inner_.lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_.upper_bounds(); }
  Eigen::VectorXd default_theta() const override { return inner_.default_theta(); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return inner_.pattern(); }
  void Transitions(const double* t, double* v) const override { inner_.Transitions(t, v); }
  void Transitions(const Jet* t, Jet* v) const override { inner_.Transitions(t, v); }

 private:
  const ModelClass& inner_;
};

}  // namespace

TEST_CASE("row-local seeding: a valid colouring with fewer passes, and the same gradient as dense seeding") {
  RegisterBuiltinDomains();
  auto d = DomainRegistry::Global().Create("slippery-ring");
  const ModelClass& model = d->model();
  REQUIRE(model.row_dependence() != nullptr);
  const SeedPlan local(model);
  const DenseView dense_model(model);
  const SeedPlan dense(dense_model);
  CHECK(local.row_local());
  CHECK(local.num_passes() == 1);  // 6 parameters per row fit one stride-8 pass
  CHECK(dense.num_passes() == (model.num_params() + kJetStride - 1) / kJetStride);
  // No two parameters of one row share a (pass, slot).
  const RowDependence& deps = *model.row_dependence();
  for (int i = 0; i + 1 < static_cast<int>(deps.row_ptr.size()); ++i)
    for (int a = deps.row_ptr[i]; a < deps.row_ptr[i + 1]; ++a)
      for (int b = a + 1; b < deps.row_ptr[i + 1]; ++b) {
        const int p = deps.param[a], q = deps.param[b];
        CHECK_FALSE((local.pass_of(p) == local.pass_of(q) && local.slot_of(p) == local.slot_of(q)));
      }
  const Eigen::VectorXd theta = model.default_theta();
  std::vector<double> z(model.pattern()->nnz());
  for (std::size_t e = 0; e < z.size(); ++e) z[e] = std::sin(1.0 + static_cast<double>(e));
  const Eigen::VectorXd g_local = ContractTransitionDerivative(model, local, theta, z);
  const Eigen::VectorXd g_dense = ContractTransitionDerivative(dense_model, dense, theta, z);
  CHECK((g_local - g_dense).cwiseAbs().maxCoeff() <= 1e-14 * std::max(1.0, g_dense.cwiseAbs().maxCoeff()));
  const Eigen::VectorXd V = Eigen::VectorXd::LinSpaced(model.pattern()->cols, 0.5, 2.0);
  const Eigen::MatrixXd B_local = BellmanParameterJacobian(model, local, theta, V, 0.9);
  const Eigen::MatrixXd B_dense = BellmanParameterJacobian(dense_model, dense, theta, V, 0.9);
  CHECK((B_local - B_dense).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK(B_dense.cwiseAbs().maxCoeff() > 1e-3);  // non-trivial
}
