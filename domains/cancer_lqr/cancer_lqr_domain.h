#pragma once
// cancer-lqr: the paper's cancer setting planned by soft LQR (§4, §5.2; choices argued
// in docs/domains/cancer-lqr.md). The grid version (domains/cancer/) stays beside it.
//
// State x = (P, Q, Q_p, C, M_prev): the simulator's own compartments, the concentration,
// and the previous month's MTD (so the shrinkage reward is a function of the state);
// control u = the month's dose, applied by the truth clipped to [0, 1] (the grid's two
// doses are the ends of that range). Horizon 31 = 30 dosing months + the step at which
// month 30's shrinkage is paid (its own dose reaches no reward).
// Truth: the Ribba/Yauney–Shah month of domains/cancer/cancer_simulator.h with a
// continuous dose and multiplicative noise σ; Monte Carlo over common random numbers.
// Reward bases (same semantics as the grid, paper Eq 12, each with the control cost
// −½ρu² that LQR needs; R_w's is −½ρu² on the simplex):
//   r_tumour = 1.1·(M_prev − MTD),  Σ_t = 1.1·(MTD_0 − MTD_30);  r_conc = −C, Σ_t = −Σ C_{t+1}.
// Model class (θ = growth g, kill of P and of Q per unit concentration; linear, so the
// bilinear kill γ·C·P of the truth and the logistic growth are its misspecification):
//   C1 = (1 − KDE)(C + u);  P' = P + g P + k_QpP Q_p − k_PQ P − θ1 C1;
//   Q' = Q + k_PQ P − θ2 C1;  Q_p' = Q_p + (θ1 + θ2) C1 − k_QpP Q_p − δ Q_p;
//   C' = C1;  M_prev' = P + Q + Q_p.
#include "core/lqr_domain.h"

namespace rdfl {

struct CancerLqrOptions {
  double sigma = 0.01;         // multiplicative transition noise of the truth
  double control_cost = 10.0;  // ρ of −½ρu²
  double tau = 0.1;            // soft-policy temperature
  int train_rollouts = 64;     // Monte Carlo rollouts of the training objective
  int eval_rollouts = 256;     // ... and of every reported return (another draw)
  int mle_episodes = 100;      // MLE data: episodes of uniform random doses
};

class CancerLqrModel final : public LinearGaussianModelClass {
 public:
  explicit CancerLqrModel(double sigma) : sigma_(sigma) {}
  int num_params() const override { return 3; }
  int state_dim() const override { return 5; }
  int control_dim() const override { return 1; }
  std::vector<std::string> param_names() const override { return {"growth", "kill_P", "kill_Q"}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector3d(-0.2, 0.0, 0.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector3d(0.3, 5.0, 20.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::Vector3d(0.05, 1.0, 5.0); }
  RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()

 private:
  double sigma_;
};

class CancerLqrDomain final : public BasicLqrDomain<CancerLqrModel> {
 public:
  CancerLqrDomain(std::uint64_t seed, CancerLqrOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;

 private:
  CancerLqrOptions options_;
};

// The truth's month on x = (P, Q, Q_p, C, M_prev) with a continuous dose, for both scalars.
Simulator CancerLqrSimulator(double sigma);

}  // namespace rdfl
