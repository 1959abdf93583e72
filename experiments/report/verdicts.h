#pragma once
// The paper's pattern as yes/no verdicts on one table setting (docs/reproducing.md,
// "Verdicts"), from paired-by-seed differences. Every "> 2 s.e." test also needs a
// practical effect: a difference of 1e-3 on returns of −20 can be many standard errors
// and still no gain anyone would act on.
#include <string>
#include <vector>

#include "experiments/report/aggregate.h"

namespace rdfl {

struct VerdictThresholds {
  // A difference counts as a gain only when mean > 2 s.e. AND mean >= min_effect_fraction ·
  // |DF's mean| of that quantity (J(avg) or J(w_train)).
  double min_effect_fraction = 0.01;
  // "RDF's J(w_train) within δ of DF's": δ = delta_fraction · |DF's mean J(w_train)|; the
  // paper's RDF gives up to 11% (Table 1, w_train 0.75: 12.4 -> 11.0) and calls it minimal.
  double delta_fraction = 0.10;
  void Validate() const;  // both fractions finite and in [0, 1]
};

// mean(d) > 2 s.e.(d) and mean(d) >= fraction · |reference|: a clear, practical gain.
bool ClearGain(const Stat& difference, double reference, double min_effect_fraction);

struct SettingVerdicts {
  Stat rdf_minus_df_avg, rdf_minus_df_train;  // paired by seed
  Stat mle_minus_df_train;                    // empty without MLE
  bool has_mle = false;
  double min_effect_avg = 0.0, min_effect_train = 0.0;  // the practical floors
  double delta = 0.0;
  bool df_best_train = false;     // no learned X with a clear gain over DF on J(w_train)
  bool rdf_best_avg = false;      // RDF's mean J(avg) >= DF's and MLE's
  bool rdf_above_df = false;      // RDF − DF on J(avg): a clear gain
  bool rdf_within_delta = false;  // mean(DF − RDF) on J(w_train) <= δ
};

// The verdicts of a setting: `rdf` and `df` from the group, `mle` may be null.
SettingVerdicts JudgeSetting(const MethodStats& rdf, const MethodStats& df, const MethodStats* mle,
                             const VerdictThresholds& thresholds);

// "**yes**"/"**no**" as the tables print a verdict.
std::string YesNo(bool verdict);

}  // namespace rdfl
