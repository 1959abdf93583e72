#include "experiments/method/pw_schedule.h"

#include <algorithm>
#include <cmath>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

constexpr EnumName<PwSchedule> kPwScheduleNames[] = {{PwSchedule::kFull, "full"},
                                                     {PwSchedule::kAggregated, "aggregated"},
                                                     {PwSchedule::kMultilevel, "multilevel"}};

PwSchedule ParsePwSchedule(const std::string& text) {
  return ParseEnum(text, kPwScheduleNames, "--pw-schedule", "schedule");
}
std::string ToString(PwSchedule schedule) { return EnumToString(schedule, kPwScheduleNames); }

int AggregatedOptions::FullSteps(int iterations) const {
  return std::max(1, static_cast<int>(std::ceil(full_tail_fraction * iterations)));
}

void AggregatedOptions::Validate() const {
  if (block_nodes < 1)
    throw InputError(Cat("AggregatedOptions: block_nodes must be >= 1 (got ", block_nodes, ")"));
  if (!(full_tail_fraction >= 0.0 && full_tail_fraction <= 1.0))
    throw InputError(Cat("AggregatedOptions: full_tail_fraction must be in [0, 1] (got ",
                         RoundTripText(full_tail_fraction), ")"));
}

int MultilevelOptions::PolishSteps(int iterations) const {
  if (iterations <= 0) return 0;
  return std::max(1, static_cast<int>(std::ceil(polish_fraction * iterations)));
}

void MultilevelOptions::Validate() const {
  if (coarse_nodes < 1)
    throw InputError(Cat("MultilevelOptions: coarse_nodes must be >= 1 (got ", coarse_nodes, ")"));
  if (!(polish_fraction >= 0.0 && polish_fraction <= 10.0))
    throw InputError(Cat("MultilevelOptions: polish_fraction must be in [0, 10] (got ",
                         RoundTripText(polish_fraction), ")"));
  if (!(polish_learning_rate_scale > 0.0 && polish_learning_rate_scale <= 1.0))
    throw InputError(Cat("MultilevelOptions: polish_learning_rate_scale must be in (0, 1] (got ",
                         RoundTripText(polish_learning_rate_scale), ")"));
}

int NodeCount(const std::vector<PreferenceTerm>& terms) {
  return static_cast<int>(
      std::count_if(terms.begin(), terms.end(), [](const PreferenceTerm& t) { return t.role != "train"; }));
}

std::vector<PreferenceTerm> CoarseTerms(const std::vector<PreferenceTerm>& terms, int coarse_nodes) {
  std::vector<PreferenceTerm> out, nodes;
  for (const PreferenceTerm& t : terms) (t.role == "train" ? out : nodes).push_back(t);
  const int n = static_cast<int>(nodes.size());
  if (coarse_nodes >= n) return terms;
  for (int g = 0; g < coarse_nodes; ++g) {
    // Group g holds nodes [n g / G, n (g + 1) / G): contiguous, sizes differing by at most 1.
    const int begin = n * g / coarse_nodes, end = n * (g + 1) / coarse_nodes;
    PreferenceTerm merged = nodes[begin];
    merged.weight = 0.0;
    merged.w.setZero();
    for (int i = begin; i < end; ++i) {
      merged.weight += nodes[i].weight;
      merged.w += nodes[i].weight * nodes[i].w;
    }
    merged.w /= merged.weight;  // a convex combination: still on the simplex
    out.push_back(std::move(merged));
  }
  return out;
}

AggregatedObjective::AggregatedObjective(const DecisionDomain& domain,
                                         const std::vector<PreferenceTerm>& terms,
                                         const ObjectiveOptions& options,
                                         const AggregatedOptions& aggregated) {
  aggregated.Validate();
  std::vector<PreferenceTerm> train, nodes;
  for (const PreferenceTerm& t : terms) (t.role == "train" ? train : nodes).push_back(t);
  if (!train.empty()) every_step_ = domain.MakeObjective(train, options);
  // Contiguous blocks: neighbouring nodes share a block, so the reuse path's chain of warm
  // starts (objective.h, ReuseOptions) still runs between close preferences.
  for (std::size_t b = 0; b < nodes.size(); b += aggregated.block_nodes) {
    const std::size_t end = std::min(nodes.size(), b + aggregated.block_nodes);
    Block block;
    block.objective = domain.MakeObjective({nodes.begin() + b, nodes.begin() + end}, options);
    blocks_.push_back(std::move(block));
  }
}

AggregatedObjective::~AggregatedObjective() = default;

ObjectiveValue AggregatedObjective::Evaluate(const Eigen::VectorXd& theta, bool refresh_all) {
  ObjectiveValue out;
  auto refresh = [&](Block& block) {
    ObjectiveValue v = block.objective->Evaluate(theta, true);
    block.value = v.value;
    block.gradient = std::move(v.gradient);
    out.profile.groups += v.profile.groups;
    out.health = v.health;
  };
  if (!blocks_.empty()) {
    const std::size_t turn = next_;
    next_ = (next_ + 1) % blocks_.size();
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      if (refresh_all || b == turn || blocks_[b].gradient.size() == 0) refresh(blocks_[b]);
  }
  // The sum in a fixed order (blocks in node order, then the training terms): each
  // objective is bit-identical for any thread count, and so is the sum.
  out.value = 0.0;
  out.gradient = Eigen::VectorXd::Zero(theta.size());
  for (const Block& block : blocks_) {
    out.value += block.value;
    out.gradient += block.gradient;
  }
  if (every_step_) {
    const ObjectiveValue v = every_step_->Evaluate(theta, true);
    out.value += v.value;
    out.gradient += v.gradient;
    out.profile.groups += v.profile.groups;
    if (blocks_.empty()) out.health = v.health;
  }
  return out;
}

}  // namespace rdfl
