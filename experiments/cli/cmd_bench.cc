// rdfl bench: the time of one DF and one RDF gradient, split by phase, with peak memory,
// sizes and iteration counts (docs/performance.md). Each timing is the minimum over
// --repeat fresh objectives ("cold": nothing carried over from an earlier θ); --warm also
// times the next gradient at a nearby θ (an optimiser step: warm starts and reference
// factorisations from the previous θ).
#include <sys/resource.h>

#include <ctime>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/cli/bench_quadrature.h"
#include "experiments/cli/commands.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

namespace {

long long PeakRssBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

nlohmann::json ProfileJson(const ObjectiveProfile& p) {
  return {{"wall_seconds", p.wall_seconds},
          {"phases_seconds",
           {{"build_P", p.build_seconds},
            {"plan", p.plan_seconds},
            {"policy_evaluation", p.evaluation_seconds},
            {"adjoint", p.adjoint_seconds},
            {"jet_passes", p.jet_seconds},
            {"factorize", p.solves.factorize_seconds},
            {"solve", p.solves.solve_seconds}}},
          {"preferences_solved", p.groups},
          {"newton_iterations", p.newton_iterations},
          {"factorizations", p.solves.factorizations},
          {"symbolic_factorizations", p.solves.symbolic_factorizations},
          {"direct_solves", p.solves.direct_solves},
          {"krylov_solves", p.solves.krylov_solves},
          {"krylov_iterations", p.solves.krylov_iterations},
          {"ilu_factorizations", p.solves.ilu_factorizations},
          {"krylov_fallbacks", p.solves.krylov_fallbacks},
          {"lu_nnz", p.solves.lu_nnz}};
}

// CPU seconds of the whole process (all threads). On a shared machine wall time also
// counts the time other jobs held the core; with --threads 1 CPU time is what an idle
// machine's wall time would be, to within cache effects.
double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timed {
  ObjectiveValue cold, warm;
  double cold_cpu_seconds = 0.0;  // the fastest cold evaluation's CPU time (min over repeats)
  double warm_cpu_seconds = 0.0;
};

// The fastest of `repeat` cold evaluations on fresh objectives, then (optionally) one
// step to a nearby θ on the last objective.
Timed Measure(const Domain& domain, const std::vector<PreferenceTerm>& terms, const ObjectiveOptions& options,
              const Eigen::VectorXd& theta, const Eigen::VectorXd* theta_step, int repeat) {
  Timed t;
  for (int r = 0; r < repeat; ++r) {
    DecisionObjective objective(domain, terms, options);
    const double cpu_start = ProcessCpuSeconds();
    ObjectiveValue v = objective.Evaluate(theta, true);
    const double cpu = ProcessCpuSeconds() - cpu_start;
    if (r == 0 || v.profile.wall_seconds < t.cold.profile.wall_seconds) t.cold = v;
    if (r == 0 || cpu < t.cold_cpu_seconds) t.cold_cpu_seconds = cpu;
    if (theta_step && r == repeat - 1) {
      const double warm_start = ProcessCpuSeconds();
      t.warm = objective.Evaluate(*theta_step, true);
      t.warm_cpu_seconds = ProcessCpuSeconds() - warm_start;
    }
  }
  return t;
}

void PrintProfile(const std::string& name, const ObjectiveProfile& p) {
  std::cout << "  " << name << ": " << p.wall_seconds << " s wall  (build " << p.build_seconds << ", plan "
            << p.plan_seconds << ", policy evaluation " << p.evaluation_seconds << ", adjoint "
            << p.adjoint_seconds << ", Jet passes " << p.jet_seconds << "; of which factorise "
            << p.solves.factorize_seconds << ", solve " << p.solves.solve_seconds << ")\n"
            << "      " << p.groups << " preferences, " << p.newton_iterations << " Newton iterations, "
            << p.solves.factorizations << " factorisations (" << p.solves.symbolic_factorizations
            << " symbolic), " << p.solves.direct_solves << " direct solves, " << p.solves.krylov_solves
            << " GMRES solves / " << p.solves.krylov_iterations << " iterations ("
            << p.solves.ilu_factorizations << " ILU(0)s, " << p.solves.krylov_fallbacks
            << " fallbacks), L+U nnz " << p.solves.lu_nnz << "\n";
}

// An LQR domain: the fastest of `repeat` DF and RDF gradients on fresh objectives, for
// each gradient mode the domain has (adjoint and forward Jets with a linear truth, forward
// Jets with a simulator), through DecisionDomain as training uses them.
int RunLqrBench(const DecisionDomain& domain, const SolverFlags& solver, const PwFlags& pw,
                const std::string& theta, const std::string& w, const std::string& lambda, int reps,
                bool json) {
  const Eigen::VectorXd th = theta.empty() ? domain.default_theta() : ParseTheta(theta, domain);
  const int K = domain.num_bases();
  const Preference wt = ParsePreference(w.empty() ? domain.defaults().w_train : w, K, "--w-train");
  const Quadrature q = MakeQuadrature(pw.Resolve(domain.defaults(), K, &wt), &wt);
  const double lambda_value = ParseLambda(lambda, "--lambda");
  const auto rdf_terms = MakeTerms(ObjectiveKind::kRdf, wt, q, lambda_value);
  std::vector<std::pair<std::string, GradMode>> modes{{"jets", GradMode::kUnroll}};
  if (domain.has_true_model()) modes.insert(modes.begin(), {"adjoint", GradMode::kIft});
  nlohmann::json j = {{"domain", solver.domain},
                      {"domain_options", solver.domain_options},
                      {"family", "lqr"},
                      {"params", domain.num_params()},
                      {"pw", q.description},
                      {"pw_points", q.points.size()},
                      {"rdf_terms", rdf_terms.size()},
                      {"repeat", reps}};
  if (!json)
    std::cout << solver.domain << " (LQR): " << domain.num_params()
              << " parameters, |W| = " << q.points.size() << " (" << rdf_terms.size()
              << " terms), fastest of " << reps << "\n";
  for (const auto& [name, mode] : modes) {
    ObjectiveOptions options = solver.Objective("ift");
    options.grad_mode = mode;
    for (const auto& [kind, kind_name] : kObjectiveKindNames) {
      const std::string objective = kind_name;
      const std::vector<PreferenceTerm> terms = MakeTerms(kind, wt, q, lambda_value);
      double best = 0.0;
      for (int r = 0; r < reps; ++r) {
        const ObjectiveValue v = domain.MakeObjective(terms, options)->Evaluate(th, true);
        if (r == 0 || v.profile.wall_seconds < best) best = v.profile.wall_seconds;
      }
      j[objective + "_" + name + "_seconds"] = best;
      if (!json) std::cout << "  " << objective << " gradient, " << name << ": " << best * 1e3 << " ms\n";
    }
  }
  RequireFinite(j, "bench");
  if (json) std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

int RunBench(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl bench: time one DF and one RDF gradient (cold, fresh objective), split by phase, with peak "
      "memory");
  SolverFlags solver;
  PwFlags pw;
  std::string size, theta, w, lambda = "1", repeat = "1", pw_tolerance, pw_reference;
  solver.Add(desc);
  pw.Add(desc, "P(w) of the RDF objective (default: the domain's); --pw-points sets |W|");
  desc.add_options()("size", po::value(&size),
                     "grid side N: sets --domain-option size=N (navigation: 4·N² pairs)")(
      "theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w-train", po::value(&w), "training preference (default: the domain's)")(
      "lambda", po::value(&lambda)->default_value(lambda), "λ in [0, 1000000] of the RDF objective")(
      "repeat", po::value(&repeat)->default_value(repeat),
      "cold measurements per objective; the fastest is reported")(
      "warm", po::bool_switch(),
      "also time one gradient at a nearby θ after the cold one (an optimiser step)")(
      "straightforward", po::bool_switch(), "the same as --reuse off (the reference path)")(
      "pw-tolerance", po::value(&pw_tolerance),
      "RDF on the nodes --pw-tolerance would choose at θ for --pw-rule (as train does); in (0, 1)")(
      "pw-estimate", po::bool_switch(),
      "also estimate the RDF nodes' error without --pw-tolerance (the ladder's 2n-1 and 4n-3, or adaptive's "
      "|K15 - G7|; after the timings)")(
      "pw-reference", po::value(&pw_reference),
      "also measure the RDF nodes' error against composite 15-point Gauss-Kronrod on this many equal pieces "
      "per interval (costly)")("json", po::bool_switch(), "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("bench", "--domain D [--size N] [--pw-points K] [--threads T] [--json]", desc, args, &vm))
    return 0;
  if (!size.empty()) {
    ParsePositiveInt(size, "--size", 2, 100000);
    solver.domain_options.push_back("size=" + size);
  }
  if (DomainRegistry::Global().Family(solver.domain) == DomainFamily::kLqr) {
    if (vm["warm"].as<bool>() || vm["straightforward"].as<bool>() || !size.empty() || !pw_tolerance.empty() ||
        !pw_reference.empty() || vm["pw-estimate"].as<bool>())
      throw InputError(
          "--warm, --straightforward, --size, --pw-tolerance, --pw-estimate, --pw-reference: tabular bench "
          "options; not for "
          "an LQR domain");
    return RunLqrBench(*solver.MakeDecisionDomain(), solver, pw, theta, w, lambda,
                       ParsePositiveInt(repeat, "--repeat", 1, 1000), vm["json"].as<bool>());
  }
  auto domain = solver.MakeDomain();
  const ModelClass& model = domain->model();
  const Eigen::VectorXd th = theta.empty() ? model.default_theta() : ParseTheta(theta, model);
  const int K = domain->problem().num_bases();
  const Preference wt = ParsePreference(w.empty() ? domain->defaults().w_train : w, K, "--w-train");
  BenchQuadratureOptions quadrature_options;
  if (!pw_tolerance.empty()) quadrature_options.tolerance = ParseDouble(pw_tolerance, "--pw-tolerance");
  quadrature_options.estimate = vm["pw-estimate"].as<bool>();
  if (!pw_reference.empty())
    quadrature_options.reference_pieces = ParsePositiveInt(pw_reference, "--pw-reference", 1, 256);
  const PwOptions pw_options = pw.Resolve(domain->defaults(), K, &wt);
  quadrature_options.Validate(pw_options);  // before any timing
  const double lambda_value = ParseLambda(lambda, "--lambda");
  // --pw-tolerance's choice runs before the timings (its objectives count in the peak memory).
  BenchQuadrature bench_quadrature =
      ChooseBenchQuadrature(*domain, pw_options, quadrature_options, wt, th, solver.Objective("ift"));
  const Quadrature& q = bench_quadrature.quadrature;
  const auto rdf_terms = MakeTerms(ObjectiveKind::kRdf, wt, q, lambda_value);
  ObjectiveOptions options = solver.Objective("ift");
  options.warm_start = true;  // fresh objectives are cold anyway; --warm uses the memory
  if (vm["straightforward"].as<bool>()) options.reuse.enabled = false;
  const int reps = ParsePositiveInt(repeat, "--repeat", 1, 1000);
  // The optimiser step: 1% of the box along a fixed direction, kept inside the bounds.
  Eigen::VectorXd step = th;
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (int j = 0; j < step.size(); ++j)
    step[j] = std::clamp(th[j] + 0.01 * (hi[j] - lo[j]) * (j % 2 ? -1 : 1), lo[j], hi[j]);
  const bool warm = vm["warm"].as<bool>();
  const Timed df = Measure(*domain, MakeTerms(ObjectiveKind::kDf, wt, q, lambda_value), options, th,
                           warm ? &step : nullptr, reps);
  const Timed rdf = Measure(*domain, rdf_terms, options, th, warm ? &step : nullptr, reps);
  const Problem& problem = domain->problem();
  const double df_s = df.cold.profile.wall_seconds, rdf_s = rdf.cold.profile.wall_seconds;
  // What one more preference costs: (RDF − DF) over the preferences beyond DF's one; none
  // when RDF solves no more preferences than DF (e.g. --pw points:W at w_train).
  const int extra_preferences = rdf.cold.profile.groups - df.cold.profile.groups;
  const nlohmann::json per_preference_s =
      extra_preferences > 0 ? nlohmann::json((rdf_s - df_s) / extra_preferences) : nlohmann::json();
  const nlohmann::json per_preference_over_df =
      extra_preferences > 0 ? nlohmann::json(per_preference_s.get<double>() / df_s) : nlohmann::json();
  nlohmann::json j = {{"domain", solver.domain},
                      {"domain_options", solver.domain_options},
                      {"state_actions", problem.num_rows()},
                      {"states", problem.num_states},
                      {"actions", problem.num_actions},
                      {"params", model.num_params()},
                      {"nnz_P", model.pattern()->nnz()},
                      {"threads", options.threads},
                      {"reuse", options.reuse.enabled},
                      {"chains", options.reuse.chains},
                      {"lu", ToString(options.planner.lu)},
                      {"preconditioner", ToString(options.reuse.preconditioning)},
                      {"pw", q.description},
                      {"pw_points", q.points.size()},
                      {"rdf_terms", rdf_terms.size()},
                      {"quadrature", bench_quadrature.json},
                      {"repeat", reps},
                      {"df_seconds", df_s},
                      {"rdf_seconds", rdf_s},
                      {"rdf_over_df", rdf_s / df_s},
                      {"df_cpu_seconds", df.cold_cpu_seconds},
                      {"rdf_cpu_seconds", rdf.cold_cpu_seconds},
                      {"rdf_over_df_cpu", rdf.cold_cpu_seconds / df.cold_cpu_seconds},
                      {"per_preference_seconds", per_preference_s},  // null: no extra preference
                      {"per_preference_over_df", per_preference_over_df},
                      {"peak_rss_bytes", PeakRssBytes()},
                      {"df", ProfileJson(df.cold.profile)},
                      {"rdf", ProfileJson(rdf.cold.profile)},
                      {"df_value", df.cold.value},
                      {"rdf_value", rdf.cold.value},
                      {"df_gradient", ToJson(df.cold.gradient)},
                      {"rdf_gradient", ToJson(rdf.cold.gradient)},
                      {"df_health", ToJson(df.cold.health)},
                      {"rdf_health", ToJson(rdf.cold.health)}};
  if (warm)
    j["warm_step"] = {{"theta", ToJson(step)},
                      {"df_seconds", df.warm.profile.wall_seconds},
                      {"rdf_seconds", rdf.warm.profile.wall_seconds},
                      {"df_cpu_seconds", df.warm_cpu_seconds},
                      {"rdf_cpu_seconds", rdf.warm_cpu_seconds},
                      {"df", ProfileJson(df.warm.profile)},
                      {"rdf", ProfileJson(rdf.warm.profile)}};
  AddBenchQuadratureErrors(*domain, pw_options, quadrature_options, wt, th, solver.Objective("ift"),
                           &bench_quadrature);  // after peak_rss_bytes was read
  j["quadrature"] = bench_quadrature.json;
  RequireFinite(j, "bench");  // the text below prints the same numbers
  if (vm["json"].as<bool>()) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << solver.domain << ": " << problem.num_rows() << " state-action pairs, "
              << model.pattern()->nnz() << " nnz in P, " << options.threads << " thread(s), reuse "
              << (options.reuse.enabled ? "on" : "off") << ", |W| = " << q.points.size() << " ("
              << rdf_terms.size() << " terms)\n";
    const nlohmann::json& bq = bench_quadrature.json;
    std::cout << "  P(w): " << q.description << "; estimated relative error of the P(w) term "
              << bq["estimated_rel_error_value"].dump() << ", of its gradient "
              << bq["estimated_rel_error_gradient"].dump();
    if (bq.contains("reference"))
      std::cout << "; against the reference: " << bq["reference"]["rel_error_value"].get<double>() << ", "
                << bq["reference"]["rel_error_gradient"].get<double>();
    std::cout << "\n";
    PrintProfile("DF ", df.cold.profile);
    PrintProfile("RDF", rdf.cold.profile);
    std::cout << "  RDF / DF = " << rdf_s / df_s << " (wall), " << rdf.cold_cpu_seconds / df.cold_cpu_seconds
              << " (CPU: DF " << df.cold_cpu_seconds << " s, RDF " << rdf.cold_cpu_seconds << " s)\n"
              << "  per extra preference: ";
    if (extra_preferences > 0)
      std::cout << per_preference_s.get<double>() << " s = " << per_preference_over_df.get<double>()
                << " DF gradients\n";
    else
      std::cout << "none (RDF solves no preference beyond DF's)\n";
    if (warm) {
      PrintProfile("DF  (next θ)", df.warm.profile);
      PrintProfile("RDF (next θ)", rdf.warm.profile);
    }
    std::cout << "  peak RSS " << j["peak_rss_bytes"].get<long long>() / 1048576.0 << " MiB\n";
  }
  return 0;
}

}  // namespace rdfl::cli
