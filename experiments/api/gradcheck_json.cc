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

nlohmann::json GradientCheckJson(const Domain& domain, const std::string& domain_name,
                                 const GradcheckSettings& s, const Eigen::VectorXd& theta,
                                 GradientCheckReport* report, GradientCheckOptions* check_used) {
  if (s.objective != "df" && s.objective != "rdf")
    throw InputError(Cat("--objective: unknown objective ", Quoted(s.objective), " (accepted: df, rdf)"));
  const GradientCheckOptions check = s.Check();
  domain.model().CheckTheta(theta, "--theta");
  const int K = domain.problem().num_bases();
  const Preference wt =
      ParsePreference(s.w_train.empty() ? domain.defaults().w_train : s.w_train, K, "--w-train");
  const auto terms = s.objective == "df"
                         ? DfTerms(wt)
                         : RdfTerms(MakeQuadrature(s.pw.Resolve(domain.defaults(), K, &wt), &wt), wt,
                                    ParseLambda(s.lambda, "--lambda"));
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
