#pragma once
// Training schedules for the P(w) integral of the RDF objective (paper Eq 7/10, issue 33).
//
//   full        every Adam step evaluates every quadrature node of P(w) afresh (the default).
//   aggregated  an incremental aggregated gradient (IAG, the cyclic form of SAG): the nodes are
//               cut into contiguous blocks of `block_nodes`; each step refreshes one block, in
//               turn, at the current θ and keeps every other block's last value and gradient;
//               the training terms (λ J_{w_train}) are refreshed every step. The first step
//               of a restart and its last `FullSteps` steps refresh every block, so a
//               restart starts and ends on the full rule's gradient. When every block is
//               refreshed the sum is the full rule's objective and gradient (up to summation
//               order; test/experiments/method/pw_schedule_test.cc).
//   multilevel  every restart runs its Adam steps on a coarse rule — the nodes of P(w) merged
//               into `coarse_nodes` contiguous groups, each group one preference at its
//               weighted centroid carrying the group's weight (exact for J_w linear in w
//               over a group) — plus the training terms, so a step costs 1 + coarse_nodes
//               solves against DF's 1. Each restart's θ is scored on the full rule; the best
//               is then polished on the full rule for `PolishSteps` Adam steps at
//               `polish_learning_rate_scale` × the learning rate (the steps shrink as the
//               rule is refined). With coarse_nodes ≥ the number of nodes the coarse rule
//               is the full rule and the polish is skipped: the schedule is `full`'s run.
// Whatever the schedule, Train scores every restart and the returned θ on the full rule.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "experiments/method/decision_domain.h"
#include "experiments/method/objective_terms.h"

namespace rdfl {

enum class PwSchedule { kFull, kAggregated, kMultilevel };
PwSchedule ParsePwSchedule(const std::string& text);  // "full" | "aggregated" | "multilevel"
std::string ToString(PwSchedule schedule);

struct AggregatedOptions {
  int block_nodes = 2;              // quadrature nodes refreshed per step
  double full_tail_fraction = 0.1;  // the share of a restart's last steps on the full gradient
  // Steps (of `iterations`) at the end of a restart that refresh every block: at least one.
  int FullSteps(int iterations) const;
  void Validate() const;  // InputError naming the field
};

struct MultilevelOptions {
  int coarse_nodes = 1;                     // P(w) groups of the coarse rule
  double polish_fraction = 0.2;             // full-rule polish steps, as a share of `iterations`
  double polish_learning_rate_scale = 0.2;  // the polish's learning rate over Adam's
  // Polish steps for `iterations` per restart: at least one (none when iterations is 0).
  int PolishSteps(int iterations) const;
  void Validate() const;  // InputError naming the field
};

// The coarse rule of `terms` (as RdfTerms builds them): the "train" terms unchanged, first;
// the other terms, in their order, cut into min(coarse_nodes, count) contiguous groups of
// near-equal size, each replaced by one term at Σ c_i w_i / Σ c_i with weight Σ c_i. With
// coarse_nodes ≥ the count, the terms themselves.
std::vector<PreferenceTerm> CoarseTerms(const std::vector<PreferenceTerm>& terms, int coarse_nodes);
// The number of non-"train" terms (the nodes of P(w)).
int NodeCount(const std::vector<PreferenceTerm>& terms);

class AggregatedObjective {
 public:
  // `terms` as RdfTerms builds them: the "train" terms are refreshed at every evaluation,
  // the others (the quadrature nodes, in their order) are blocked.
  AggregatedObjective(const DecisionDomain& domain, const std::vector<PreferenceTerm>& terms,
                      const ObjectiveOptions& options, const AggregatedOptions& aggregated);
  ~AggregatedObjective();

  // Refreshes the training terms and the next block in turn (every block with
  // `refresh_all`, and any block never evaluated yet) at θ, and returns the sum of every
  // block's last value and gradient with the training terms'. profile.groups counts the
  // preferences solved by this call; health is the last refreshed block's.
  ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool refresh_all);
  int blocks() const { return static_cast<int>(blocks_.size()); }

 private:
  struct Block {
    std::unique_ptr<TrainingObjective> objective;
    double value = 0.0;
    Eigen::VectorXd gradient;  // empty until the first refresh
  };
  std::vector<Block> blocks_;
  std::unique_ptr<TrainingObjective> every_step_;  // the training terms; none with λ = 0
  std::size_t next_ = 0;                           // the block the next step refreshes
};

}  // namespace rdfl
