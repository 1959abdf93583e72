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
#include "core/pw_spec.h"
#include "solvers/gmres.h"
#include "solvers/planner.h"
#include "solvers/state_system.h"
#include "solvers/system_solver.h"

namespace rdfl {

enum class GradMode { kIft, kUnroll, kFd };
GradMode ParseGradMode(const std::string& text);  // "ift" | "unroll" | "fd"
std::string ToString(GradMode mode);

// How the terms share work (docs/performance.md). Both paths run the same group pipeline
// (objective.cc: plan, lift, evaluate, adjoint) on SystemSolvers (solvers/system_solver.h).
// Off, every term is its own group, planned from its own warm start on direct solvers that
// factorise every Newton Jacobian and policy-evaluation matrix (the straightforward path
// the equivalence test compares against). On, preferences within 1e-12 of each other (sup
// norm) are one group, solved once; the groups are ordered along a chain (lexicographic in
// w) cut into `chains` contiguous pieces; along a piece each preference starts Newton from
// its neighbours' V* (a secant prediction) and solves every system by GMRES on the piece's
// iterative solvers, factorising only when GMRES misses its budget. The pieces are fixed
// by the term list, not by the thread count, so any --threads gives bit-identical results.
struct ReuseOptions {
  bool enabled = true;
  int chains = 2;
  // Tolerance 1e-13 for V^π, ρ and the adjoint (Newton steps use forcing terms); a
  // GMRES budget of 12 iterations, then the system is factorised (≈ 25–75 iterations' cost).
  GmresOptions krylov{1e-13, 12, 30};
  int refresh_after = 10;  // GMRES iterations after which the system becomes the new reference
  // kIlu0: every system preconditioned by its own ILU(0), up to `ilu_krylov`'s budget
  // (then factorised); no reference LU, so a solve is O(n) (solvers/system_solver.h).
  // Applies to discounted systems (γ < 1); with γ = 1 the systems keep kNearbyLu.
  Preconditioning preconditioning = Preconditioning::kIlu0;
  GmresOptions ilu_krylov{1e-13, 300, 60};
  // The ranges ObjectiveOptions::Validate accepts (--chains, --krylov-tolerance, budgets).
  static constexpr int kMaxChains = 4096, kMaxIterations = 10000;
  static constexpr double kMinKrylovTolerance = 1e-15, kMaxKrylovTolerance = 1e-6;
};

struct ObjectiveOptions {
  double tau = 0.0;  // 0: the domain's default temperature
  PlannerOptions planner;
  GradMode grad_mode = GradMode::kIft;
  int threads = 1;
  // Start each term from its solution at the previous θ (and, with reuse, keep the
  // reference factorisations of the previous θ as preconditioners).
  bool warm_start = true;
  ReuseOptions reuse;
  // τ's range, where the numerics hold (docs/cli.md, "Flag ranges"): above kMaxTau the
  // soft values are dominated by τ·log m and the gradient loses its digits to
  // cancellation (gradcheck --tau 1e170 was wrong by 3x); below kMinTau the soft-max is a
  // hard max and its derivatives overflow.
  static constexpr double kMinTau = 1e-3, kMaxTau = 1e3;
  // The check of a τ given as --tau (0, the "domain's τ" marker, is refused: --tau 0 must
  // not silently mean the default). InputError naming --tau and the range. Validate()
  // itself accepts any finite τ >= 0, for library callers that probe beyond the range.
  static void ValidateTau(double tau);
  // The one check of every field (and of `planner`'s); InputError naming the flag
  // (experiments/solver_settings.h) and the accepted range.
  void Validate() const;
};

struct PreferenceTerm {
  Preference w;
  double weight = 1.0;
  std::string role;  // "train" or "test", for output
};

// DF: the training preference alone.
std::vector<PreferenceTerm> DfTerms(const Preference& w_train);
// λ's range: J_avg + λ·J_train beyond kMaxLambda loses J_avg's digits. ValidateLambda is
// the one check of λ (InputError naming --lambda and the range), wherever λ comes from.
constexpr double kMaxLambda = 1e6;
void ValidateLambda(double lambda);
// RDF: the quadrature of P(w) plus λ times the training preference (paper Eq 7/10).
std::vector<PreferenceTerm> RdfTerms(const Quadrature& quadrature, const Preference& w_train, double lambda);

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
  // ε times the largest amplification above, plus the adjoint's relative residual: an
  // estimate of the gradient's relative error from cancellation alone.
  double EstimatedRelativeError() const;
  static constexpr double kMaxRelativeError = 1e-6;  // above it the gradient is unhealthy
  bool PrecisionOk() const { return EstimatedRelativeError() <= kMaxRelativeError; }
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
  double factorize_seconds = 0.0;   // all sparse LU factorisations (inside the phases above)
  double solve_seconds = 0.0;       // all triangular and Krylov solves (inside the phases above)
  int groups = 0;                   // distinct preferences solved
  int newton_iterations = 0;
  int factorizations = 0;
  int ilu_factorizations = 0;  // ILU(0) preconditioners built (--preconditioner ilu0)
  int symbolic_factorizations = 0;
  int direct_solves = 0;
  int krylov_solves = 0;
  int krylov_iterations = 0;
  int krylov_fallbacks = 0;
  long long lu_nnz = 0;  // fill of the largest factorisation seen (L + U)
};

struct TermValue {
  double J = 0.0;  // soft-policy true return of this term's preference
  PlannerHealth planner;
};

struct ObjectiveValue {
  double value = 0.0;
  Eigen::VectorXd gradient;  // empty unless requested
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
  // The one pipeline of a group of equal preferences: rewards, warm start, plan, lift,
  // π, evaluation in P*, rcond, then the gradient per mode (experiments/objective.cc).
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
