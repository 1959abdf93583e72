#include <cstdio>
#include <iostream>

#include "core/registry.h"
#include "experiments/method/lqr_gradcheck.h"

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/cli/commands.h"
#include "experiments/io/version.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

namespace {

void PrintComponents(const GradientCheckReport& r, const std::vector<std::string>& names) {
  std::printf("  %-12s %14s %14s %10s %10s %10s %10s %s\n", r.directional ? "direction" : "parameter", "IFT",
              "FD", "|diff|", "rel", "FD error", "tolerance", "");
  for (const auto& c : r.components) {
    const std::string name = r.directional ? Cat("d", c.index) : names.at(c.index);
    std::printf("  %-12s %14.7g %14.7g %10.2e %10.2e %10.2e %10.2e %s\n", name.c_str(), c.ift, c.fd,
                c.abs_error, c.rel_error, c.fd_error, c.tolerance,
                c.inconclusive       ? "not judged"
                : c.passed && c.kink ? (c.side > 0 ? "ok (kink: forward side)" : "ok (kink: backward side)")
                : c.passed           ? "ok"
                                     : "FAILED");
  }
}

}  // namespace

namespace {

// An LQR domain: the family's gradient modes compared (experiments/method/lqr_gradcheck.h).
int RunLqrGradcheck(const DecisionDomain& domain, const GradcheckSettings& s, const std::string& theta_text,
                    bool json, bool fd_step_given) {
  if (fd_step_given || s.atol != "0")
    throw InputError("--fd-step, --atol: tabular gradcheck options; an LQR domain's check takes --rtol only");
  Preference wt;
  const auto terms = s.Terms(domain.defaults(), domain.num_bases(), &wt);
  const Eigen::VectorXd theta = theta_text.empty() ? domain.default_theta() : ParseTheta(theta_text, domain);
  LqrGradientCheckOptions check;
  check.rtol_fd = ParseDouble(s.rtol, "--rtol");
  const LqrGradientCheckReport r = CheckLqrGradient(domain, terms, theta, s.solver.Objective("ift"), check);
  nlohmann::json j = ToJson(r, check);  // the one schema of both families (gradcheck_report_json.h)
  j["domain"] = s.solver.domain;
  j["objective"] = s.objective;
  j["w_train"] = PreferenceJson(wt);
  Stamp(j);
  RequireFinite(j, "gradcheck");
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << s.solver.domain << " gradcheck (" << s.objective << ", " << theta.size()
              << " parameters, LQR): " << (r.ok ? "ok" : "FAILED") << "\n"
              << "  " << (r.has_adjoint ? "adjoint" : "forward Jets (no adjoint: simulator truth)")
              << " vs finite differences: relative error " << r.rel_error_fd << " (rtol " << check.rtol_fd
              << ")\n";
    if (r.has_adjoint)
      std::cout << "  adjoint vs forward Jets:   relative error " << r.rel_error_modes << "\n";
    std::cout << "  Taylor remainder:          " << r.taylor.verdict << "\n";
    for (const auto& line : r.log) std::cout << "  FAILED: " << line << "\n";
  }
  return r.ok ? 0 : 1;
}

}  // namespace

int RunGradcheck(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl gradcheck: the implicit θ-gradient against finite differences (with their error estimate), "
      "unrolled "
      "Jets, M·dQ/dθ = B and a Taylor-remainder test");
  SolverFlags solver;
  PwFlags pw;
  std::string theta, w_train, removed_w, objective = "df", lambda = "1", fd_step = "auto", rtol = "1e-6",
                                         atol = "0";
  solver.Add(desc);
  pw.Add(desc, "P(w) for --objective rdf (default: the domain's)");
  desc.add_options()("theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w-train", po::value(&w_train),
      "training preference: the DF term, and λ's term for rdf (default: the domain's)")(
      "w", po::value(&removed_w), "removed: use --w-train")(
      "objective", po::value(&objective)->default_value(objective), "df | rdf")(
      "lambda", po::value(&lambda)->default_value(lambda), "λ in [0, 1000000] for --objective rdf")(
      "rtol", po::value(&rtol)->default_value(rtol),
      "relative tolerance of IFT vs FD per component, in [0, 1)")(
      "atol", po::value(&atol)->default_value(atol), "absolute tolerance of IFT vs FD per component, >= 0")(
      "fd-step", po::value(&fd_step)->default_value(fd_step),
      "auto (Ridders' extrapolation) or H: one central difference with step H·max(1, |θ_j|), H in (0, 0.1]")(
      "components", po::bool_switch(),
      "print the per-component table (always printed for up to 6 components)")("json", po::bool_switch(),
                                                                               "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("gradcheck",
             "--domain D [--theta ...] [--w-train W] [--objective df|rdf] [--rtol R] [--atol A] [--fd-step "
             "auto|H] "
             "[--json]",
             desc, args, &vm))
    return 0;
  if (vm.count("w"))
    throw InputError("--w: gradcheck's preference flag is --w-train (the training preference)");
  const GradcheckSettings settings{solver, pw, w_train, objective, lambda, rtol, atol, fd_step};
  if (DomainRegistry::Global().Family(solver.domain) == DomainFamily::kLqr)
    return RunLqrGradcheck(*solver.MakeDecisionDomain(), settings, theta, vm["json"].as<bool>(),
                           !vm["fd-step"].defaulted());
  auto domain = solver.MakeDomain();
  const Eigen::VectorXd th =
      theta.empty() ? domain->model().default_theta() : ParseTheta(theta, domain->model());
  GradientCheckReport r;
  GradientCheckOptions check;
  const nlohmann::json j = GradientCheckJson(*domain, solver.domain, settings, th, &r, &check);
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
    return r.ok ? 0 : 1;
  }
  const auto names = domain->model().param_names();
  const GradientComponentCheck& c = r.components.at(r.worst);
  const std::string worst =
      r.directional ? Cat("direction ", c.index) : Cat(names.at(c.index), " (", c.index, ")");
  std::cout << solver.domain << " gradcheck (" << objective << ", " << th.size()
            << " parameters): " << (r.ok ? "ok" : "FAILED")
            << (r.directional
                    ? Cat(" (directional derivatives along ", r.directions.cols(), " random directions)")
                    : std::string())
            << "\n"
            << "  IFT vs finite differences ("
            << (check.fd_step > 0 ? Cat("step ", check.fd_step) : "Ridders") << ", rtol " << check.rtol
            << ", atol " << check.atol << "): " << (r.fd_passed ? "ok" : "FAILED") << "; worst " << worst
            << ": |diff| " << c.abs_error << " vs tolerance " << c.tolerance << " (relative error "
            << c.rel_error << ", FD error estimate " << c.fd_error << ")\n"
            << "  IFT vs unrolled Jets:      relative error " << r.rel_error_unrolled << "\n"
            << "  M dQ/dtheta = B:           residual " << r.identity_residual << "\n"
            << (r.vjp_route ? Cat("  model VJP vs Jet passes:   relative error ", r.rel_error_vjp_jets, "\n")
                            : std::string())
            << "  Taylor remainder:          " << r.taylor.verdict << "\n";
  std::cout.flush();
  if (vm["components"].as<bool>() || r.components.size() <= 6) PrintComponents(r, names);
  std::fflush(stdout);
  for (const auto& line : r.warnings) std::cout << "  warning: " << line << "\n";
  for (const auto& line : r.log) std::cout << "  FAILED: " << line << "\n";
  return r.ok ? 0 : 1;
}

}  // namespace rdfl::cli
