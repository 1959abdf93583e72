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
// Whatever the schedule, Train scores every restart and the returned θ on the full rule.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "experiments/method/decision_domain.h"
#include "experiments/method/objective_terms.h"

namespace rdfl {

enum class PwSchedule { kFull, kAggregated };
PwSchedule ParsePwSchedule(const std::string& text);  // "full" | "aggregated"
std::string ToString(PwSchedule schedule);

struct AggregatedOptions {
  int block_nodes = 2;              // quadrature nodes refreshed per step
  double full_tail_fraction = 0.1;  // the share of a restart's last steps on the full gradient
  // Steps (of `iterations`) at the end of a restart that refresh every block: at least one.
  int FullSteps(int iterations) const;
  void Validate() const;  // InputError naming the field
};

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
