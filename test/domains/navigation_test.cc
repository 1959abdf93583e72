#include <doctest/doctest.h>

#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/navigation/navigation_domain.h"
#include "test/test_util.h"

using namespace rdfl;

TEST_CASE("navigation: the size flag sets 4·N² state-action pairs and a 5-point pattern") {
  RegisterBuiltinDomains();
  for (int N : {2, 5, 16}) {
    DomainConfig config;
    config.Set("size", std::to_string(N));
    auto d = DomainRegistry::Global().Create("navigation", config);
    CHECK(d->problem().num_rows() == 4 * N * N);
    const SparsityPattern& pat = *d->model().pattern();
    for (int i = 0; i < pat.rows; ++i) CHECK(pat.row_ptr[i + 1] - pat.row_ptr[i] <= 5);
    // Rows of P_θ and P* are distributions (no termination; γ < 1 discounts).
    const TransitionsD P = d->model().Evaluate(d->model().default_theta());
    for (const TransitionsD* T : {&P, &d->true_transitions()})
      for (int i = 0; i < pat.rows; ++i) {
        double sum = 0.0;
        for (int e = T->pattern->row_ptr[i]; e < T->pattern->row_ptr[i + 1]; ++e) sum += T->values[e];
        CHECK(sum == doctest::Approx(1.0).epsilon(1e-12));
      }
  }
  DomainConfig bad;
  bad.Set("size", "1");
  CHECK(test::MessageOf<InputError>([&] {
          DomainRegistry::Global().Create("navigation", bad);
        }).find("size") != std::string::npos);
}

TEST_CASE("navigation: the 4-parameter model cannot represent the spatially varying drift") {
  RegisterBuiltinDomains();
  DomainConfig config;
  config.Set("size", "8");
  auto d = DomainRegistry::Global().Create("navigation", config);
  const Eigen::VectorXd theta = d->FitMle(0);
  const TransitionsD P = d->model().Evaluate(theta);
  double worst = 0.0;
  for (std::size_t e = 0; e < P.values.size(); ++e)
    worst = std::max(worst, std::abs(P.values[e] - d->true_transitions().values[e]));
  CHECK(worst > 0.05);
  CHECK(theta[0] > 1.0);  // the intended move stays the likeliest outcome at the MLE
}
