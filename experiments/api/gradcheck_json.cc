// `rdfl gradcheck --json`'s document from its settings as text, for the CLI and rdfl.gradcheck alike.
#include "core/error.h"
#include "core/parse.h"
#include "experiments/api/settings.h"
#include "experiments/io/version.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

namespace {

// --fd-step: "auto" (Ridders' extrapolation) or a relative step H in (0, 0.1].
double ParseFdStep(const std::string& text) {
  if (text == "auto") return 0.0;
  double h = 0.0;
  try {
    h = ParseDouble(text, "--fd-step");
  } catch (const InputError&) {
    throw InputError(Cat("--fd-step: expected 'auto' or a step in (0, 0.1] (got '", text, "')"));
  }
  if (!(h > 0.0 && h <= 0.1))
    throw InputError(Cat("--fd-step: expected 'auto' or a step in (0, 0.1] (got ", h, ")"));
  return h;
}

}  // namespace

GradientCheckOptions GradcheckSettings::Check() const {
  GradientCheckOptions check;
  check.rtol = ParseDouble(rtol, "--rtol");
  check.atol = ParseDouble(atol, "--atol");
  check.fd_step = ParseFdStep(fd_step);
  check.Validate();
  return check;
}

std::vector<PreferenceTerm> GradcheckSettings::Terms(const DomainDefaults& defaults, int K,
                                                     Preference* w_train_out) const {
  const ObjectiveKind kind = ParseObjectiveKind(objective, "--objective");
  const Preference wt = ParsePreference(w_train.empty() ? defaults.w_train : w_train, K, "--w-train");
  *w_train_out = wt;
  return MakeTerms(
      kind, wt, [&] { return MakeQuadrature(pw.Resolve(defaults, K, &wt), &wt); },
      [&] { return ParseLambda(lambda, "--lambda"); });
}

nlohmann::json GradientCheckJson(const Domain& domain, const std::string& domain_name,
                                 const GradcheckSettings& s, const Eigen::VectorXd& theta,
                                 GradientCheckReport* report, GradientCheckOptions* check_used) {
  Preference wt;
  const auto terms = s.Terms(domain.defaults(), domain.problem().num_bases(), &wt);
  const GradientCheckOptions check = s.Check();
  domain.model().CheckTheta(theta, "--theta");
  *report = CheckGradient(domain, terms, theta, s.solver.Objective("ift"), check);
  if (check_used) *check_used = check;
  nlohmann::json j = ToJson(*report);
  j["domain"] = domain_name;
  j["objective"] = s.objective;
  j["w_train"] = PreferenceJson(wt);
  Stamp(j);
  RequireFinite(j, "gradcheck");  // the text output prints the same numbers
  return j;
}

}  // namespace rdfl::cli
