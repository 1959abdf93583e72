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
#include "solvers/planner.h"

namespace rdfl {

enum class GradMode { kIft, kUnroll, kFd };
GradMode ParseGradMode(const std::string& text);  // "ift" | "unroll" | "fd"
std::string ToString(GradMode mode);

struct ObjectiveOptions {
  double tau = 0.0;  // 0: the domain's default temperature
  PlannerOptions planner;
  GradMode grad_mode = GradMode::kIft;
  int threads = 1;
  bool warm_start = true;  // start each term's planner from its previous solution
  void Validate() const;
};

struct PreferenceTerm {
  Preference w;
  double weight = 1.0;
  std::string role;  // "train" or "test", for output
};

// DF: the training preference alone.
std::vector<PreferenceTerm> DfTerms(const Preference& w_train);
// RDF: the quadrature of P(w) plus λ times the training preference (paper Eq 7/10).
std::vector<PreferenceTerm> RdfTerms(const Quadrature& quadrature, const Preference& w_train, double lambda);

// Health of one gradient evaluation; every field is reported in JSON outputs.
struct GradientHealth {
  int max_planner_iterations = 0;
  double max_planner_residual = 0.0;     // relative sup-norm residual of the fixed points
  double min_rcond = 1.0;                // smallest reciprocal condition estimate seen
  double max_adjoint_residual = 0.0;     // ‖Mᵀy − g‖∞ / max(1, ‖g‖∞) over terms
  int jet_passes = 0;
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
  struct Workspace;
  struct TermOutput;
  void SolveTerm(int t, const TransitionsD& P, const Eigen::VectorXd& theta, bool with_gradient,
                 const Eigen::MatrixXd* directions, Workspace& ws, TermOutput* out);

  const Domain& domain_;
  std::vector<PreferenceTerm> terms_;
  ObjectiveOptions options_;
  double tau_;
  SeedPlan plan_;
  std::vector<std::unique_ptr<Workspace>> workspaces_;  // one per thread
  std::vector<Eigen::VectorXd> warm_V_;                 // per term
};

}  // namespace rdfl
