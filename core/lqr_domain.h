#pragma once
// A domain of the soft-LQR planner family: the counterpart of core/domain.h for a
// linear-Gaussian model class. It is registered in the same registry as the tabular
// domains (DomainRegistry::RegisterLqr) and reaches every method through the same code
// (experiments/method/decision_domain.h chooses the planner family, once, by what was created).
//
// What a domain author provides (domains/cancer_lqr/ is the template, ≈ 60 lines):
//   - a LinearGaussianModelClass θ ↦ (A_θ, B_θ, c_θ, Σ_θ)   (core/linear_gaussian_model.h)
//   - an LqrSetting: the reward bases r_k(x, u) (quadratic), the initial state, the
//     horizon, γ, τ, and the truth: a linear-Gaussian system (exact returns) or a
//     Simulator (Monte Carlo returns over common random numbers, core/simulator.h)
//   - FitMle(seed): least squares on transitions sampled in the truth
//     (domains/common/lqr_mle.h does the sampling and the fit)
//   - optionally DomainDefaults (w_train, P(w), λ, Adam).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domain_defaults.h"
#include "core/linear_gaussian.h"
#include "core/linear_gaussian_model.h"
#include "core/simulator.h"

namespace rdfl {

// Which planner a domain's model class is planned with.
enum class DomainFamily { kTabular, kLqr };
std::string ToString(DomainFamily family);  // "tabular" | "lqr"

// The true system of an LQR domain: exactly one of `linear` and `simulator` is set.
struct LqrTruth {
  std::optional<LinearGaussian<double>> linear;  // exact return by moment propagation
  std::optional<Simulator> simulator;            // Monte Carlo return, common random numbers
  // Monte Carlo only: rollouts of the training objective and of reported returns, each
  // on its own fixed draw (so a reported return is not the sample training fitted).
  int train_rollouts = 64;
  int eval_rollouts = 256;
  std::uint64_t crn_seed = 0;
};

// Everything of an LQR decision problem but θ and the preference.
struct LqrSetting {
  std::vector<QuadraticReward> bases;  // r_k; R_w = Σ_k w_k r_k
  std::vector<std::string> basis_names;
  InitialState initial;
  int horizon = 30;    // > 0: finite horizon; 0: discounted infinite horizon (γ < 1)
  double gamma = 1.0;  // discount
  double tau = 0.1;    // temperature of the soft policy (the default of --tau)
  LqrTruth truth;
};

// Not copyable or movable (as Domain): its model may refer into the domain.
class LqrDomain {
 public:
  LqrDomain() = default;
  LqrDomain(const LqrDomain&) = delete;
  LqrDomain& operator=(const LqrDomain&) = delete;
  LqrDomain(LqrDomain&&) = delete;
  LqrDomain& operator=(LqrDomain&&) = delete;
  virtual ~LqrDomain() = default;

  virtual const LinearGaussianModelClass& model() const = 0;
  virtual const LqrSetting& setting() const = 0;
  virtual DomainDefaults defaults() const { return DefaultsValidFor({}, num_bases()); }
  // θ_MLE by least squares on transitions sampled in the truth (paper Eq 2).
  virtual Eigen::VectorXd FitMle(std::uint64_t seed) const = 0;

  int num_bases() const { return static_cast<int>(setting().bases.size()); }
};

// The state nearly every LQR domain holds: fill the members in the constructor, write FitMle.
template <class Model>
class BasicLqrDomain : public LqrDomain {
 public:
  const LinearGaussianModelClass& model() const override { return *model_; }
  const LqrSetting& setting() const override { return setting_; }
  DomainDefaults defaults() const override { return DefaultsValidFor(defaults_, num_bases()); }

 protected:
  std::unique_ptr<Model> model_;
  LqrSetting setting_;
  DomainDefaults defaults_;
};

// Checks the setting's shapes against the model's (n, m), the truth (exactly one kind,
// matching dimensions, rollouts ≥ 2), the horizon/γ/τ and that the default θ is in the
// box. InputError naming the domain and the field.
void ValidateLqrDomain(const LqrDomain& domain, const std::string& name);

}  // namespace rdfl
