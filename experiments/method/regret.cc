#include "experiments/method/regret.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/parse.h"
#include "core/quadrature_rules.h"
#include "experiments/method/deployed_policy.h"
#include "experiments/method/regret_reference.h"
#include "solvers/policy_evaluation.h"

namespace rdfl {

namespace {

// One probe: plan at w (from warm_V), deploy, evaluate the policy under each basis (one
// factorisation: the K systems share I − γ P*_π).
DeployedValue ProbeDeployedValue(const Domain& domain, DeploymentPlanner& planner, PolicyEvaluator& evaluator,
                                 const Preference& w, const EvaluationOptions& evaluation,
                                 const Eigen::VectorXd* warm_V, Eigen::VectorXd* planned_V) {
  const std::string where = Cat("regret at w = ", FormatPreference(w));
  const DeploymentPlan plan = planner.Plan(w, where, warm_V);
  if (planned_V) *planned_V = plan.solution.V;
  const Eigen::VectorXd pi = DeployedPolicy(domain, plan, evaluation);
  const Problem& truth = domain.true_problem();
  DeployedValue out;
  out.V.resize(truth.num_bases());
  for (int k = 0; k < truth.num_bases(); ++k)
    out.V[k] = evaluator.Evaluate(truth, domain.true_transitions(), truth.rewards.col(k), pi, false, where).J;
  out.greedy = evaluation.policy == PolicyKind::kGreedy;
  return out;
}

}  // namespace

DeployedValue DeployedValueAt(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                              const Preference& w, const EvaluationOptions& evaluation,
                              const Eigen::VectorXd* warm_V, Eigen::VectorXd* planned_V) {
  DeploymentPlanner planner(domain, theta, evaluation);
  PolicyEvaluator evaluator(evaluation.planner.lu);
  return ProbeDeployedValue(domain, planner, evaluator, w, evaluation, warm_V, planned_V);
}

namespace {

// The Dirichlet concentrations of a single-term simplex spec (simplex:N, simplex-gauss:N:
// all ones), or empty for any other spec.
std::vector<double> SimplexAlpha(const std::string& spec, int bases) {
  if (spec.find_first_of("+;") != std::string::npos) return {};
  const std::vector<std::string> f = Split(Trim(spec), ':');
  if (f.empty()) return {};
  if (f[0] == "simplex" || f[0] == "simplex-gauss") return std::vector<double>(bases, 1.0);
  if ((f[0] == "dirichlet" || f[0] == "dirichlet-gauss") && f.size() == 3) {
    std::vector<double> alpha;
    for (const auto& a : Split(f[1], '/')) alpha.push_back(ParseDouble(a, "--pw"));
    if (static_cast<int>(alpha.size()) == bases) return alpha;
  }
  return {};
}

std::string Body(const std::string& spec) { return Trim(spec.substr(0, spec.find(';'))); }

// points:… terms only: the quadrature's nodes are then P(w) itself.
bool OnlyPoints(const std::string& spec) {
  for (const auto& term : Split(Body(spec), '+'))
    if (Trim(term).rfind("points:", 0) != 0) return false;
  return true;
}

// The interval terms (bounds, un-normalised density) of a K = 2 spec; empty when it has
// other terms.
std::vector<IntervalFamilyTerm> IntervalTerms(const PwOptions& pw, const std::string& spec) {
  PwOptions o = pw;
  o.spec = spec;
  o.bases = 2;
  try {
    return AdaptiveIntervalTerms(o);
  } catch (const InputError&) {
    return {};
  }
}

// ∫_a^b f(w) density(w) dw for each component of f, by recursively bisected 15-point
// Gauss–Kronrod: a piece is accepted when |K15 − G7| ≤ 1e-13 of its largest component (or
// at depth 30: a density singular at an end point, Beta with A or B < 2, converges slowly
// there); `error` gains the accepted pieces' estimates.
Eigen::VectorXd Integrate(const std::function<Eigen::VectorXd(double)>& f,
                          const std::function<double(double)>& density, double a, double b, int depth,
                          double* error) {
  const KronrodPiece piece = MakeKronrodPiece(a, b, density);
  Eigen::VectorXd K, G;
  for (std::size_t i = 0; i < piece.w.size(); ++i) {
    const Eigen::VectorXd v = f(piece.w[i][0]);
    if (K.size() == 0) K = G = Eigen::VectorXd::Zero(v.size());
    K += piece.kronrod[i] * v;
    G += piece.gauss[i] * v;
  }
  const double estimate = (K - G).cwiseAbs().maxCoeff();
  if (estimate <= 1e-13 * K.cwiseAbs().maxCoeff() || depth >= 30) {
    *error += estimate;
    return K;
  }
  const double m = 0.5 * (a + b);
  return Integrate(f, density, a, m, depth + 1, error) + Integrate(f, density, m, b, depth + 1, error);
}

// K = 2: ∫ V* dP and (with segments) ∫ regret dP over the interval terms, split at V*'s
// breakpoints and the segments' ends so that every piece's integrand is linear in w.
struct ExactIntegrals {
  double V_star = 0.0, regret = 0.0, error = 0.0;
};
ExactIntegrals IntegrateIntervals(const RegretReference& ref, const std::vector<IntervalFamilyTerm>& terms,
                                  const std::vector<PolicySegment>& segments) {
  const std::vector<double> kinks = ref.Breakpoints();
  Eigen::Vector3d total = Eigen::Vector3d::Zero();  // ∫V* d, ∫regret d, ∫d
  double error = 0.0;
  for (const auto& t : terms) {
    std::vector<double> breaks{t.lo, t.hi};
    for (double k : kinks)
      if (k > t.lo && k < t.hi) breaks.push_back(k);
    for (const auto& s : segments)
      for (double e : {s.lo, s.hi})
        if (e > t.lo && e < t.hi) breaks.push_back(e);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
      const double a = breaks[i], b = breaks[i + 1], mid = 0.5 * (a + b);
      const PolicySegment* seg = nullptr;
      for (const auto& s : segments)
        if (s.lo <= mid && mid <= s.hi) seg = &s;
      const auto f = [&](double x) {
        const Preference w = PreferenceFromScalar(x);
        const double v = ref.VStar(w);
        return Eigen::Vector3d(v, seg ? v - w.dot(seg->V) : 0.0, 1.0).eval();
      };
      total += Integrate(f, t.density, a, b, 0, &error);
    }
  }
  return {total[0] / total[2], total[1] / total[2], error / total[2]};
}

// K > 2: ∫ V* dP under Dirichlet(α) by Stroud's conical product at the largest N with
// N^(K−1) ≤ 20000, its error estimated against N/2.
void IntegrateSimplex(const RegretReference& ref, const std::vector<double>& alpha, RegretReport* out) {
  const int K = static_cast<int>(alpha.size());
  int N = 2;
  while (N < 100 && std::pow(N + 1.0, K - 1) <= 20000.0) ++N;
  const auto rule = [&](int n) {
    const SimplexRule r = StroudConicalProduct(n, alpha);
    double sum = 0.0;
    for (std::size_t i = 0; i < r.points.size(); ++i)
      sum += r.weights[i] * ref.VStar(Eigen::Map<const Eigen::VectorXd>(r.points[i].data(), K));
    return sum;
  };
  const double fine = rule(N), coarse = rule(std::max(1, N / 2));
  out->V_star_exact = fine;
  out->V_star_reference_error = std::abs(fine - coarse);
  out->V_star_integral =
      Cat("Stroud conical product, ", N, "^", K - 1, " points (error: against ", N / 2, ")");
}

}  // namespace

RegretSupport SupportOf(const PwOptions* pw, const Quadrature& quadrature, int bases) {
  RegretSupport s;
  s.bases = bases;
  s.points = quadrature.points;
  if (!pw) return s;
  if (bases == 2) {
    for (const auto& t : IntervalTerms(*pw, Body(pw->spec))) s.intervals.push_back({t.lo, t.hi});
  } else {
    s.alpha = SimplexAlpha(pw->spec, bases);
  }
  return s;
}

std::optional<RegretReport> EvaluateRegret(const DecisionDomain& decision_domain,
                                           const std::optional<Eigen::VectorXd>& theta,
                                           const Quadrature& quadrature, const PwOptions* pw,
                                           const EvaluationOptions& evaluation,
                                           const RegretOptions& options) {
  const Domain* domain = decision_domain.tabular();
  if (!domain) return std::nullopt;  // LQR: no CCS
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  const std::shared_ptr<const RegretReference> ref = RegretReferenceFor(*domain);
  const int K = ref->num_bases();
  RegretReport out;
  out.ccs_entries = static_cast<int>(ref->ccs.size());
  out.reference = ref->exact_ccs() ? "V*(w): the exact CCS of the true MDP"
                                   : Cat("V*(w): exact policy iteration at each w (the CCS needs more than ",
                                         kMaxCcsPlannerCalls, " planner calls)");
  out.ccs_epsilon = ref->epsilon;
  // Every probe of this report through one memo: the worst-case search revisits the nodes.
  // A new probe's planner starts from the soft values planned at the nearest preference
  // probed so far (bisection probes are close together; a cold Newton start cost most of
  // a row's regret: 85 % of its time in toy's planner factorisations).
  std::map<std::vector<double>, DeployedValue> memo;
  std::vector<std::pair<Preference, Eigen::VectorXd>> planned;  // probe order
  DeploymentPlanner planner(*domain, theta, evaluation);        // P_θ once, one state system
  PolicyEvaluator evaluator(evaluation.planner.lu);
  const DeployFunction deploy = [&](const Preference& w) {
    const std::vector<double> key(w.data(), w.data() + w.size());
    auto it = memo.find(key);
    if (it == memo.end()) {
      const Eigen::VectorXd* warm = nullptr;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& [v, V] : planned)
        if (const double d = (v - w).lpNorm<1>(); d < nearest) nearest = d, warm = &V;
      Eigen::VectorXd V;
      it = memo.emplace(key, ProbeDeployedValue(*domain, planner, evaluator, w, evaluation, warm, &V)).first;
      planned.emplace_back(w, std::move(V));
    }
    return it->second;
  };
  const SurfaceFunction surface = [&](const Preference& w) { return ref->VStar(w); };

  for (std::size_t i = 0; i < quadrature.points.size(); ++i) {
    const Preference& w = quadrature.points[i];
    const double c = quadrature.weights[i];
    const DeployedValue d = deploy(w);
    const double J = w.dot(d.V), v = ref->VStar(w);
    out.w.push_back(w);
    out.J_exact.push_back(J);
    out.per_w.push_back(v - J);
    out.expected += c * (v - J);
    out.J_avg_exact += c * J;
    out.V_star_avg += c * v;
    if (ref->uniform_random)
      out.uniform_random_avg = out.uniform_random_avg.value_or(0.0) + c * w.dot(*ref->uniform_random);
  }
  {
    const Preference& w = quadrature.points.front();
    const DeploymentPlan plan =
        PlanForDeployment(*domain, theta, w, evaluation, "regret: the headline's source");
    out.simulated_headline =
        domain->SimulatedReturn(plan.solution.Q, w, evaluation.policy, plan.tau, plan.planned_on_truth)
            .has_value();
  }
  const RegretSupport support = SupportOf(pw, quadrature, K);
  out.worst = FindWorstRegret(deploy, surface, support, options.worst);

  if (pw && K == 2 && ref->exact_ccs()) {
    const std::vector<IntervalFamilyTerm> terms = pw->spec.find(';') == std::string::npos
                                                      ? IntervalTerms(*pw, pw->spec)
                                                      : std::vector<IntervalFamilyTerm>{};
    if (!terms.empty()) {
      const bool exact_regret = out.worst.method == "segments" && !out.worst.budget_reached;
      const ExactIntegrals exact =
          IntegrateIntervals(*ref, terms, exact_regret ? out.worst.segments : std::vector<PolicySegment>{});
      out.V_star_exact = exact.V_star;
      out.V_star_reference_error = exact.error;
      out.V_star_integral = "piecewise Gauss-Kronrod between V*'s breakpoints";
      if (exact_regret) {
        out.expected_exact = exact.regret;
        out.quadrature_error = std::abs(out.expected - exact.regret);
      }
    }
  } else if (pw && K > 2 && ref->exact_ccs()) {
    const std::vector<double> alpha = SimplexAlpha(pw->spec, K);
    if (!alpha.empty()) IntegrateSimplex(*ref, alpha, &out);
  }
  if (!pw || OnlyPoints(pw->spec)) {  // the nodes are the distribution: its integrals are the sums
    out.V_star_exact = out.V_star_avg;
    out.V_star_reference_error = 0.0;
    out.V_star_integral = "the given points";
    out.expected_exact = out.expected;
    out.quadrature_error = 0.0;
  }
  if (out.V_star_exact) out.V_star_quadrature_error = std::abs(out.V_star_avg - *out.V_star_exact);
  if (out.uniform_random_avg) {
    const double room = out.V_star_avg - *out.uniform_random_avg;
    if (room > 1e-12 * (1.0 + std::abs(out.V_star_avg))) out.captured = 1.0 - out.expected / room;
  }
  if (evaluation.policy == PolicyKind::kSoft) {
    double soft = 0.0;
    for (std::size_t i = 0; i < quadrature.points.size(); ++i) {
      const Preference& w = quadrature.points[i];
      soft += quadrature.weights[i] *
              (theta ? w.dot(DeployedValueAt(*domain, std::nullopt, w, evaluation).V) : out.J_exact[i]);
    }
    out.soft_optimal_avg = soft;
    out.soft_gap = out.V_star_avg - soft;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rdfl
