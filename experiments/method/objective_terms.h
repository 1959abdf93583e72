#pragma once
// The options of the decision-focused objectives (experiments/method/objective.h, and the LQR
// family's experiments/method/lqr_objective.h) and their preference terms: what a caller sets,
// each field's one check naming its flag, and the DF / RDF term lists (paper Eq 3, 7, 10).
#include <functional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/preference.h"
#include "core/pw_spec.h"
#include "solvers/gmres.h"
#include "solvers/planner.h"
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
  // The IFT gradient's last step zᵀ ∂P/∂θ by the model class's own vector–Jacobian
  // product when it has one (ModelClass::VectorJacobianProduct); false: by Jet passes
  // whatever the model offers (gradcheck compares the two routes).
  bool model_vjp = true;
  // τ's range, where the numerics hold (docs/cli.md, "Flag ranges"): above kMaxTau the
  // soft values are dominated by τ·log m and the gradient loses its digits to
  // cancellation; below kMinTau the soft-max is a hard max and its derivatives overflow.
  static constexpr double kMinTau = 1e-3, kMaxTau = 1e3;
  // The check of a τ given as --tau (0, the "domain's τ" marker, is refused: --tau 0 must
  // not silently mean the default). InputError naming --tau and the range. Validate()
  // itself accepts any finite τ >= 0, for library callers that probe beyond the range.
  static void ValidateTau(double tau);
  // The one check of every field (and of `planner`'s); InputError naming the flag
  // (experiments/method/solver_settings.h) and the accepted range.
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

// The two decision-focused objectives: DF (the training preference alone, paper Eq 3) and
// RDF (Eq 7/10). The one table of their names, for the parser, ToString and the loops
// over both kinds (rdfl bench).
enum class ObjectiveKind { kDf, kRdf };
inline constexpr EnumName<ObjectiveKind> kObjectiveKindNames[] = {{ObjectiveKind::kDf, "df"},
                                                                  {ObjectiveKind::kRdf, "rdf"}};
// "df" | "rdf"; otherwise InputError "FLAG: unknown objective 'x' (accepted: df, rdf)".
ObjectiveKind ParseObjectiveKind(const std::string& text, const std::string& flag);
std::string ToString(ObjectiveKind kind);

// The one map from an objective kind to its preference terms: DfTerms(w_train), or
// RdfTerms(quadrature, w_train, lambda) (which checks λ). DF reads neither the
// quadrature nor λ.
std::vector<PreferenceTerm> MakeTerms(ObjectiveKind kind, const Preference& w_train,
                                      const Quadrature& quadrature, double lambda);
// The same with P(w)'s quadrature and λ built on demand, for settings given as text: they
// are resolved (and their flags checked) only for RDF, so a DF objective ignores them.
std::vector<PreferenceTerm> MakeTerms(ObjectiveKind kind, const Preference& w_train,
                                      const std::function<Quadrature()>& quadrature,
                                      const std::function<double()>& lambda);

}  // namespace rdfl
