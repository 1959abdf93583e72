#include "experiments/report/verdicts.h"

#include <cmath>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

void VerdictThresholds::Validate() const {
  const auto check = [](double x, const char* name) {
    if (!(x >= 0.0 && x <= 1.0))
      throw InputError(Cat(name, ": must be in [0, 1] (got ", RoundTripText(x), ")"));
  };
  check(min_effect_fraction, "minimum effect fraction");
  check(delta_fraction, "δ fraction");
}

bool ClearGain(const Stat& difference, double reference, double min_effect_fraction) {
  const double mean = difference.mean();
  return mean > 2.0 * difference.stderror() && mean >= min_effect_fraction * std::abs(reference);
}

SettingVerdicts JudgeSetting(const MethodStats& rdf, const MethodStats& df, const MethodStats* mle,
                             const VerdictThresholds& t) {
  t.Validate();
  SettingVerdicts v;
  v.rdf_minus_df_avg = PairedDifference(rdf, df, &MethodStats::J_avg);
  v.rdf_minus_df_train = PairedDifference(rdf, df, &MethodStats::J_train);
  v.has_mle = mle != nullptr;
  if (mle) v.mle_minus_df_train = PairedDifference(*mle, df, &MethodStats::J_train);
  const double df_train = df.J_train.mean(), df_avg = df.J_avg.mean();
  v.min_effect_avg = t.min_effect_fraction * std::abs(df_avg);
  v.min_effect_train = t.min_effect_fraction * std::abs(df_train);
  // DF is best or tied on J(w_train) when no other learned model has a clear gain over it.
  v.df_best_train = !ClearGain(v.rdf_minus_df_train, df_train, t.min_effect_fraction) &&
                    !(mle && ClearGain(v.mle_minus_df_train, df_train, t.min_effect_fraction));
  v.rdf_best_avg = rdf.J_avg.mean() >= df_avg && (!mle || rdf.J_avg.mean() >= mle->J_avg.mean());
  v.rdf_above_df = ClearGain(v.rdf_minus_df_avg, df_avg, t.min_effect_fraction);
  v.delta = t.delta_fraction * std::abs(df_train);
  v.rdf_within_delta = -v.rdf_minus_df_train.mean() <= v.delta;
  return v;
}

std::string YesNo(bool verdict) { return verdict ? "**yes**" : "**no**"; }

}  // namespace rdfl
