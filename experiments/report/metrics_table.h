#pragma once
// The multi-objective metrics of a sweep as Markdown tables (DIR/plots/metrics.md, in
// the style of docs/results.md): per (w_train, P(w)) group and method, J(avg), EUM and
// (K <= 3) the hypervolume, mean ± standard deviation over seeds, and the group's
// hypervolume reference point.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/report/aggregate.h"

namespace rdfl {

std::string MetricsMarkdown(const std::map<GroupKey, std::vector<MethodStats>>& groups,
                            const std::vector<nlohmann::json>& rows);

}  // namespace rdfl
