#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/cli/common.h"
#include "experiments/gradcheck.h"
#include "experiments/json_io.h"
#include "experiments/version.h"

namespace rdfl::cli {

int RunGradcheck(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl gradcheck: the implicit θ-gradient against finite differences, unrolled Jets, M·dQ/dθ = B and a "
      "Taylor-remainder test");
  SolverFlags solver;
  PwFlags pw;
  std::string theta, w, objective = "df", lambda = "1";
  solver.Add(desc);
  pw.Add(desc, "P(w) for --objective rdf (default: the domain's)");
  desc.add_options()("theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w", po::value(&w), "preference of the DF term (default: the domain's w_train)")(
      "objective", po::value(&objective)->default_value(objective), "df | rdf")(
      "lambda", po::value(&lambda)->default_value(lambda), "λ in [0, 1000000] for --objective rdf")(
      "json", po::bool_switch(), "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("gradcheck", "--domain D [--theta ...] [--w W] [--json]", desc, args, &vm)) return 0;
  if (objective != "df" && objective != "rdf")
    throw InputError(Cat("--objective: unknown objective ", Quoted(objective), " (accepted: df, rdf)"));
  auto domain = solver.MakeDomain();
  const Eigen::VectorXd th = theta.empty() ? domain->model().default_theta() : ParseTheta(theta, domain->model());
  const Preference wt =
      ParsePreference(w.empty() ? domain->defaults().w_train : w, domain->problem().num_bases(), "--w");
  const auto terms =
      objective == "df"
          ? DfTerms(wt)
          : RdfTerms(MakeQuadrature(pw.Resolve(domain->defaults(), domain->problem().num_bases(), &wt), &wt),
                     wt, ParseLambda(lambda, "--lambda"));
  const GradientCheckReport r = CheckGradient(*domain, terms, th, solver.Objective("ift"));
  nlohmann::json j = ToJson(r);
  j["domain"] = solver.domain;
  j["objective"] = objective;
  Stamp(j);
  RequireFinite(j, "gradcheck");  // the text below prints the same numbers
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << solver.domain << " gradcheck (" << objective << ", " << th.size() << " parameters): "
              << (r.ok ? "ok" : "FAILED") << (r.directional ? " (directional derivatives along 8 random directions)" : "")
              << "\n"
              << "  IFT vs finite differences: relative error " << r.rel_error_fd << "\n"
              << "  IFT vs unrolled Jets:      relative error " << r.rel_error_unrolled << "\n"
              << "  M dQ/dtheta = B:           residual " << r.identity_residual << "\n"
              << "  Taylor remainder:          " << r.taylor.verdict << "\n";
    for (const auto& line : r.log) std::cout << "  FAILED: " << line << "\n";
  }
  return r.ok ? 0 : 1;
}

}  // namespace rdfl::cli
