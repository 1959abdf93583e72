#include "domains/cancer/cancer_domain.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace rdfl {

namespace {

constexpr int kActions = 2;  // 0: no dose, 1: dose
// r1 telescoped: Σ_t (MTD_t − MTD_{t+1})/10 + (MTD_0 − MTD_T) = 1.1·(MTD_0 − MTD_T).
constexpr double kTumourWeight = 1.1;
constexpr double kConcTop = 3.2;  // above the steady state (1 − KDE)/KDE ≈ 3.17 of monthly dosing

// Deterministic reference trajectories of the patient: every "first k months" and "last
// k months" schedule (the shapes a linear model's plans take) and Bernoulli(p) dosing
// for p spread over (0, 1). visit(t, state) is called for t = 0 … T.
template <class Visit>
void ReferenceTrajectories(const Patient& patient, int horizon, std::uint64_t seed, Visit&& visit) {
  auto run = [&](auto&& dose_at) {
    TumourState s = patient.Initial();
    visit(0, s);
    for (int t = 0; t < horizon; ++t) {
      s = SimulateMonth(s, dose_at(t));
      visit(t + 1, s);
    }
  };
  for (int k = 0; k <= horizon; ++k) {
    run([&](int t) { return t < k ? 1 : 0; });
    run([&](int t) { return t >= horizon - k ? 1 : 0; });
  }
  constexpr int kRandom = 48;
  for (int e = 0; e < kRandom; ++e) {
    Rng rng(DeriveSeed(seed, 0x7ef000 + e));
    std::bernoulli_distribution coin((e + 0.5) / kRandom);
    run([&](int) { return coin(rng) ? 1 : 0; });
  }
}

}  // namespace

// ---------------------------------------------------------------------------- model

double CancerModel::NextConcentration(double conc, int dose) { return (1.0 - cancer::kKde) * (conc + dose); }

CancerModel::CancerModel(const CancerGrid& grid, double mtd_ref) : grid_(grid), mtd_ref_(mtd_ref) {
  // Row (t, i, j, a) reaches layer t+1 at C' = NextConcentration (fixed) and at the MTD
  // nodes that MTD' can touch for θ in the box: MTD' is affine in θ, so its range over
  // the box is exact interval arithmetic (every coordinate multiplying θ is >= 0 except
  // MTD − MTD_ref, handled by its sign).
  const Eigen::VectorXd lo = lower_bounds(), hi = upper_bounds();
  std::vector<std::vector<int>> rows(grid.num_states() * kActions);
  for (int t = 0; t < grid.horizon(); ++t)
    for (int i = 0; i < grid.mtd().nodes; ++i)
      for (int j = 0; j < grid.conc().nodes; ++j)
        for (int a = 0; a < kActions; ++a) {
          const double mtd = grid.mtd().node(i), conc = grid.conc().node(j), d = mtd - mtd_ref_;
          const double m_lo =
              mtd + std::min(lo[0] / 20.0 * d, hi[0] / 20.0 * d) + lo[1] * conc + lo[2] * a + lo[3];
          const double m_hi =
              mtd + std::max(lo[0] / 20.0 * d, hi[0] / 20.0 * d) + hi[1] * conc + hi[2] * a + hi[3];
          int first, last;
          grid.MtdSupport(m_lo, m_hi, &first, &last);
          auto& row = rows[grid.Index(t, i, j) * kActions + a];
          grid.ConcWeights(NextConcentration(conc, a), [&](int jj, double) {
            for (int ii = first; ii <= last; ++ii) row.push_back(grid.Index(t + 1, ii, jj));
          });
        }
  pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(grid.num_states(), std::move(rows)));
}

std::vector<std::string> CancerModel::param_names() const {
  return {"growth", "conc", "dose", "drift"};  // see the header for units
}
Eigen::VectorXd CancerModel::lower_bounds() const {
  return (Eigen::VectorXd(4) << -3.0, -3.0, -3.0, -3.0).finished();
}
Eigen::VectorXd CancerModel::upper_bounds() const {
  return (Eigen::VectorXd(4) << 3.0, 1.0, 1.0, 3.0).finished();
}
Eigen::VectorXd CancerModel::default_theta() const {
  return (Eigen::VectorXd(4) << 0.4, -0.6, -0.7, 0.3).finished();
}

template <class T>
void CancerModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  out.Clear();
  for (int t = 0; t < grid_.horizon(); ++t)
    for (int i = 0; i < grid_.mtd().nodes; ++i)
      for (int j = 0; j < grid_.conc().nodes; ++j)
        for (int a = 0; a < kActions; ++a) {
          const int row = grid_.Index(t, i, j) * kActions + a;
          const double conc = grid_.conc().node(j);
          const T next = NextMtd(theta, grid_.mtd().node(i), conc, a);
          grid_.Spread(t + 1, next, NextConcentration(conc, a),
                       [&](int node, const T& weight) { out.Add(row, node, weight); });
        }
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(CancerModel)

// --------------------------------------------------------------------------- domain

namespace {

DomainDefaults CancerDefaults() {
  return DefaultsFrom({{"w-train", "0.75"},
                       {"pw", "uniform:0.5:1"},
                       {"pw-points", "6"},
                       {"lambda", "1"},
                       {"learning-rate", "0.1"},
                       {"iterations", "60"},
                       {"restarts", "4"}});
}

}  // namespace

CancerDomain::CancerDomain(std::uint64_t seed, CancerOptions options)
    : BasicDomain(CancerDefaults()),
      options_(options),
      patient_(PatientForSeed(seed)),
      grid_(MakeGrid()),
      seed_(seed) {
  if (options_.horizon < 1) throw InputError("cancer: horizon must be >= 1");
  model_ = std::make_unique<CancerModel>(grid_, patient_.mtd0());
  BuildProblem();
  BuildRepresentatives(seed);
  BuildTrueTransitions();
}

CancerGrid CancerDomain::MakeGrid() const {
  // The MTD axis covers this patient's never-dose and always-dose trajectories with a
  // margin (every other schedule stays between them), so the nodes are spent where the
  // tumour can be.
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (int dose = 0; dose < kActions; ++dose) {
    TumourState s = patient_.Initial();
    for (int t = 0; t <= options_.horizon; ++t) {
      lo = std::min(lo, s.mtd());
      hi = std::max(hi, s.mtd());
      s = SimulateMonth(s, dose);
    }
  }
  lo = std::max(0.0, lo - 0.25 * (hi - lo));
  hi = hi + 0.25 * (hi - lo);
  const Axis mtd{lo, (hi - lo) / (options_.mtd_nodes - 1), options_.mtd_nodes};
  const Axis conc{0.0, kConcTop / (options_.conc_nodes - 1), options_.conc_nodes};
  return CancerGrid(options_.horizon, mtd, conc);
}

void CancerDomain::BuildProblem() {
  const int n = grid_.num_states(), T = grid_.horizon();
  problem_.num_states = n;
  problem_.num_actions = kActions;
  problem_.gamma = 1.0;
  problem_.tau = options_.tau;
  // The horizon's last layer ends the episode (γ = 1 is finite through it).
  problem_.termination = Termination::AnyRow();
  problem_.basis_names = {"r1: tumour shrinkage 1.1*(MTD_0 - MTD_T), paid at the terminal layer t = T",
                          "r0: -C_{t+1}, concentration after dosing and decay"};
  problem_.rewards = Eigen::MatrixXd::Zero(n * kActions, 2);
  for (int s = 0; s < n; ++s) {
    const int t = grid_.TimeOf(s);
    const double mtd = grid_.mtd().node(grid_.MtdIndexOf(s)), conc = grid_.conc().node(grid_.ConcIndexOf(s));
    for (int a = 0; a < kActions; ++a) {
      const int row = s * kActions + a;
      // All of r1 at the terminal layer, relative to MTD_0: values stay small, which
      // keeps the planner's relative residual (and so finite differences) accurate.
      if (t == T) problem_.rewards(row, 0) = kTumourWeight * (patient_.mtd0() - mtd);
      if (t < T) problem_.rewards(row, 1) = -CancerModel::NextConcentration(conc, a);
    }
  }
  problem_.start = Eigen::VectorXd::Zero(n);
  grid_.Spread(0, patient_.mtd0(), 0.0, [&](int node, double w) { problem_.start[node] += w; });
}

void CancerDomain::BuildRepresentatives(std::uint64_t seed) {
  // Proportions (P, Q, Q_p)/MTD of reference states at month t, averaged with Gaussian
  // weights exp(−d²/2) in grid units of (MTD, C) around the node; shifting d² by its
  // minimum makes a node far from every reference take its nearest one.
  const int T = grid_.horizon();
  std::vector<std::vector<TumourState>> by_time(T + 1);
  ReferenceTrajectories(patient_, T, seed, [&](int t, const TumourState& s) { by_time[t].push_back(s); });
  representative_.assign(grid_.num_states(), TumourState{});
  for (int s = 0; s < grid_.num_states(); ++s) {
    const int t = grid_.TimeOf(s);
    const double mtd = grid_.mtd().node(grid_.MtdIndexOf(s)), conc = grid_.conc().node(grid_.ConcIndexOf(s));
    const auto& refs = by_time[t];
    std::vector<double> d2(refs.size());
    double d2_min = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const double dm = (refs[r].mtd() - mtd) / grid_.mtd().step, dc = (refs[r].C - conc) / grid_.conc().step;
      d2_min = std::min(d2_min, d2[r] = dm * dm + dc * dc);
    }
    double wsum = 0.0, fp = 0.0, fq = 0.0, fqp = 0.0;
    for (std::size_t r = 0; r < refs.size(); ++r) {
      const double w = std::exp(-0.5 * (d2[r] - d2_min)), m = refs[r].mtd();
      wsum += w;
      fp += w * refs[r].P / m;
      fq += w * refs[r].Q / m;
      fqp += w * refs[r].Qp / m;
    }
    representative_[s] = {conc, mtd * fp / wsum, mtd * fq / wsum, mtd * fqp / wsum};
  }
}

void CancerDomain::BuildTrueTransitions() {
  std::vector<Eigen::Triplet<double>> triplets;
  for (int s = 0; s < grid_.num_states(); ++s) {
    const int t = grid_.TimeOf(s);
    if (t == grid_.horizon()) continue;  // terminal layer: the episode ends
    for (int a = 0; a < kActions; ++a) {
      const TumourState next = SimulateMonth(representative_[s], a);
      grid_.Spread(t + 1, next.mtd(), next.C,
                   [&](int node, double w) { triplets.emplace_back(s * kActions + a, node, w); });
    }
  }
  true_ = TransitionsFromTriplets(grid_.num_states() * kActions, grid_.num_states(), triplets);
}

Eigen::VectorXd CancerDomain::FitMle(std::uint64_t seed) const {
  // Least squares of MTD' − MTD on (MTD − MTD_ref, C, dose, 1) over noisy simulator
  // transitions of this patient, episodes dosing with a per-episode probability
  // p ~ U(0, 1) (so the data cover both never- and always-dose regimes). The C' row of
  // the model is fixed (and exact), so only the MTD row is fitted. Closed form (QR).
  Rng rng(DeriveSeed(seed, 0x31e));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int rows = options_.mle_episodes * options_.horizon;
  Eigen::MatrixXd X(rows, 4);
  Eigen::VectorXd y(rows);
  int k = 0;
  for (int e = 0; e < options_.mle_episodes; ++e) {
    const double p = uniform(rng);
    TumourState s = patient_.Initial();
    for (int t = 0; t < options_.horizon; ++t, ++k) {
      const int dose = uniform(rng) < p ? 1 : 0;
      TumourState next = SimulateMonth(s, dose);
      ApplyTransitionNoise(options_.sigma, rng, &next);
      X.row(k) << s.mtd() - patient_.mtd0(), s.C, dose, 1.0;
      y[k] = next.mtd() - s.mtd();
      s = next;
    }
  }
  const Eigen::VectorXd beta = X.colPivHouseholderQr().solve(y);
  Eigen::VectorXd theta(4);
  theta << 20.0 * beta[0], beta[1], beta[2], beta[3];
  return theta.cwiseMax(model_->lower_bounds()).cwiseMin(model_->upper_bounds());
}

std::optional<double> CancerDomain::SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w,
                                                    PolicyKind kind, double tau, bool) const {
  // The planner's Q (on the grid; the True method plans on the same grid) read at the
  // continuous (t, MTD, C) with the grid's own spreading weights, i.e. the planner's
  // expected value of being there; greedy or softmax(Q/τ) sampled. Rollout r uses the
  // noise stream DeriveSeed(seed, r) for every method (common random numbers).
  const int m = kActions;
  if (Q.size() != grid_.num_states() * m)
    throw InputError(Cat("cancer: Q has ", Q.size(), " entries, the grid needs ", grid_.num_states() * m));
  double total = 0.0;
  for (int r = 0; r < options_.rollouts; ++r) {
    Rng rng(DeriveSeed(seed_, 0x5e11 + r));
    Rng policy_rng(DeriveSeed(seed_, 0xa11 + r));
    auto choose = [&](int t, const TumourState& s) {
      double q[kActions] = {0.0, 0.0};
      grid_.Spread(t, s.mtd(), s.C, [&](int node, double weight) {
        for (int a = 0; a < m; ++a) q[a] += weight * Q[node * m + a];
      });
      if (kind == PolicyKind::kGreedy) return q[1] > q[0] ? 1 : 0;
      const double p_dose = 1.0 / (1.0 + std::exp((q[0] - q[1]) / tau));
      return std::uniform_real_distribution<double>(0.0, 1.0)(policy_rng) < p_dose ? 1 : 0;
    };
    const auto [r1, r0] = Episode(choose, &rng, false);
    total += w[0] * r1 + w[1] * r0;
  }
  return total / options_.rollouts;
}

}  // namespace rdfl
