// experiments/method/zero_gradient_note.h: gradcheck with a zero IFT gradient says what
// that means there (issue 31, class 7: it gave train's "casts to double" hint, which is
// one of two causes, and the one finite differences can rule out). A model whose Jet
// overload drops θ's derivatives is named as such wherever J has a slope; a J that does
// not depend on θ (the zero-gradient fixture, a saturated policy) is named as that, and a
// gradient that is not zero gets no note.
#include "experiments/method/zero_gradient_note.h"

#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "core/preference.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/objective_terms.h"
#include "test/fixtures/forwarding_model.h"
#include "test/test_paths.h"
#include "test/test_util.h"

namespace rdfl {
namespace {

// `inner`'s model with the classic first-plugin mistake: the Jet overload evaluates the
// model at θ's values and writes constants, so ∂P/∂θ = 0 while P_θ itself is right.
class DropsJets final : public test::ForwardingModel {
 public:
  explicit DropsJets(const ModelClass& inner) : ForwardingModel(inner) {}
  void Transitions(const double* t, double* v) const override { inner().Transitions(t, v); }
  void Transitions(const Jet* t, Jet* v) const override {
    std::vector<double> theta(num_params()), values(pattern()->nnz());
    for (int j = 0; j < num_params(); ++j) theta[j] = t[j].a;
    inner().Transitions(theta.data(), values.data());
    for (std::size_t e = 0; e < values.size(); ++e) v[e] = Jet(values[e]);
  }
};

using test::WithModel;

bool Has(const std::vector<std::string>& lines, const std::string& needle) {
  for (const auto& line : lines)
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

const char* const kDropsJets = "the model's Jet overload drops θ's derivative part";
const char* const kFlat = "J does not depend on θ at this point";

TEST_CASE("gradcheck, zero IFT gradient: a model that drops its Jets is named, wherever J has a slope") {
  RegisterBuiltinDomains();
  std::mt19937 rng(7);
  int named = 0, flat = 0;
  for (const auto& [name, option] :
       std::vector<std::pair<std::string, std::string>>{{"toy", "spacing=1"}, {"navigation", "size=4"}}) {
    DomainConfig config;
    config.Set(option);
    const auto domain = DomainRegistry::Global().Create(name, config);
    const DropsJets broken(domain->model());
    const WithModel broken_domain(*domain, broken);
    const Eigen::VectorXd lo = domain->model().lower_bounds(), hi = domain->model().upper_bounds();
    for (int point = 0; point < 4; ++point) {
      // θ uniform in the middle 80% of the box (infinite bounds: default θ ± 1).
      Eigen::VectorXd theta = domain->model().default_theta();
      for (int j = 0; j < theta.size(); ++j) {
        const double a = std::isfinite(lo[j]) ? lo[j] : theta[j] - 1.0;
        const double b = std::isfinite(hi[j]) ? hi[j] : theta[j] + 1.0;
        theta[j] = a + (b - a) * (0.1 + 0.8 * std::uniform_real_distribution<double>(0.0, 1.0)(rng));
      }
      const Preference w = PreferenceFromScalar(std::uniform_real_distribution<double>(0.0, 1.0)(rng));
      const auto terms = DfTerms(w);
      INFO(name, " at theta [", theta.transpose(), "], w ", FormatPreference(w));
      const GradientCheckReport good = CheckGradient(*domain, terms, theta, ObjectiveOptions{});
      const GradientCheckReport r = CheckGradient(broken_domain, terms, theta, ObjectiveOptions{});
      CHECK(r.ift.cwiseAbs().maxCoeff() == 0.0);
      if (good.fd.cwiseAbs().maxCoeff() <= 100.0 * good.gradient_floor) {
        // J is flat here (the toy between its policy switches): both say so, correctly.
        ++flat;
        CHECK(Has(good.warnings, kFlat));
        CHECK(Has(r.warnings, kFlat));
        continue;
      }
      ++named;
      CHECK_FALSE(Has(good.warnings, "the IFT gradient is"));  // a real gradient gets no note
      CHECK_FALSE(Has(r.warnings, kFlat));
      CHECK_FALSE(r.ok);
      CHECK(Has(r.warnings, kDropsJets));
      CHECK_FALSE(Has(r.warnings, "casts to double"));
    }
  }
  MESSAGE(named, " points with a slope, ", flat, " where J is flat");
  CHECK(named >= 4);
}

TEST_CASE("gradcheck, zero IFT gradient: a J that does not depend on θ is named as that, not as a Jet bug") {
  RegisterBuiltinDomains();
  // A saturated policy: the toy at the smallest τ --tau accepts plans greedily to rounding.
  const auto toy = DomainRegistry::Global().Create("toy", DomainConfig{});
  ObjectiveOptions saturated;
  saturated.tau = 1e-3;
  const GradientCheckReport r =
      CheckGradient(*toy, DfTerms(PreferenceFromScalar(1.0)), toy->model().default_theta(), saturated);
  for (const auto& line : r.warnings) MESSAGE(line);
  CHECK(r.ok);
  CHECK(Has(r.warnings, kFlat));
  CHECK(Has(r.warnings, "the soft policy is greedy to rounding (1 − max π < 1e-12) in "));
  CHECK_FALSE(Has(r.warnings, kDropsJets));

  // The plugin fixture whose Jet code casts to double, but whose J does not depend on θ
  // (every action's transitions move alike): train's hint was "casts to double";
  // gradcheck, which has finite differences, says that J is flat.
  const auto cli = test::RunRdfl(std::string("--plugin ") + RDFL_PLUGIN_FIXTURE_bad_models +
                                 " gradcheck --domain zero-gradient");
  INFO(cli.out, cli.err);
  CHECK(cli.status == 0);
  CHECK(cli.out.find(Cat("warning: the IFT gradient is exactly 0 in every component and finite differences "
                         "agree: ",
                         kFlat)) != std::string::npos);
  CHECK(cli.out.find("casts to double") == std::string::npos);
  CHECK(cli.err.find("casts to double") == std::string::npos);
}

TEST_CASE("zero-gradient note: only for a zero gradient, and no Jet verdict when the unrolled Jets move") {
  ZeroGradientEvidence e;
  e.ift = Eigen::Vector2d(0.0, 1e-3);
  e.unrolled = e.ift;
  e.fd = e.ift;
  e.fd_passed = true;
  e.gradient_floor = 1e-10;
  e.tau = 0.5;
  CHECK(ZeroGradientNote(e).empty());   // not zero
  e.ift = Eigen::Vector2d(0.0, 1e-12);  // round-off: below the floor
  CHECK(ZeroGradientNote(e).find("below the round-off floor 1e-10") != std::string::npos);
  CHECK(ZeroGradientNote(e).find(kFlat) != std::string::npos);
  CHECK(ZeroGradientNote(e).find("greedy") == std::string::npos);  // no greedy state
  e.greedy_states = 3;
  e.states = 4;
  CHECK(ZeroGradientNote(e).find("the soft policy is greedy to rounding (1 − max π < 1e-12) in 3 of 4 states "
                                 "at τ = 0.5") != std::string::npos);
  e.ift = Eigen::Vector2d::Zero();
  e.unrolled = Eigen::Vector2d::Zero();
  e.fd = Eigen::Vector2d(0.0, 0.3);
  e.fd_passed = false;
  CHECK(ZeroGradientNote(e).find(kDropsJets) != std::string::npos);
  CHECK(ZeroGradientNote(e).find("max |FD| 0.3") != std::string::npos);
  e.unrolled = Eigen::Vector2d(0.0, 0.3);  // the Jets carry θ: the IFT path's own fault
  CHECK(ZeroGradientNote(e).empty());
}

}  // namespace
}  // namespace rdfl
