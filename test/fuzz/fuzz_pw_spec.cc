// libFuzzer harness: the P(w) spec parser and quadrature (core/pw_spec.h).
// Input: byte 0 picks K (2–4), byte 1 the points per interval (1–64), byte 2 the rule;
// the rest is the spec text. A malformed spec must throw InputError; an accepted one must
// give a valid quadrature (points on the simplex, finite positive weights summing to 1).
// Anything else — another exception, a crash, a sanitizer report — is a finding.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/pw_spec.h"

namespace {

[[noreturn]] void Fail(const char* what, const std::string& spec) {
  std::fprintf(stderr, "fuzz_pw_spec: %s for spec '%s'\n", what, spec.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  rdfl::PwOptions options;
  options.bases = 2 + data[0] % 3;
  options.points = 1 + data[1] % 64;
  options.rule = data[2] % 2 ? rdfl::QuadratureRule::kMean : rdfl::QuadratureRule::kTrapezoid;
  options.spec.assign(reinterpret_cast<const char*>(data + 3), size - 3);
  rdfl::Preference w_train = rdfl::Preference::Constant(options.bases, 1.0 / options.bases);
  rdfl::Quadrature q;
  try {
    q = rdfl::MakeQuadrature(options, &w_train);
  } catch (const rdfl::InputError& e) {
    if (std::string(e.what()).empty()) Fail("empty error message", options.spec);
    return 0;
  }
  if (q.points.empty() || q.points.size() != q.weights.size())
    Fail("points and weights disagree", options.spec);
  double total = 0.0;
  for (std::size_t i = 0; i < q.points.size(); ++i) {
    const auto& w = q.points[i];
    if (w.size() != options.bases) Fail("a point of the wrong dimension", options.spec);
    if (!(w.minCoeff() >= 0.0) || !(std::abs(w.sum() - 1.0) <= 1e-9))
      Fail("a point off the simplex", options.spec);
    if (!(q.weights[i] > 0.0) || !std::isfinite(q.weights[i]))
      Fail("a weight not finite and positive", options.spec);
    total += q.weights[i];
  }
  if (!(std::abs(total - 1.0) <= 1e-9)) Fail("weights do not sum to 1", options.spec);
  return 0;
}
