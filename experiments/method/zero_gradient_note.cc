#include "experiments/method/zero_gradient_note.h"

#include "core/error.h"

namespace rdfl {

namespace {

double MaxAbs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

}  // namespace

std::string ZeroGradientNote(const ZeroGradientEvidence& e) {
  if (e.ift.size() == 0) return "";
  const double ift = MaxAbs(e.ift);
  const bool exactly_zero = ift == 0.0;
  if (!exactly_zero && !(ift <= e.gradient_floor)) return "";
  const std::string zero = exactly_zero ? "exactly 0 in every component"
                                        : Cat("below the round-off floor ", e.gradient_floor,
                                              " in every component (max |IFT| ", ift, ")");
  if (!e.fd_passed) {
    // Unrolled Jets run the same Jet code: if they are not zero, the Jets carry θ and the
    // IFT's own path is at fault (the unrolled comparison reports that).
    if (MaxAbs(e.unrolled) > e.gradient_floor) return "";
    return Cat(
        "the IFT gradient is ", zero,
        ", and so are the unrolled Jets, but finite differences are not (max |FD| ", MaxAbs(e.fd),
        "): the model's Jet overload drops θ's derivative part (it computes in double, through a cast, "
        "`.a` or a double temporary, or writes a constant where θ enters; docs/writing-a-domain.md), so "
        "every Jet-based gradient is 0 and only finite differences see the slope");
  }
  // Which states are greedy is known; which of them carry the gradient's weight is not
  // (that needs the occupancy), so the count is given as evidence, not as a verdict.
  const std::string saturated =
      e.greedy_states > 0
          ? Cat("the soft policy is greedy to rounding (1 − max π < ", kGreedyToRounding, ") in ",
                e.greedy_states, " of ", e.states, " states at τ = ", e.tau,
                ": τ is small against the gaps between the actions' Q values there, so the policy does not "
                "move with θ, and a larger --tau gives the gradient back (docs/writing-a-domain.md, "
                "\"Choosing "
                "τ\"); or ")
          : "";
  const std::string cause =
      saturated +
      "the objective does not see what θ moves here: the rewards at this --w-train do not tell apart the "
      "states θ's transitions lead to, every action's transitions move alike (so the policy does not "
      "change), or θ sits where the model is flat; try another --theta or --w-train";
  return Cat("the IFT gradient is ", zero,
             " and finite differences agree: J does not depend on θ at this point, so this check compares "
             "zeros and tests nothing here. Likely causes: ",
             cause,
             ". (A model whose Jet code drops θ's derivatives gives a zero IFT gradient too, but then finite "
             "differences disagree.)");
}

}  // namespace rdfl
