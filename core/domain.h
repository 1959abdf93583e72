#pragma once
// A domain: the true environment, the reward bases, and the misspecified model class
// that rdfl learns. Everything a method needs to train and to be evaluated.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/domain_defaults.h"
#include "core/model_class.h"
#include "core/policy_kind.h"
#include "core/preference.h"
#include "core/problem.h"
#include "core/q_lift.h"
#include "core/transitions.h"

namespace rdfl {

// Not copyable and not movable: a domain's model may hold references into the domain
// (its grid), which a copy or a move would leave pointing at the old object. Domains
// live behind the registry's unique_ptr; test/domains/domain_lifetime_test.cc checks this.
class Domain {
 public:
  Domain() = default;
  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;
  Domain(Domain&&) = delete;
  Domain& operator=(Domain&&) = delete;
  virtual ~Domain() = default;

  virtual const Problem& problem() const = 0;
  virtual const ModelClass& model() const = 0;
  // The true MDP on the model's discretisation: the exact, deterministic P* that the
  // decision-focused gradient uses (math.md, last paragraph of "The true return").
  virtual const TransitionsD& true_transitions() const = 0;

  // The MDP of true_transitions(). By default it is the model's own discretisation
  // (problem()). A domain may instead give a finer true MDP (its own states, rewards and
  // start distribution, the same actions and reward bases) together with q_lift().
  virtual const Problem& true_problem() const { return problem(); }
  // How the planner's Q on the model's states is read at the true MDP's states:
  // Q_true(x, a) = Σ_s L(x, s) Q(s, a), L being (n_true × n_model) with rows summing to
  // one (e.g. multilinear interpolation weights). nullptr means the identity.
  virtual const QLift* q_lift() const { return nullptr; }
  // The domain's suggested settings. They must be valid for its number of reward bases K:
  // by default, and for every field a domain leaves at its K = 2 value, the engine's
  // defaults for K (DefaultsValidFor, core/domain_defaults.h).
  virtual DomainDefaults defaults() const { return DefaultsValidFor({}, problem().num_bases()); }

  // θ_MLE from transitions sampled in the true environment (paper Eq 2).
  virtual Eigen::VectorXd FitMle(std::uint64_t seed) const = 0;

  // The return of the policy planned with Q, deployed in the true environment's own
  // simulator under preference w, or nullopt when the domain has none; then the exact
  // evaluation in true_transitions() is the deployed return (experiments/). Q lives on
  // the model's states (n·m), or on the true MDP's states when `planned_on_truth` (the
  // True method plans in true_problem() itself).
  virtual std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w,
                                                PolicyKind kind, double tau, bool planned_on_truth) const;
};

}  // namespace rdfl
