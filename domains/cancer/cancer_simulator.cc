#include "domains/cancer/cancer_simulator.h"

#include <algorithm>
#include <cmath>

namespace rdfl {

using namespace cancer;

Patient PatientForSeed(std::uint64_t seed) {
  Patient p;
  if (seed == 0) return p;
  Rng rng(DeriveSeed(seed, 0xca5ce7));
  std::normal_distribution<double> z(0.0, 1.0);
  p.P0 = kP0 * std::exp(kOmegaP0 * z(rng) - 0.5 * kOmegaP0 * kOmegaP0);
  p.Q0 = kQ0 * std::exp(kOmegaQ0 * z(rng) - 0.5 * kOmegaQ0 * kOmegaQ0);
  return p;
}

TumourState SimulateMonth(const TumourState& s, int dose) {
  TumourState n = s;
  const double mtd_old = s.mtd();
  if (dose) n.C += 1.0;
  n.C -= kKde * n.C;
  const double kill = kGammaC * n.C * kKde;
  n.P = n.P + kLambdaP * n.P * (1.0 - mtd_old / kCapacity) + kKQpP * n.Qp - kKPQ * n.P - kill * n.P;
  n.Q = n.Q + kKPQ * n.P - kill * n.Q;
  n.Qp = n.Qp + kill * n.Q - kKQpP * n.Qp - kDeltaQP * n.Qp;
  return n;
}

void ApplyTransitionNoise(double sigma, Rng& rng, TumourState* s) {
  if (sigma == 0.0) return;
  std::normal_distribution<double> z(0.0, 1.0);
  for (double* x : {&s->C, &s->P, &s->Q, &s->Qp}) *x = std::max(0.0, *x * (1.0 + sigma * z(rng)));
}

double TumourReward(double mtd_t, double mtd_next, double mtd0, bool last_step) {
  return (mtd_t - mtd_next) / 10.0 + (last_step ? mtd0 - mtd_next : 0.0);
}

double ConcentrationReward(const TumourState& next) { return -next.C; }

}  // namespace rdfl
