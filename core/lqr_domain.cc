#include "core/lqr_domain.h"

#include <cmath>

#include "core/enum_names.h"
#include "core/error.h"

namespace rdfl {

namespace {
constexpr EnumName<DomainFamily> kDomainFamilyNames[] = {{DomainFamily::kTabular, "tabular"},
                                                         {DomainFamily::kLqr, "lqr"}};
}  // namespace

std::string ToString(DomainFamily family) { return EnumToString(family, kDomainFamilyNames); }

void ValidateLqrDomain(const LqrDomain& domain, const std::string& name) {
  const std::string what = Cat("domain '", name, "'");
  const LinearGaussianModelClass& model = domain.model();
  const LqrSetting& s = domain.setting();
  const int n = model.state_dim(), m = model.control_dim();
  if (n < 1 || m < 1 || model.num_params() < 1)
    throw InputError(Cat(what, ": the model needs >= 1 state, control and parameter"));
  if (s.bases.empty()) throw InputError(Cat(what, ": setting.bases: at least one reward basis is needed"));
  for (std::size_t k = 0; k < s.bases.size(); ++k) s.bases[k].Validate(n, m, Cat(what, ": bases[", k, "]"));
  if (!s.basis_names.empty() && s.basis_names.size() != s.bases.size())
    throw InputError(Cat(what, ": setting.basis_names must name every basis (or none)"));
  s.initial.Validate(n, Cat(what, ": setting.initial"));
  if (s.horizon < 0 || s.horizon > 100000)
    throw InputError(Cat(what, ": setting.horizon must be in [0, 100000] (got ", s.horizon, ")"));
  if (!(s.gamma > 0.0 && s.gamma <= 1.0) || (s.horizon == 0 && !(s.gamma < 1.0)))
    throw InputError(Cat(what, ": setting.gamma must be in (0, 1], and < 1 for an infinite horizon"));
  if (!(s.tau >= 0.0 && std::isfinite(s.tau))) throw InputError(Cat(what, ": setting.tau must be >= 0"));
  const LqrTruth& t = s.truth;
  if (t.linear.has_value() == t.simulator.has_value())
    throw InputError(Cat(what, ": setting.truth must have exactly one of linear and simulator"));
  if (t.linear) {
    ValidateLinearGaussian(*t.linear, Cat(what, ": setting.truth.linear"));
    if (t.linear->state_dim() != n || t.linear->control_dim() != m)
      throw InputError(Cat(what, ": setting.truth.linear must have ", n, " states and ", m, " controls"));
  } else {
    const Simulator& sim = *t.simulator;
    if (sim.state_dim != n || sim.control_dim != m || sim.noise_dim < 0 || !sim.step || !sim.step_jet)
      throw InputError(Cat(what, ": setting.truth.simulator must have ", n, " states, ", m,
                           " controls and both step functions"));
    if (s.horizon == 0) throw InputError(Cat(what, ": a simulator truth needs a finite setting.horizon"));
    if (t.train_rollouts < 2 || t.eval_rollouts < 2)
      throw InputError(Cat(what, ": setting.truth.train_rollouts and eval_rollouts must be >= 2"));
  }
  model.CheckTheta(model.default_theta(), Cat(what, ": default theta"));
  model.Evaluate(model.default_theta(), Cat(what, ": model at the default theta"));
}

}  // namespace rdfl
