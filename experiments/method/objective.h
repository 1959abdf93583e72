#pragma once
// The decision-focused objectives and their θ-gradients.
//
//   J_w(θ)       = true return (in P*) of the soft policy planned with P_θ under R_w
//   DF:  J_DF    = J_{w_train}                                        (paper Eq 3)
//   RDF: J_RDF   = Σ_{w∈W} c_w J_w + λ J_{w_train}                   (paper Eq 7, 10)
//
// Each term is a weighted preference; the objective solves every term's fixed point
// (in parallel over terms, results reduced in term order, so any thread count gives
// bit-identical numbers), evaluates its policy in P*, solves its adjoint, and then
// contracts the accumulated adjoint outer products with ∂P_θ/∂θ in one set of Jet
// passes (autodiff/implicit_gradient.h).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "autodiff/seeding.h"
#include "core/domain.h"
#include "experiments/method/objective_terms.h"
#include "solvers/planner.h"
#include "solvers/state_system.h"
#include "solvers/system_solver.h"

namespace rdfl {

// Health of one gradient evaluation; every field is reported in JSON outputs.
struct GradientHealth {
  int max_planner_iterations = 0;
  double max_planner_residual = 0.0;  // relative sup-norm residual of the fixed points
  double min_rcond = 1.0;             // smallest reciprocal condition estimate seen
  double max_adjoint_residual = 0.0;  // ‖Mᵀy − g‖∞ / max(1, ‖g‖∞) over terms
  int jet_passes = 0;
  // Catastrophic cancellation, which a small residual does not reveal:
  //  adjoint: ‖Mᵀy − g‖∞ / ‖g‖∞ (relative to g however small g is: with τ huge, g is
  //  O(1/τ) and max(1, ‖g‖) hid any error) and the size of the terms that cancel in
  //  Mᵀy = y − γΠᵀPᵀy against g, (‖y‖∞ + γ‖ΠᵀPᵀy‖∞) / ‖g‖∞;
  //  values: ‖V‖∞ over the spread max V − min V, the factor by which Σ_e z_e ∂P_e/∂θ
  //  (z_e = y_s V_s') amplifies rounding when V is a large common offset (τ log m).
  double max_adjoint_relative_residual = 0.0;
  double max_adjoint_cancellation = 1.0;
  double max_value_offset = 1.0;
  // Conditioning of the systems actually solved (issue 31): the largest estimate of
  // κ₁(A) = ‖A‖₁ ‖A⁻¹‖₁ (Hager–Higham, through the lane's own solver) over the planner's
  // A = I − γ Π P_θ and the evaluation's A* = I − γ Π P*, and which system that was.
  // Rounding in the fixed point, the policy evaluation and the adjoint is amplified by it
  // (docs/math.md, "How accurate is a gradient").
  double max_condition = 1.0;
  std::string condition_where;
  // ‖V*‖∞ / τ: an error δ in V* moves π by δ/τ, so the fixed point's error counts in τ units.
  double max_value_over_tau = 0.0;
  // Saturation: the share of the gradient's weight Σ_s ρ(s) (1 − max_a π(a|s)) max_a |A(s,a)|
  // carried by states where 1 − max_a π is below rounding, each counted min(1, ε / (1 − max π));
  // a nearly greedy policy's gradient is e^(−ΔQ/τ)-small and has no certified digit there.
  double saturation = 0.0;
  // The estimate of the gradient's relative error (docs/math.md, "How accurate is a
  // gradient"; measured against a 50-digit reference in test/experiments/method/health_bound_test.cc):
  //   adjoint residual + ε max(cancellation, offset)
  //   + (ε + planner residual) κ max(offset, ‖V‖/τ) + saturation, capped at 1.
  double EstimatedRelativeError() const;
  static constexpr double kMaxRelativeError = 1e-6;  // above it the gradient is unhealthy
  bool PrecisionOk() const { return EstimatedRelativeError() <= kMaxRelativeError; }
  // When !PrecisionOk(): what limits the precision (the saturated policy and --tau, or the
  // system, γ and κ and the values' offset); "" otherwise. The gradient is still returned:
  // its estimate bounds its error (test/experiments/method/health_bound_test.cc), and a refusal would stop
  // training at points where the gradient is merely small (w = 0, nearly constant V).
  std::string precision_cause;
};

// Where the time of one evaluation went (seconds summed over terms and threads, so
// with threads > 1 they may add up to more than wall_seconds) and how much work it was.
struct ObjectiveProfile {
  double wall_seconds = 0.0;
  double build_seconds = 0.0;       // P_θ = model.Evaluate(θ) and its validation
  double plan_seconds = 0.0;        // Newton, including its factorisations and solves
  double evaluation_seconds = 0.0;  // policy evaluation in P*, including its linear algebra
  double adjoint_seconds = 0.0;     // ∂J/∂Q and the adjoint solve
  double jet_seconds = 0.0;         // accumulation of z and the Jet passes through P_θ
  int groups = 0;                   // distinct preferences solved
  int newton_iterations = 0;
  // The linear algebra of all phases above (its times are inside theirs): factorisations,
  // direct and GMRES solves, ILU(0)s, fallbacks; lu_nnz is the largest factorisation's fill.
  SolveStats solves;
  void Add(const ObjectiveProfile& other);  // sums (wall_seconds excepted)
};

struct TermValue {
  double J = 0.0;  // soft-policy true return of this term's preference
  PlannerHealth planner;
};

struct ObjectiveValue {
  double value = 0.0;
  Eigen::VectorXd gradient;  // empty unless requested
  // ∂J/∂P on P_θ's pattern (pattern order): z_e = Σ_g γ c_g y_g[row e] V*_g[col e] of
  // docs/architecture.md step 3, the cotangent the model class's ∂P/∂θ is contracted
  // with. Filled with the IFT gradient only (empty otherwise). The rewards are not
  // modelled (fixed bases), so there is no ∂J/∂r.
  std::vector<double> transition_gradient;
  std::vector<TermValue> terms;
  GradientHealth health;
  ObjectiveProfile profile;
};

class DecisionObjective {
 public:
  DecisionObjective(const Domain& domain, std::vector<PreferenceTerm> terms, ObjectiveOptions options);
  ~DecisionObjective();

  // With `directions` (p × k), `gradient` holds the k directional derivatives ∇J·d
  // instead of ∇J: the unrolled and finite-difference modes then cost k, not p, passes.
  ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool with_gradient,
                          const Eigen::MatrixXd* directions = nullptr);
  double tau() const { return tau_; }
  const std::vector<PreferenceTerm>& terms() const { return terms_; }

 private:
  struct GroupOutput;
  struct Memory;
  struct Lane;
  // The neighbouring preferences' outputs along a chain (reuse path) and the secant
  // step α of the prediction from them; none on the plain path.
  struct Neighbours {
    const GroupOutput* first = nullptr;
    const GroupOutput* second = nullptr;
    double alpha = 0.0;
  };
  // Refuses (NumericalError) an adjoint whose error is large against the whole
  // objective's adjoint right-hand side, and records the health's precision fields.
  void CheckAdjointPrecision(const std::vector<GroupOutput>& outs, GradientHealth* health) const;
  // Sets health->precision_cause when the estimated error is above kMaxRelativeError.
  void ExplainPrecision(GradientHealth* health) const;
  // The one pipeline of a group of equal preferences: rewards, warm start, plan, lift,
  // π, evaluation in P*, rcond, then the gradient per mode (experiments/method/objective.cc).
  void SolveGroup(int g, const TransitionsD& P, const Eigen::VectorXd& theta, bool with_gradient,
                  const Eigen::MatrixXd* directions, Lane& lane, const Neighbours& near, GroupOutput* out);
  // The reuse path: solves the groups of chain c in order on the chain's lane.
  void SolveChain(int c, const TransitionsD& P, const Eigen::VectorXd& theta, bool with_gradient,
                  const Eigen::MatrixXd* directions, std::vector<GroupOutput>* outs);
  bool UsesReuse() const;  // reuse on, and Newton (value iteration takes the plain path)

  const Domain& domain_;
  std::vector<PreferenceTerm> terms_;
  ObjectiveOptions options_;
  double tau_;
  SeedPlan plan_;
  // Groups (reuse: distinct preferences; plain: one per term), each group's terms, and
  // (reuse) the chains of groups. Built once, by GroupTerms and ContiguousPieces.
  std::vector<int> group_of_term_;
  std::vector<std::vector<int>> group_terms_;
  std::vector<std::vector<int>> chain_groups_;
  std::vector<Memory> previous_;                             // per group: the solution at the previous θ
  std::vector<std::unique_ptr<Lane>> lanes_;                 // one per chain (reuse) or per thread (plain)
  std::unique_ptr<StateSystem> model_system_, true_system_;  // A's pattern for P_θ and for P*
};

}  // namespace rdfl
