#include "domains/common/mle.h"

#include <cmath>

#include "autodiff/model_vjp.h"
#include "autodiff/seeding.h"
#include "core/error.h"

namespace rdfl {

Eigen::VectorXd FitExpectedCountsMle(const ModelClass& model, const TransitionsD& truth, std::uint64_t seed) {
  if (truth.pattern.get() != model.pattern().get())
    throw InputError("MLE: the expected counts need the truth on the model's own pattern");
  std::vector<double> counts(truth.values.size());
  for (std::size_t e = 0; e < counts.size(); ++e) counts[e] = 100.0 * truth.values[e];
  AdamOptions adam;
  adam.iterations = 200;
  adam.learning_rate = 0.05;
  return FitCountsMle(model, counts, adam, seed);
}

Eigen::VectorXd FitCountsMle(const ModelClass& model, const std::vector<double>& counts,
                             const AdamOptions& options, std::uint64_t seed) {
  const SeedPlan plan(model);
  const auto pattern = model.pattern();
  if (static_cast<int>(counts.size()) != pattern->nnz())
    throw InputError(Cat("MLE: ", counts.size(), " counts for a pattern of ", pattern->nnz(), " entries"));
  double total = 0.0;
  for (double c : counts) total += c;
  if (!(total > 0.0)) throw InputError("MLE: no transitions were sampled");
  auto objective = [&](const Eigen::VectorXd& theta) {
    const TransitionsD P = model.Evaluate(theta);
    ValueAndGradient vg;
    std::vector<double> z(counts.size(), 0.0);
    for (std::size_t e = 0; e < counts.size(); ++e) {
      if (counts[e] == 0.0) continue;
      vg.value += counts[e] * std::log(P.values[e]) / total;
      z[e] = counts[e] / (P.values[e] * total);
    }
    vg.gradient = TransitionVjp(model, plan, theta, z, true);
    return vg;
  };
  return MaximizeAdam(objective, SeededStart(model, seed), model.lower_bounds(), model.upper_bounds(),
                      options, "MLE fit")
      .theta;
}

}  // namespace rdfl
