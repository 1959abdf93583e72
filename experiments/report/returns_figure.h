#pragma once
// The deployed return against the test preference w (K = 2), per method: mean over seeds
// with a ± s.e. band, the training P(w), every `--eval-pw` region and w_train marked on
// the w axis. `rdfl plot` and `rdfl reproduce` (Figs 2, 4, 8) draw it with this one
// function, so both look alike.
#include <string>
#include <utility>
#include <vector>

#include "experiments/report/aggregate.h"
#include "experiments/report/gnuplot.h"

namespace rdfl {

// The intervals of w a K = 2 P(w) spec covers, one per term ("uniform:0.5:0.6+beta:2:2:0.8:1"
// gives [0.5, 0.6] and [0.8, 1]; a points term the span of its points); empty for specs
// of the simplex.
std::vector<std::pair<double, double>> PwIntervals(const std::string& spec);

// The regions to mark: the training P(w) `pw`, each of `eval_pws`, and w_train.
std::vector<Region> PreferenceRegions(const std::string& pw, const std::vector<std::string>& eval_pws,
                                      const std::string& w_train_json);

// The figure for `methods` (all of one group; K = 2). `title` is the first line of the
// title; the second says what the band is.
Plot ReturnsVsW(const std::vector<const MethodStats*>& methods, const GroupKey& key,
                const std::string& title);

// The largest number of seeds behind any method's numbers (for captions).
int SeedCount(const std::vector<const MethodStats*>& methods);

}  // namespace rdfl
