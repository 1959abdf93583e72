#include "experiments/method/objective_terms.h"

#include <cmath>
#include <stdexcept>

#include "core/enum_names.h"
#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

constexpr EnumName<GradMode> kGradModeNames[] = {
    {GradMode::kIft, "ift"}, {GradMode::kUnroll, "unroll"}, {GradMode::kFd, "fd"}};

GradMode ParseGradMode(const std::string& text) {
  return ParseEnum(text, kGradModeNames, "--grad-mode", "mode");
}
std::string ToString(GradMode mode) { return EnumToString(mode, kGradModeNames); }

void ObjectiveOptions::ValidateTau(double tau) {
  if (!(tau >= kMinTau && tau <= kMaxTau))
    throw InputError(Cat("--tau: must be in [", kMinTau, ", ", kMaxTau, "] (got ", RoundTripText(tau), ")"));
}

void ObjectiveOptions::Validate() const {
  // 0: the domain's τ (the flag left out). The library takes any τ > 0 (tests probe τ far
  // beyond the flag's range); --tau itself is held to [kMinTau, kMaxTau] by ValidateTau,
  // which its setting calls (experiments/method/solver_settings.cc).
  if (!(tau >= 0.0 && std::isfinite(tau)))
    throw InputError(Cat("--tau: must be in [", kMinTau, ", ", kMaxTau, "] (got ", RoundTripText(tau), ")"));
  if (threads < 1 || threads > 1024)
    throw InputError(Cat("--threads: must be in [1, 1024] (got ", threads, ")"));
  const int max_it = ReuseOptions::kMaxIterations;
  if (reuse.chains < 1 || reuse.chains > ReuseOptions::kMaxChains)
    throw InputError(
        Cat("--chains: must be in [1, ", ReuseOptions::kMaxChains, "] (got ", reuse.chains, ")"));
  const double lo = ReuseOptions::kMinKrylovTolerance, hi = ReuseOptions::kMaxKrylovTolerance;
  if (!(reuse.krylov.tolerance >= lo && reuse.krylov.tolerance <= hi))
    throw InputError(Cat("--krylov-tolerance: must be in [", lo, ", ", hi, "] (got ",
                         RoundTripText(reuse.krylov.tolerance), ")"));
  if (reuse.krylov.max_iterations < 0 || reuse.krylov.max_iterations > max_it)
    throw InputError(Cat("--krylov-iterations: must be in [0, ", max_it, "] (0: always factorise) (got ",
                         reuse.krylov.max_iterations, ")"));
  if (reuse.ilu_krylov.max_iterations < 1 || reuse.ilu_krylov.max_iterations > max_it)
    throw InputError(
        Cat("--ilu-iterations: must be in [1, ", max_it, "] (got ", reuse.ilu_krylov.max_iterations, ")"));
  if (reuse.refresh_after < 0 || reuse.refresh_after > max_it)
    throw InputError(Cat("--refresh-after: must be in [0, ", max_it, "] (got ", reuse.refresh_after, ")"));
  // No flags: only a library caller can set these.
  if (reuse.krylov.restart < 1 || reuse.ilu_krylov.restart < 1)
    throw InputError("ReuseOptions: krylov.restart and ilu_krylov.restart must be >= 1");
  planner.Validate();
}

std::vector<PreferenceTerm> DfTerms(const Preference& w_train) { return {{w_train, 1.0, "train"}}; }

void ValidateLambda(double lambda) {
  if (!(lambda >= 0.0 && lambda <= kMaxLambda))
    throw InputError(Cat("--lambda: must be in [0, ", kMaxLambda, "] (got ", RoundTripText(lambda), ")"));
}

std::vector<PreferenceTerm> RdfTerms(const Quadrature& q, const Preference& w_train, double lambda) {
  ValidateLambda(lambda);
  std::vector<PreferenceTerm> terms;
  for (std::size_t i = 0; i < q.points.size(); ++i) terms.push_back({q.points[i], q.weights[i], "test"});
  if (lambda > 0.0) terms.push_back({w_train, lambda, "train"});
  return terms;
}

ObjectiveKind ParseObjectiveKind(const std::string& text, const std::string& flag) {
  return ParseEnum(text, kObjectiveKindNames, flag, "objective");
}
std::string ToString(ObjectiveKind kind) { return EnumToString(kind, kObjectiveKindNames); }

std::vector<PreferenceTerm> MakeTerms(ObjectiveKind kind, const Preference& w_train,
                                      const Quadrature& quadrature, double lambda) {
  switch (kind) {
    case ObjectiveKind::kDf:
      return DfTerms(w_train);
    case ObjectiveKind::kRdf:
      return RdfTerms(quadrature, w_train, lambda);
  }
  throw std::logic_error("MakeTerms: unknown ObjectiveKind");
}

std::vector<PreferenceTerm> MakeTerms(ObjectiveKind kind, const Preference& w_train,
                                      const std::function<Quadrature()>& quadrature,
                                      const std::function<double()>& lambda) {
  if (kind == ObjectiveKind::kDf) return MakeTerms(kind, w_train, Quadrature{}, 0.0);
  const double checked_lambda = lambda();  // a bad λ is reported before a bad P(w), as it always was
  return MakeTerms(kind, w_train, quadrature(), checked_lambda);
}

}  // namespace rdfl
