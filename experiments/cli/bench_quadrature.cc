#include "experiments/cli/bench_quadrature.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/parse.h"
#include "core/stopwatch.h"
#include "experiments/method/quadrature_error.h"

namespace rdfl::cli {

namespace {

nlohmann::json EstimateJson(double estimate) {
  return std::isfinite(estimate) ? nlohmann::json(estimate) : nlohmann::json("unresolved");
}

// Σ nodes of a fixed rule's ladder at n, 2n − 1 and 4n − 3, and its E(n).
struct LadderEstimate {
  QuadratureErrorEstimate estimate;
  int solves = 0;
};

LadderEstimate EstimateByLadder(const Domain& domain, const PwOptions& pw, const Preference& w_train,
                                const Eigen::VectorXd& theta, const ObjectiveOptions& objective) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int next = NextLadderPoints(pw.points), finest = NextLadderPoints(next);
  if (finest > kMaxHighOrderPoints) return {{kInf, kInf}, 0};
  const QuadratureTerm a = EvaluateQuadratureTerm(domain, pw, pw.points, w_train, theta, objective);
  const QuadratureTerm b = EvaluateQuadratureTerm(domain, pw, next, w_train, theta, objective);
  const QuadratureTerm c = EvaluateQuadratureTerm(domain, pw, finest, w_train, theta, objective);
  return {EstimateFromLadder(a, b, c), a.nodes + b.nodes + c.nodes};
}

}  // namespace

void BenchQuadratureOptions::Validate(const PwOptions& pw) const {
  if (tolerance && !(*tolerance > 0.0 && *tolerance < 1.0))
    throw InputError(Cat("--pw-tolerance: must be in (0, 1) (got ", RoundTripText(*tolerance), ")"));
  if (reference_pieces && (*reference_pieces < 1 || *reference_pieces > kMaxAdaptivePieces * 4))
    throw InputError(Cat("--pw-reference: must be in [1, ", kMaxAdaptivePieces * 4, "] pieces (got ",
                         *reference_pieces, ")"));
  if ((tolerance || reference_pieces) && !HasIntervalFamily(pw.spec))
    throw InputError(Cat(tolerance ? "--pw-tolerance" : "--pw-reference", ": P(w) ", Quoted(pw.spec, 60),
                         " has fixed nodes (points:, simplex:, ...); it applies to uniform:, beta: and "
                         "normal: intervals"));
  if (reference_pieces && pw.spec.find(';') != std::string::npos)
    throw InputError(Cat("--pw-reference: P(w) ", Quoted(pw.spec, 60),
                         " has a modifier; the reference "
                         "integrates the intervals themselves"));
  if (pw.rule == QuadratureRule::kAdaptive && !pw.pieces.empty())
    throw InputError("--pw-rule adaptive: bench takes no explicit pieces");
}

BenchQuadrature ChooseBenchQuadrature(const Domain& domain, const PwOptions& pw,
                                      const BenchQuadratureOptions& options, const Preference& w_train,
                                      const Eigen::VectorXd& theta, const ObjectiveOptions& objective) {
  options.Validate(pw);
  BenchQuadrature out;
  out.used = pw;
  nlohmann::json& j = out.json;
  j["rule"] = ToString(pw.rule);
  j["estimated_rel_error_value"] = nullptr;
  j["estimated_rel_error_gradient"] = nullptr;
  j["estimate_solves"] = 0;
  if (options.tolerance) {
    const QuadratureChoice choice =
        ChooseQuadrature(domain, pw, *options.tolerance, w_train, theta, objective);
    out.used = choice.pw;
    j["tolerance"] = *options.tolerance;
    j["estimated_rel_error_value"] = EstimateJson(choice.estimate.value);
    j["estimated_rel_error_gradient"] = EstimateJson(choice.estimate.gradient);
    j["estimate_solves"] = choice.solves;
    j["estimate_seconds"] = choice.seconds;
  }
  out.quadrature = MakeQuadrature(out.used, &w_train);
  j["points"] = out.used.points;  // per interval; adaptive: pieces
  j["nodes"] = out.quadrature.points.size();
  if (out.used.rule == QuadratureRule::kAdaptive && !out.used.pieces.empty()) j["pieces"] = out.used.pieces;
  return out;
}

void AddBenchQuadratureErrors(const Domain& domain, const PwOptions& pw,
                              const BenchQuadratureOptions& options, const Preference& w_train,
                              const Eigen::VectorXd& theta, const ObjectiveOptions& objective,
                              BenchQuadrature* bench) {
  nlohmann::json& j = bench->json;
  const PwOptions& used = bench->used;
  if (options.estimate && !options.tolerance && HasIntervalFamily(pw.spec)) {
    const Stopwatch watch;
    if (pw.rule == QuadratureRule::kAdaptive) {
      const AdaptiveEstimate e = EstimateAdaptive(domain, used, theta, objective);
      j["estimated_rel_error_value"] = EstimateJson(e.estimate.value);
      j["estimated_rel_error_gradient"] = EstimateJson(e.estimate.gradient);
      j["estimate_solves"] = e.solves;
    } else {
      const LadderEstimate e = EstimateByLadder(domain, used, w_train, theta, objective);
      j["estimated_rel_error_value"] = EstimateJson(e.estimate.value);
      j["estimated_rel_error_gradient"] = EstimateJson(e.estimate.gradient);
      j["estimate_solves"] = e.solves;
    }
    j["estimate_seconds"] = watch.Seconds();
  }
  if (options.reference_pieces) {
    // Composite 15-point Gauss–Kronrod on equal pieces of every interval term: any interval
    // family, the density as the adaptive rule weights it.
    PwOptions reference = pw;
    reference.rule = QuadratureRule::kAdaptive;
    reference.points = *options.reference_pieces;
    reference.pieces.clear();
    const Stopwatch watch;
    const QuadratureTerm ref =
        EvaluateQuadratureTerm(domain, reference, reference.points, w_train, theta, objective);
    const QuadratureTerm got = EvaluateQuadratureTerm(domain, used, used.points, w_train, theta, objective);
    j["reference"] = {{"rule", "adaptive (equal pieces)"},
                      {"pieces", reference.points},
                      {"nodes", ref.nodes},
                      {"rel_error_value", RelativeDifference(got.value, ref.value)},
                      {"rel_error_gradient", RelativeDifference(got.gradient, ref.gradient)},
                      {"seconds", watch.Seconds()}};
  }
}

}  // namespace rdfl::cli
