#pragma once
// The cancer simulator of Yauney & Shah (2018) on the tumour growth inhibition model
// of Ribba et al. (2012), as shared/domains.md §2 fixes it: one step is one month, the
// state is the drug concentration C and three tumour compartments (proliferative P,
// quiescent Q, damaged quiescent Q_p); the mean tumour diameter is MTD = P + Q + Q_p.
#include <cstdint>

#include "core/rng.h"

namespace rdfl {

namespace cancer {
inline constexpr double kKde = 0.24;         // drug elimination per month
inline constexpr double kLambdaP = 0.121;    // proliferation
inline constexpr double kKQpP = 0.0031;      // repair Q_p -> P
inline constexpr double kKPQ = 0.0295;       // P -> Q
inline constexpr double kGammaC = 0.729;     // drug kill
inline constexpr double kDeltaQP = 0.00867;  // elimination of damaged cells
inline constexpr double kCapacity = 100.0;   // K (mm)
inline constexpr double kP0 = 7.13;
inline constexpr double kQ0 = 41.2;
inline constexpr double kOmegaP0 = 0.94;  // Ribba's inter-individual variability of P0
inline constexpr double kOmegaQ0 = 0.54;  // ... and of Q0
}  // namespace cancer

struct TumourState {
  double C = 0.0, P = 0.0, Q = 0.0, Qp = 0.0;
  double mtd() const { return P + Q + Qp; }
};

struct Patient {
  double P0 = cancer::kP0;
  double Q0 = cancer::kQ0;
  TumourState Initial() const { return {0.0, P0, Q0, 0.0}; }
  double mtd0() const { return P0 + Q0; }
};

// Seed 0 is the reference patient of the papers (P0 = 7.13, Q0 = 41.2); any other seed
// draws P0, Q0 log-normally with Ribba's variability, mean kept
// (X = X̄ · exp(ω z − ω²/2), z ~ N(0, 1)).
Patient PatientForSeed(std::uint64_t seed);

// One month, deterministic, in the order of domains.md §2 (dose, decay, then P, Q, Q_p,
// each line using the values already updated above it; the logistic term uses the MTD
// at the start of the month).
TumourState SimulateMonth(const TumourState& s, int dose);

// Multiplies each of C, P, Q, Q_p by its own (1 + σ·N(0,1)), floored at zero.
void ApplyTransitionNoise(double sigma, Rng& rng, TumourState* s);

// Reward bases of paper Eq 12 for the step t -> t+1 (horizon T):
//   r1 = (MTD_t − MTD_{t+1})/10, plus (MTD_0 − MTD_T) when t+1 = T;
//   r0 = −C_{t+1}, the concentration at the end of the month (after dosing and decay).
double TumourReward(double mtd_t, double mtd_next, double mtd0, bool last_step);
double ConcentrationReward(const TumourState& next);

}  // namespace rdfl
