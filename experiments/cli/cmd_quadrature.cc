// rdfl quadrature: the accuracy-vs-cost table of the P(w) rules at one θ. For each rule
// and node count it evaluates the P(w) term of the RDF objective, ∫ J_w dP(w) (paper
// Eq 7; λ = 0, since the λ J(w_train) term has no quadrature error), and its gradient,
// and prints their relative errors against a fine reference with the time taken.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/common.h"
#include "experiments/json_io.h"
#include "experiments/objective.h"
#include "experiments/version.h"

namespace rdfl::cli {

namespace {

struct RuleResult {
  std::string rule;
  int points = 0, nodes = 0;  // per interval / in all after the P(w) term's merges
  double value = 0.0, seconds = 0.0;
  Eigen::VectorXd gradient;
};

RuleResult EvaluateRule(const Domain& domain, PwOptions pw, QuadratureRule rule, int points, const Preference& w_train,
                        const Eigen::VectorXd& theta, const ObjectiveOptions& options) {
  pw.rule = rule;
  pw.points = points;
  const Quadrature q = MakeQuadrature(pw, &w_train);
  DecisionObjective objective(domain, RdfTerms(q, w_train, 0.0), options);
  const auto start = std::chrono::steady_clock::now();
  const ObjectiveValue v = objective.Evaluate(theta, true);
  RuleResult r{ToString(rule), points, static_cast<int>(q.points.size()), v.value,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), v.gradient};
  if (!std::isfinite(r.value) || !r.gradient.allFinite())
    throw NumericalError(Cat("rdfl quadrature: the ", r.rule, " rule with ", points, " points gave a non-finite value"));
  return r;
}

double RelativeDifference(double a, double reference) {
  return std::abs(a - reference) / std::max(std::abs(reference), 1e-300);
}

double RelativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  const double scale = reference.cwiseAbs().maxCoeff();
  return (a - reference).cwiseAbs().maxCoeff() / std::max(scale, 1e-300);
}

}  // namespace

int RunQuadrature(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl quadrature: the error of the P(w) term of the RDF objective and of its gradient against a fine "
      "reference, for each --pw-rule and node count, with the time of one gradient (docs/performance.md)");
  SolverFlags solver;
  std::string pw_spec, theta, w_train, rules = "trapezoid,gauss,clenshaw-curtis", points = "2,3,4,5,6,8,11,16,21",
                                        reference_points = "64";
  solver.Add(desc);
  desc.add_options()("pw", po::value(&pw_spec), "P(w) (default: the domain's)")(
      "theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w-train", po::value(&w_train), "training preference, for ;exclude=train (default: the domain's)")(
      "rules", po::value(&rules)->default_value(rules), "comma-separated --pw-rule values to compare")(
      "points", po::value(&points)->default_value(points), "comma-separated points per interval to try")(
      "reference-points", po::value(&reference_points)->default_value(reference_points),
      "points per interval of the reference (Gauss), in [8, 1000]; the table also gives its distance to the "
      "401-point trapezoid")("json", po::bool_switch(), "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("quadrature", "--domain D [--pw SPEC] [--theta ...] [--rules R1,R2] [--points N1,N2] [--json]", desc,
             args, &vm))
    return 0;
  auto domain = solver.MakeDomain();
  const DomainDefaults defaults = domain->defaults();
  const int K = domain->problem().num_bases();
  const Eigen::VectorXd th = theta.empty() ? domain->model().default_theta() : ParseTheta(theta, domain->model());
  const Preference wt = ParsePreference(w_train.empty() ? defaults.w_train : w_train, K, "--w-train");
  PwOptions pw;
  pw.spec = pw_spec.empty() ? defaults.pw : pw_spec;
  pw.bases = K;
  std::vector<QuadratureRule> rule_list;
  for (const auto& r : Split(rules, ','))
    try {
      rule_list.push_back(ParseQuadratureRule(Trim(r)));
    } catch (const InputError&) {
      throw InputError(Cat("--rules: unknown rule '", Trim(r), "' (accepted: mean, trapezoid, gauss, clenshaw-curtis)"));
    }
  std::vector<int> point_list;
  for (const auto& p : Split(points, ',')) point_list.push_back(ParsePositiveInt(Trim(p), "--points", 1, kMaxHighOrderPoints));
  const int reference_n = ParsePositiveInt(reference_points, "--reference-points", 8, kMaxHighOrderPoints);
  const ObjectiveOptions options = solver.Objective("ift");

  const RuleResult reference = EvaluateRule(*domain, pw, QuadratureRule::kGauss, reference_n, wt, th, options);
  const RuleResult trapezoid401 = EvaluateRule(*domain, pw, QuadratureRule::kTrapezoid, 401, wt, th, options);
  std::vector<RuleResult> results;
  for (QuadratureRule rule : rule_list)
    for (int n : point_list) results.push_back(EvaluateRule(*domain, pw, rule, n, wt, th, options));

  if (vm["json"].as<bool>()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results)
      rows.push_back({{"rule", r.rule},
                      {"points", r.points},
                      {"nodes", r.nodes},
                      {"value", r.value},
                      {"rel_error_value", RelativeDifference(r.value, reference.value)},
                      {"rel_error_gradient", RelativeDifference(r.gradient, reference.gradient)},
                      {"seconds", r.seconds}});
    nlohmann::json j = {{"domain", solver.domain},
                        {"pw", pw.spec},
                        {"theta", ToJson(th)},
                        {"reference", {{"rule", "gauss"}, {"points", reference_n}, {"value", reference.value},
                                       {"gradient", ToJson(reference.gradient)}, {"seconds", reference.seconds}}},
                        {"reference_vs_trapezoid_401",
                         {{"rel_difference_value", RelativeDifference(trapezoid401.value, reference.value)},
                          {"rel_difference_gradient", RelativeDifference(trapezoid401.gradient, reference.gradient)}}},
                        {"rows", rows}};
    Stamp(j);
    RequireFinite(j, "quadrature");
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << solver.domain << ": P(w) = " << pw.spec << ", the P(w) term of J_rdf (λ = 0) and its gradient at θ ("
            << th.size() << " parameters)\n"
            << "reference: gauss, " << reference_n << " points per interval: value " << std::setprecision(12)
            << reference.value << "; its relative distance to the 401-point trapezoid: value " << std::setprecision(3)
            << RelativeDifference(trapezoid401.value, reference.value) << ", gradient "
            << RelativeDifference(trapezoid401.gradient, reference.gradient) << "\n";
  std::cout << std::left << std::setw(17) << "rule" << std::setw(8) << "points" << std::setw(7) << "nodes"
            << std::setw(14) << "rel err J" << std::setw(16) << "rel err grad J" << "seconds\n";
  for (const auto& r : results)
    std::cout << std::setw(17) << r.rule << std::setw(8) << r.points << std::setw(7) << r.nodes << std::setw(14)
              << std::setprecision(3) << RelativeDifference(r.value, reference.value) << std::setw(16)
              << RelativeDifference(r.gradient, reference.gradient) << std::setprecision(4) << r.seconds << "\n";
  return 0;
}

}  // namespace rdfl::cli
