#pragma once
// Where the planner family is chosen, once. The methods (experiments/method/training.h: MLE, DF,
// RDF in both forms, True, Adam, restarts, --anneal-tau), the deployed evaluation, the
// commands and the sweep runner see a domain only through this interface; a tabular
// domain (core/domain.h, the soft-Bellman planner) and an LQR domain (core/lqr_domain.h,
// soft LQR) each implement it once (decision_domain_tabular.cc, decision_domain_lqr.cc).
// Adding a family is one more implementation, never a second copy of training code.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/domain_config.h"
#include "core/lqr_domain.h"
#include "experiments/method/deployment.h"
#include "experiments/method/objective.h"

namespace rdfl {

// Σ_terms weight · J_w(θ) and its θ-gradient, for a fixed term list (DecisionObjective
// or LqrObjective behind it). Not thread-safe: an objective keeps warm starts.
class TrainingObjective {
 public:
  virtual ~TrainingObjective() = default;
  virtual ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool with_gradient) = 0;
};

class DecisionDomain {
 public:
  virtual ~DecisionDomain() = default;

  virtual DomainFamily family() const = 0;
  virtual int num_bases() const = 0;
  // The reward bases' names, K of them (a domain's own words, for figure labels and
  // output), or empty when an LQR setting names none.
  virtual std::vector<std::string> basis_names() const = 0;
  virtual double default_tau() const = 0;  // the objective's τ when --tau is not given
  virtual double gamma() const = 0;
  virtual DomainDefaults defaults() const = 0;

  // The model class's parameter box and names.
  virtual int num_params() const = 0;
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  virtual Eigen::VectorXd default_theta() const = 0;
  virtual std::vector<std::string> param_names() const = 0;
  // InputError naming `what` if θ has the wrong size, is not finite or leaves the box.
  virtual void CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const = 0;
  // Restart 0's start: the default θ jittered by ±5% of the box, from the seed.
  virtual Eigen::VectorXd SeededStart(std::uint64_t seed) const = 0;

  virtual Eigen::VectorXd FitMle(std::uint64_t seed) const = 0;
  // Whether the True method has a model to plan with (an LQR domain whose truth is a
  // nonlinear simulator has none: the linear planner cannot plan in it).
  virtual bool has_true_model() const = 0;
  // Refuses (InputError, one line naming them) options that do not apply to this family.
  virtual void CheckApplicable(const ObjectiveOptions& options) const = 0;
  virtual std::unique_ptr<TrainingObjective> MakeObjective(std::vector<PreferenceTerm> terms,
                                                           const ObjectiveOptions& options) const = 0;
  // The return, deployed in the truth, of the policy planned with model(θ) (or with the
  // truth itself when θ is nullopt: the True method) under preference w.
  virtual double DeployedReturn(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                                const EvaluationOptions& options) const = 0;
  // The same deployed policy's return under each reward basis alone (w·V = DeployedReturn;
  // experiments/method/basis_returns.h), for the multi-objective metrics of sweep rows.
  virtual Eigen::VectorXd DeployedBasisReturns(const std::optional<Eigen::VectorXd>& theta,
                                               const Preference& w,
                                               const EvaluationOptions& options) const = 0;

  // The family's own domain object, or null for the other family (features that exist
  // for one family only: --pw-tolerance's error estimate, export, the tabular gradcheck).
  virtual const Domain* tabular() const { return nullptr; }
  virtual const LqrDomain* lqr() const { return nullptr; }
};

// Views of a domain that the caller keeps alive.
std::unique_ptr<DecisionDomain> ViewDecisionDomain(const Domain& domain);
std::unique_ptr<DecisionDomain> ViewDecisionDomain(const LqrDomain& domain);
// Builds the registered domain `name` of either family and owns it.
std::unique_ptr<DecisionDomain> CreateDecisionDomain(const std::string& name,
                                                     const DomainConfig& config = {});

DeployedEvaluation EvaluateDeployed(const DecisionDomain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options);

}  // namespace rdfl
