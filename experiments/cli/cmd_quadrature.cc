// rdfl quadrature: the accuracy-vs-cost table of the P(w) rules at one θ. For each rule
// and node count it evaluates the P(w) term of the RDF objective, ∫ J_w dP(w) (paper
// Eq 7; λ = 0, since the λ J(w_train) term has no quadrature error), and its gradient,
// and prints their relative errors against a fine reference with the time taken.
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/cli/commands.h"
#include "experiments/io/version.h"
#include "experiments/method/objective.h"
#include "experiments/method/quadrature_error.h"
#include "experiments/method/result_json.h"

namespace rdfl::cli {

namespace {

// Every (rule, points) evaluated once: a row's error estimate needs the same rule at
// 2n − 1 and 4n − 3 points (experiments/method/quadrature_error.h), which other rows may share.
class RuleCache {
 public:
  RuleCache(const Domain& domain, const PwOptions& pw, const Preference& w_train,
            const Eigen::VectorXd& theta, const ObjectiveOptions& options)
      : domain_(domain), pw_(pw), w_train_(w_train), theta_(theta), options_(options) {}
  const QuadratureTerm& At(QuadratureRule rule, int points) {
    auto key = std::make_pair(static_cast<int>(rule), points);
    auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
    PwOptions pw = pw_;
    pw.rule = rule;
    return cache_.emplace(key, EvaluateQuadratureTerm(domain_, pw, points, w_train_, theta_, options_))
        .first->second;
  }
  // E(n), or nothing when the ladder's rules would pass the rule's point limit.
  std::optional<QuadratureErrorEstimate> Estimate(QuadratureRule rule, int points) {
    const int next = NextLadderPoints(points), finest = NextLadderPoints(next);
    if (finest > kMaxHighOrderPoints) return std::nullopt;
    return EstimateFromLadder(At(rule, points), At(rule, next), At(rule, finest));
  }

 private:
  const Domain& domain_;
  PwOptions pw_;
  Preference w_train_;
  Eigen::VectorXd theta_;
  ObjectiveOptions options_;
  std::map<std::pair<int, int>, QuadratureTerm> cache_;
};

nlohmann::json EstimateJson(double estimate) {
  return std::isfinite(estimate) ? nlohmann::json(estimate) : nlohmann::json("unresolved");
}

std::string EstimateText(const std::optional<QuadratureErrorEstimate>& e, bool value) {
  if (!e) return "-";
  const double x = value ? e->value : e->gradient;
  if (!std::isfinite(x)) return "unresolved";
  std::ostringstream out;
  out << std::setprecision(3) << x;
  return out.str();
}

// The engine's quadrature messages name train's flags (--pw-rule, --pw-points,
// --pw-tolerance); this command compares rules, point counts and tolerances with its own
// --rules, --points and --tolerances, and its messages must name those (issue 31, class 3).
std::string QuadratureFlagNames(std::string message) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"--pw-rule", "--rules"},
                                 {"--pw-points", "--points"},
                                 {"--pw-tolerance", "--tolerances"}})
    for (std::size_t at = message.find(from); at != std::string::npos;
         at = message.find(from, at + to.size()))
      message.replace(at, from.size(), to);
  return message;
}

int RunQuadratureTable(const std::vector<std::string>& args);

}  // namespace

int RunQuadrature(const std::vector<std::string>& args) {
  try {
    return RunQuadratureTable(args);
  } catch (const InputError& e) {
    throw InputError(QuadratureFlagNames(e.what()));
  } catch (const NumericalError& e) {
    throw NumericalError(QuadratureFlagNames(e.what()));
  }
}

namespace {

int RunQuadratureTable(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl quadrature: the error of the P(w) term of the RDF objective and of its gradient against a fine "
      "reference, for each --pw-rule and node count, with the time of one gradient (docs/performance.md)");
  SolverFlags solver;
  std::string pw_spec, theta, w_train, rules = "trapezoid,gauss,clenshaw-curtis,adaptive",
                                       points = "2,3,4,5,6,8,11,16,21", reference_points = "64",
                                       tolerances = "1e-2,1e-3,1e-4,1e-5,1e-6";
  solver.Add(desc);
  desc.add_options()("pw", po::value(&pw_spec), "P(w) (default: the domain's)")(
      "theta", po::value(&theta), "parameters v1,v2,... (default: the model's default θ)")(
      "w-train", po::value(&w_train),
      "training preference, what a --pw spec's ;exclude=train leaves out (default: the domain's)")(
      "rules", po::value(&rules)->default_value(rules), "comma-separated --pw-rule values to compare")(
      "points", po::value(&points)->default_value(points), "comma-separated points per interval to try")(
      "tolerances", po::value(&tolerances)->default_value(tolerances),
      "adaptive rows: comma-separated --pw-tolerance values, each in (0, 1), to choose pieces for")(
      "reference-points", po::value(&reference_points)->default_value(reference_points),
      "points per interval of the reference (Gauss), in [8, 1000]; the table also gives its distance to the "
      "401-point trapezoid")("json", po::bool_switch(), "print JSON on stdout");
  po::variables_map vm;
  if (!Parse("quadrature", "--domain D [--pw SPEC] [--theta ...] [--rules R1,R2] [--points N1,N2] [--json]",
             desc, args, &vm))
    return 0;
  auto domain = solver.MakeDomain();
  const DomainDefaults defaults = domain->defaults();
  const int K = domain->problem().num_bases();
  const Eigen::VectorXd th =
      theta.empty() ? domain->model().default_theta() : ParseTheta(theta, domain->model());
  const Preference wt = ParsePreference(w_train.empty() ? defaults.w_train : w_train, K, "--w-train");
  PwOptions pw;
  pw.spec = pw_spec.empty() ? defaults.pw : pw_spec;
  pw.bases = K;
  std::vector<QuadratureRule> rule_list;
  for (const auto& r : Split(rules, ',')) try {
      rule_list.push_back(ParseQuadratureRule(Trim(r)));
    } catch (const InputError&) {
      throw InputError(Cat("--rules: unknown rule '", Trim(r),
                           "' (accepted: mean, trapezoid, gauss, clenshaw-curtis, adaptive)"));
    }
  std::vector<double> tolerance_list;
  for (const auto& t : Split(tolerances, ',')) {
    const double x = ParseDouble(Trim(t), "--tolerances");
    if (!(x > 0.0 && x < 1.0))
      throw InputError(Cat("--tolerances: each must be in (0, 1) (got ", RoundTripText(x), ")"));
    tolerance_list.push_back(x);
  }
  std::vector<int> point_list;
  for (const auto& p : Split(points, ','))
    point_list.push_back(ParsePositiveInt(Trim(p), "--points", 1, kMaxHighOrderPoints));
  const int reference_n = ParsePositiveInt(reference_points, "--reference-points", 8, kMaxHighOrderPoints);
  const ObjectiveOptions options = solver.Objective("ift");

  RuleCache cache(*domain, pw, wt, th, options);
  const QuadratureTerm reference = cache.At(QuadratureRule::kGauss, reference_n);
  const QuadratureTerm trapezoid401 = cache.At(QuadratureRule::kTrapezoid, 401);
  struct Row {
    std::string rule;
    QuadratureTerm term;
    std::optional<QuadratureErrorEstimate> estimate;
    int estimate_solves = 0;          // preference solves the estimate took beyond the row's own
    std::optional<double> tolerance;  // adaptive rows
    std::string budget_error;         // adaptive: the chooser's refusal, when it ran out of pieces
  };
  std::vector<Row> results;
  for (QuadratureRule rule : rule_list) {
    if (rule == QuadratureRule::kAdaptive) {
      for (double tolerance : tolerance_list) {
        PwOptions apw = pw;
        apw.rule = rule;
        Row row{ToString(rule), {}, std::nullopt, 0, tolerance, ""};
        try {
          const QuadratureChoice choice = ChooseAdaptiveQuadrature(*domain, apw, tolerance, wt, th, options);
          // The chosen rule evaluated alone, timed as the other rows are.
          row.term = EvaluateQuadratureTerm(*domain, choice.pw, choice.pieces, wt, th, options);
          row.estimate = choice.estimate;
          row.estimate_solves = choice.solves;
        } catch (const NumericalError& e) {
          row.budget_error = e.what();
        }
        results.push_back(row);
        if (!row.budget_error.empty()) break;  // smaller tolerances need even more pieces
      }
      continue;
    }
    for (int n : point_list) {
      const QuadratureTerm term = cache.At(rule, n);  // timed alone: the estimate's rules are extra
      const int next = NextLadderPoints(n), finest = NextLadderPoints(next);
      const auto estimate = cache.Estimate(rule, n);
      const int solves = estimate ? cache.At(rule, next).nodes + cache.At(rule, finest).nodes : 0;
      results.push_back({ToString(rule), term, estimate, solves, std::nullopt, ""});
    }
  }
  if (vm["json"].as<bool>()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : results) {
      if (!r.budget_error.empty()) {
        rows.push_back({{"rule", r.rule}, {"tolerance", *r.tolerance}, {"error", r.budget_error}});
        continue;
      }
      rows.push_back(
          {{"rule", r.rule},
           {"points", r.term.points},
           {"nodes", r.term.nodes},
           {"value", r.term.value},
           {"rel_error_value", RelativeDifference(r.term.value, reference.value)},
           {"rel_error_gradient", RelativeDifference(r.term.gradient, reference.gradient)},
           {"estimated_rel_error_value", r.estimate ? EstimateJson(r.estimate->value) : nullptr},
           {"estimated_rel_error_gradient", r.estimate ? EstimateJson(r.estimate->gradient) : nullptr},
           {"estimate_solves", r.estimate_solves},
           {"seconds", r.term.seconds}});
      if (r.tolerance) {
        rows.back()["tolerance"] = *r.tolerance;
        rows.back()["pieces"] = r.term.points;
      }
    }
    nlohmann::json j = {
        {"domain", solver.domain},
        {"pw", pw.spec},
        {"theta", ToJson(th)},
        {"reference",
         {{"rule", "gauss"},
          {"points", reference_n},
          {"value", reference.value},
          {"gradient", ToJson(reference.gradient)},
          {"seconds", reference.seconds}}},
        {"reference_vs_trapezoid_401",
         {{"rel_difference_value", RelativeDifference(trapezoid401.value, reference.value)},
          {"rel_difference_gradient", RelativeDifference(trapezoid401.gradient, reference.gradient)}}},
        {"rows", rows}};
    Stamp(j);
    RequireFinite(j, "quadrature");
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << solver.domain << ": P(w) = " << pw.spec
            << ", the P(w) term of J_rdf (λ = 0) and its gradient at θ (" << th.size() << " parameters)\n"
            << "reference: gauss, " << reference_n << " points per interval: value " << std::setprecision(12)
            << reference.value << "; its relative distance to the 401-point trapezoid: value "
            << std::setprecision(3) << RelativeDifference(trapezoid401.value, reference.value)
            << ", gradient " << RelativeDifference(trapezoid401.gradient, reference.gradient) << "\n";
  std::cout
      << "est: the error estimate of --pw-tolerance (n against 2n-1 and 4n-3; 'unresolved' until the rules "
         "converge; docs/performance.md); est solves: the preference solves it took beyond the row's nodes\n"
      << "adaptive rows: the pieces (15 Gauss-Kronrod nodes each) chosen for --pw-tolerance tol; their est "
         "is "
         "the summed |K15 - G7|, est solves all solves of the choice\n";
  std::cout << std::left << std::setw(17) << "rule" << std::setw(8) << "tol" << std::setw(8) << "points"
            << std::setw(7) << "nodes" << std::setw(12) << "rel err J" << std::setw(12) << "est err J"
            << std::setw(14) << "rel err grad" << std::setw(14) << "est err grad" << std::setw(11)
            << "est solves"
            << "seconds\n";
  for (const auto& r : results) {
    std::ostringstream tol;
    if (r.tolerance) tol << std::setprecision(2) << *r.tolerance;
    if (!r.budget_error.empty()) {
      std::cout << std::setw(17) << r.rule << std::setw(8) << tol.str() << r.budget_error << "\n";
      continue;
    }
    std::cout << std::setw(17) << r.rule << std::setw(8) << (r.tolerance ? tol.str() : "-") << std::setw(8)
              << r.term.points << std::setw(7) << r.term.nodes << std::setw(12) << std::setprecision(3)
              << RelativeDifference(r.term.value, reference.value) << std::setw(12)
              << EstimateText(r.estimate, true) << std::setw(14)
              << RelativeDifference(r.term.gradient, reference.gradient) << std::setw(14)
              << EstimateText(r.estimate, false) << std::setw(11) << r.estimate_solves << std::setprecision(4)
              << r.term.seconds << "\n";
  }
  return 0;
}

}  // namespace

}  // namespace rdfl::cli
