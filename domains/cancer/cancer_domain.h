#pragma once
// The paper's cancer domain (§5.2, Table 1; facts in shared/domains.md §2, every choice
// argued in docs/domains/cancer.md).
//
// True environment: the Ribba/Yauney-Shah simulator (cancer_simulator.h) for one patient
// per seed, T = 30 months, actions {no dose, dose}, multiplicative transition noise σ.
// Reward bases (paper Eq 12): r1 = tumour shrinkage (MTD_t − MTD_{t+1})/10 plus
// (MTD_0 − MTD_T) at the last step; r0 = −C_{t+1}. On the grid r1 is paid in its
// telescoped form 1.1·(MTD_0 − MTD_T) (same return for every trajectory), paid at the
// terminal layer T, so the rewards do not depend on θ.
// Model class: linear dynamics of x = (MTD, C),
//   MTD' = MTD + (θ0/20)·(MTD − MTD_ref) + θ1·C + θ2·dose + θ3,
//   C'   = (1 − KDE)·(C + dose)            (the known, exactly linear pharmacokinetics),
// MTD_ref the patient's MTD_0 (a centring constant, so θ3 is the drift at MTD_0). It
// cannot represent the nonlinear four-compartment tumour: that is the misspecification.
// Planner: the soft-Bellman fixed point on the grid of cancer_grid.h.
// True tabular MDP (for the exact decision-focused gradient): the same grid, each node's
// row from one real simulator month started at a hidden state (P, Q, Q_p) representative
// of the node: the node's MTD split in the kernel-averaged proportions of reference
// trajectories of this patient at the same month near the node.
#include <memory>
#include <vector>

#include "core/basic_domain.h"
#include "domains/cancer/cancer_grid.h"
#include "domains/cancer/cancer_simulator.h"

namespace rdfl {

struct CancerOptions {
  int horizon = 30;
  int mtd_nodes = 20;
  int conc_nodes = 7;
  double sigma = 0.01;  // transition noise of the simulator (rollouts and MLE data)
  int rollouts = 64;    // simulator rollouts averaged per reported return
  int mle_episodes = 100;
  double tau = 0.2;
};

class CancerModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  CancerModel(const CancerGrid& grid, double mtd_ref);
  int num_params() const override { return 4; }
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  Eigen::VectorXd default_theta() const override;
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

  // The model's continuous successor MTD' (the C' law is fixed: NextConcentration).
  template <class T>
  T NextMtd(const T* theta, double mtd, double conc, int dose) const {
    return mtd + theta[0] / 20.0 * (mtd - mtd_ref_) + theta[1] * conc + theta[2] * static_cast<double>(dose) +
           theta[3];
  }
  static double NextConcentration(double conc, int dose);

 private:
  const CancerGrid& grid_;
  double mtd_ref_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

class CancerDomain final : public BasicDomain<CancerModel> {
 public:
  CancerDomain(std::uint64_t seed, CancerOptions options = {});
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override;

  const CancerModel& cancer_model() const { return *model_; }
  const CancerGrid& grid() const { return grid_; }
  const Patient& patient() const { return patient_; }
  const CancerOptions& options() const { return options_; }
  // The node representative hidden state the true tabular MDP steps from.
  TumourState RepresentativeState(int node) const { return representative_[node]; }
  // One simulator episode under `choose(t, state) -> dose`, noise from `rng` (σ of the
  // options unless `noiseless`); returns (Σ r1, Σ r0).
  template <class Choose>
  std::pair<double, double> Episode(Choose&& choose, Rng* rng, bool noiseless) const;

 private:
  CancerGrid MakeGrid() const;
  void BuildRepresentatives(std::uint64_t seed);
  void BuildProblem();
  void BuildTrueTransitions();

  CancerOptions options_;
  Patient patient_;
  CancerGrid grid_;
  std::vector<TumourState> representative_;
  std::uint64_t seed_;
};

template <class Choose>
std::pair<double, double> CancerDomain::Episode(Choose&& choose, Rng* rng, bool noiseless) const {
  TumourState s = patient_.Initial();
  const double mtd0 = s.mtd();
  double r1 = 0.0, r0 = 0.0;
  for (int t = 0; t < options_.horizon; ++t) {
    TumourState next = SimulateMonth(s, choose(t, s));
    if (!noiseless) ApplyTransitionNoise(options_.sigma, *rng, &next);
    r1 += TumourReward(s.mtd(), next.mtd(), mtd0, t + 1 == options_.horizon);
    r0 += ConcentrationReward(next);
    s = next;
  }
  return {r1, r0};
}

}  // namespace rdfl
