#pragma once
// Regret over the preference space for any trained θ and the True method (docs/math.md
// "Regret over the preference space"):
//   regret(w) = V*(w) − J_w(π_{θ,w}),
// V*(w) the deterministic envelope of the true MDP's exact CCS (regret_reference.h), the
// best any policy achieves, and J_w the return in the true MDP of the policy the method
// deploys at w (PlanForDeployment + DeployedPolicy, the rows' own policy), evaluated
// exactly in every reward basis. A domain whose headline return is simulated (toy, cancer
// and mountain car under the greedy policy) is measured here by the same policy's exact
// return in its true MDP, where V* is exact; the report says so (`simulated_headline`).
//
// A row gets: the regret at its P(w) nodes and its expectation by the row's own quadrature
// weights (the rule its J(avg) uses); the exact expectation where it can be had — K = 2, a
// greedy deployment over interval families: the integrand V*(w) − w·V^{π(w)} is piecewise
// linear between V*'s breakpoints and the located policy switches, and is integrated piece
// by piece against the density (adaptive Gauss–Kronrod per piece) — and from it the rule's
// error; V*'s own integral (K = 2 exactly; K > 2 by a fine Stroud rule) and the rule's error
// on it, which is the error of the kinks; the worst case over the support (worst_regret.h);
// the fraction of the achievable return captured, 1 − E[regret] / E[V* − J_uniform]; and
// for soft deployments the True method's soft-optimal return, the best the soft planner
// reaches, beside V*.
//
// LQR domains have no CCS (their policies are linear feedback laws, not a finite set):
// EvaluateRegret returns nullopt and the rows carry no regret fields.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/pw_spec.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/deployment.h"
#include "experiments/method/worst_regret.h"

namespace rdfl {

struct RegretReport {
  std::vector<Preference> w;    // the quadrature's nodes
  std::vector<double> per_w;    // regret at each node
  std::vector<double> J_exact;  // the deployed policy's exact return at each node
  double expected = 0.0;        // Σ c_i regret(w_i), the row's quadrature
  double J_avg_exact = 0.0;     // Σ c_i J_exact(w_i)
  double V_star_avg = 0.0;      // Σ c_i V*(w_i)
  // The exact expectation ∫ regret dP (K = 2, greedy, interval families, no ;exclude=) and
  // |expected − expected_exact|, the rule's error on the regret.
  std::optional<double> expected_exact, quadrature_error;
  // ∫ V* dP (K = 2 exactly; K > 2 by a fine Stroud rule), that reference's own error
  // estimate, and |V_star_avg − V_star_exact|: the rule's error on V*, kinks included.
  std::optional<double> V_star_exact, V_star_reference_error, V_star_quadrature_error;
  std::string V_star_integral;  // how V_star_exact was computed ("" if not)
  WorstRegret worst;
  // E[J_uniform] by the row's quadrature, and 1 − expected / (V_star_avg − it); none when
  // the uniform-random policy is improper or V_star_avg − it ≤ 1e-12·(1 + |V_star_avg|).
  std::optional<double> uniform_random_avg, captured;
  // Soft deployments: the True method's soft policy's exact return at the nodes (the best
  // the soft planner reaches at its τ) and V_star_avg − it.
  std::optional<double> soft_optimal_avg, soft_gap;
  bool simulated_headline = false;  // the row's J comes from the domain's simulator
  std::string reference;            // the exact CCS, or pointwise policy iteration (regret_reference.h)
  int ccs_entries = 0;              // 0: pointwise
  double ccs_epsilon = 0.0;
  double seconds = 0.0;  // of this report (the CCS is cached, its seconds not included)
};

struct RegretOptions {
  WorstRegretOptions worst;
  void Validate() const { worst.Validate(); }
};

// The report for the policy planned with θ (nullopt: the True method) and deployed with
// `evaluation`, over `quadrature`. `pw` is the spec it was built from (its support and
// density for the worst case and the exact integrals), or null when the nodes are the
// distribution (rdfl evaluate --w). nullopt for an LQR domain.
std::optional<RegretReport> EvaluateRegret(const DecisionDomain& domain,
                                           const std::optional<Eigen::VectorXd>& theta,
                                           const Quadrature& quadrature, const PwOptions* pw,
                                           const EvaluationOptions& evaluation,
                                           const RegretOptions& options = {});

// The deployed policy at w as the worst-case search sees it: its exact value vector in
// the true MDP and whether it is greedy (exposed for the tests). `warm_V` (may be null):
// the planner's start (PlanForDeployment); `planned_V` (may be null) receives the plan's
// soft values, the warm start of the next probe.
DeployedValue DeployedValueAt(const Domain& domain, const std::optional<Eigen::VectorXd>& theta,
                              const Preference& w, const EvaluationOptions& evaluation,
                              const Eigen::VectorXd* warm_V = nullptr, Eigen::VectorXd* planned_V = nullptr);

// The support of P(w) that `pw` describes (with `quadrature`'s nodes as its points).
RegretSupport SupportOf(const PwOptions* pw, const Quadrature& quadrature, int bases);

}  // namespace rdfl
