// What an IFT gradient that is zero means in gradcheck (issue 31, class 7). train says
// "a gradient of exactly 0 usually means the model's Jet code casts to double": there J
// did not move, which is all train sees. gradcheck also has finite differences, which
// tell the two causes apart:
//  - FD agree that the gradient is zero: J does not depend on θ at this point (a saturated
//    policy, rewards that do not see what θ moves, θ where the model is flat); the check
//    then compares zeros and tests nothing;
//  - FD do not (and the unrolled Jets are zero too): the model's Jet overload drops θ's
//    derivative part, so every Jet-based gradient is zero and only FD see the slope.
#pragma once

#include <Eigen/Core>
#include <string>

namespace rdfl {

struct ZeroGradientEvidence {
  Eigen::VectorXd ift, unrolled, fd;  // the three gradients gradcheck compared (or ∇J·D)
  bool fd_passed = false;             // every component of IFT vs FD within its tolerance
  double gradient_floor = 0.0;        // below it a gradient is round-off (GradientCheckReport)
  // States where the soft policy planned at θ (the first objective term's w) is greedy to
  // rounding, 1 − max_a π(a|s) < kGreedyToRounding, out of all states.
  int greedy_states = 0, states = 0;
  double tau = 0.0;  // the τ the policy was planned with
};

inline constexpr double kGreedyToRounding = 1e-12;

// One line for gradcheck's warnings when the IFT gradient is zero (exactly, or below the
// round-off floor), saying which of the causes above the evidence points to; "" otherwise.
std::string ZeroGradientNote(const ZeroGradientEvidence& e);

}  // namespace rdfl
