#pragma once
// P(w): the distribution of test-time preferences, from a textual spec, turned into
// quadrature points W and weights c_w with Σ c_w = 1 (paper Eq 7, 10).
//
// Grammar (K = 2, w is the weight of basis r1):
//   spec     := term ( "+" term )*           union of terms, weights by length/mass
//   term     := "uniform:" LO ":" HI         uniform on [LO, HI], 0 ≤ LO < HI ≤ 1
//             | "points:" w ["@" c] ("," w ["@" c])*   explicit points, weights c > 0
// The number of points for an interval comes from --pw-points; the rule from --pw-rule:
//   mean       paper Eq 10: |W| evenly spaced points, each weight 1/|W|
//   trapezoid  the same points, end points weighted half (the integral's trapezoid rule)
#include <string>
#include <vector>

#include "core/preference.h"

namespace rdfl {

enum class QuadratureRule { kMean, kTrapezoid };
QuadratureRule ParseQuadratureRule(const std::string& text);  // "mean" | "trapezoid"
std::string ToString(QuadratureRule rule);

struct Quadrature {
  std::vector<Preference> points;
  std::vector<double> weights;  // positive, sum to 1
  std::string description;      // the spec and rule, for output files
};

struct PwOptions {
  std::string spec = "uniform:0.5:1";
  int points = 11;
  QuadratureRule rule = QuadratureRule::kTrapezoid;
};

// Throws InputError with the accepted grammar when the spec is malformed.
Quadrature MakeQuadrature(const PwOptions& options);

// The grammar, for error messages and --help.
const char* PwGrammar();

}  // namespace rdfl
