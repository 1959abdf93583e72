// The cancer domain (domains/cancer, docs/domains/cancer.md): simulator, reward bases,
// model rows, MLE and the consistency of the true tabular MDP with the simulator.
#include <doctest/doctest.h>

#include <cmath>

#include "domains/cancer/cancer_domain.h"

using namespace rdfl;

namespace {

// The return of a time-only schedule in the true tabular MDP, by forward propagation of
// the start distribution through the DAG's layers.
double TabularReturn(const CancerDomain& d, const std::vector<int>& schedule, double w) {
  const Problem& p = d.problem();
  const TransitionsD& P = d.true_transitions();
  Eigen::VectorXd dist = p.start;
  double J = 0.0;
  for (int t = 0; t <= d.grid().horizon(); ++t) {
    Eigen::VectorXd next = Eigen::VectorXd::Zero(dist.size());
    for (int s = 0; s < p.num_states; ++s) {
      if (dist[s] == 0.0 || d.grid().TimeOf(s) != t) continue;
      const int row = s * 2 + (t < d.grid().horizon() ? schedule[t] : 0);
      J += dist[s] * (w * p.rewards(row, 0) + (1 - w) * p.rewards(row, 1));
      for (int e = P.pattern->row_ptr[row]; e < P.pattern->row_ptr[row + 1]; ++e)
        next[P.pattern->col[e]] += dist[s] * P.values[e];
    }
    dist = next;
  }
  return J;
}

double SimulatorReturn(const CancerDomain& d, const std::vector<int>& schedule, double w) {
  const auto [r1, r0] = d.Episode([&](int t, const TumourState&) { return schedule[t]; }, nullptr, true);
  return w * r1 + (1 - w) * r0;
}

// Dose in the first `first` and the last `last` months.
std::vector<int> Schedule(int first, int last, int horizon = 30) {
  std::vector<int> s(horizon, 0);
  for (int t = 0; t < horizon; ++t) s[t] = (t < first || t >= horizon - last) ? 1 : 0;
  return s;
}

}  // namespace

TEST_CASE("cancer: one simulator month matches the hand-computed update of domains.md §2") {
  const TumourState s0 = Patient{}.Initial();
  const TumourState s = SimulateMonth(s0, 1);
  // Dose: C = (0 + 1)·(1 − 0.24); kill rate γ_c·C·KDE; the logistic term uses MTD_0 = 48.33.
  const double C = 0.76, kill = 0.729 * 0.76 * 0.24;
  const double P = 7.13 + 0.121 * 7.13 * (1 - 48.33 / 100) - 0.0295 * 7.13 - kill * 7.13;
  const double Q = 41.2 + 0.0295 * P - kill * 41.2;  // uses the P just updated
  const double Qp = kill * Q;                        // uses the Q just updated
  CHECK(s.C == doctest::Approx(C).epsilon(1e-14));
  CHECK(s.P == doctest::Approx(P).epsilon(1e-14));
  CHECK(s.Q == doctest::Approx(Q).epsilon(1e-14));
  CHECK(s.Qp == doctest::Approx(Qp).epsilon(1e-14));
  CHECK(P == doctest::Approx(6.417365).epsilon(1e-6));
  // No dose from C = 0: the drug stays at zero and only growth and P -> Q act.
  const TumourState n = SimulateMonth(s0, 0);
  CHECK(n.C == 0.0);
  CHECK(n.Qp == 0.0);
  CHECK(n.mtd() > s0.mtd());
}

TEST_CASE("cancer: reward bases (paper Eq 12) and their telescoped grid form") {
  CHECK(TumourReward(50.0, 45.0, 48.0, false) == doctest::Approx(0.5));
  CHECK(TumourReward(50.0, 45.0, 48.0, true) == doctest::Approx(0.5 + 3.0));
  TumourState next;
  next.C = 1.7;
  CHECK(ConcentrationReward(next) == -1.7);
  // Summed over an episode, r1 is 1.1·(MTD_0 − MTD_T) whatever the doses.
  CancerDomain d(0);
  std::vector<double> mtd{d.patient().mtd0()};
  const auto [r1, r0] = d.Episode(
      [&](int t, const TumourState& s) {
        if (t > 0) mtd.push_back(s.mtd());
        return t % 3 == 0 ? 1 : 0;
      },
      nullptr, true);
  TumourState s = d.patient().Initial();
  for (int t = 0; t < 30; ++t) s = SimulateMonth(s, t % 3 == 0 ? 1 : 0);
  CHECK(r1 == doctest::Approx(1.1 * (d.patient().mtd0() - s.mtd())).epsilon(1e-12));
  CHECK(r0 < 0.0);
  // On the grid: r1 at the terminal layer only, r0 = −(1 − KDE)(C + dose) before it.
  const Problem& p = d.problem();
  const CancerGrid& g = d.grid();
  for (int s_idx : {g.Index(0, 3, 2), g.Index(12, 7, 5), g.Index(30, 9, 1)})
    for (int a = 0; a < 2; ++a) {
      const int t = g.TimeOf(s_idx);
      const double m = g.mtd().node(g.MtdIndexOf(s_idx)), c = g.conc().node(g.ConcIndexOf(s_idx));
      CHECK(p.rewards(s_idx * 2 + a, 0) == doctest::Approx(t == 30 ? 1.1 * (d.patient().mtd0() - m) : 0.0));
      CHECK(p.rewards(s_idx * 2 + a, 1) == doctest::Approx(t == 30 ? 0.0 : -0.76 * (c + a)));
    }
}

TEST_CASE("cancer: model rows are stochastic, fit the pattern over the whole box, and keep E[MTD']") {
  CancerDomain d(3);
  const ModelClass& model = d.model();
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  Rng rng(7);
  std::vector<Eigen::VectorXd> thetas{model.default_theta(), lo, hi};
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd th(4);
    for (int j = 0; j < 4; ++j) th[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    thetas.push_back(th);
  }
  const CancerGrid& g = d.grid();
  const auto& pat = *model.pattern();
  for (const auto& theta : thetas) {
    const TransitionsD P = model.Evaluate(theta);  // throws if a successor leaves the pattern
    ValidateTransitions(P, 2, "cancer model");
    double worst_sum = 0.0, worst_mean = 0.0;
    int wrong_layer = 0, interior = 0;
    for (int s = 0; s < g.num_states(); ++s)
      for (int a = 0; a < 2; ++a) {
        const int row = s * 2 + a;
        double sum = 0.0, mean = 0.0;
        for (int e = pat.row_ptr[row]; e < pat.row_ptr[row + 1]; ++e) {
          sum += P.values[e];
          mean += P.values[e] * g.mtd().node(g.MtdIndexOf(pat.col[e]));
          if (g.TimeOf(pat.col[e]) != g.TimeOf(s) + 1) ++wrong_layer;
        }
        // Mass is kept (edges fold), except at the terminal layer, which ends the episode.
        worst_sum = std::max(worst_sum, std::abs(sum - (g.TimeOf(s) == g.horizon() ? 0.0 : 1.0)));
        if (g.TimeOf(s) == g.horizon()) continue;
        // Cubic B-splines reproduce linear functions: away from the axis ends the
        // spread's expected MTD is the model's continuous successor.
        const double m = g.mtd().node(g.MtdIndexOf(s)), c = g.conc().node(g.ConcIndexOf(s));
        const double next = d.cancer_model().NextMtd(theta.data(), m, c, a);
        if (next > g.mtd().node(2) && next < g.mtd().node(g.mtd().nodes - 3)) {
          worst_mean = std::max(worst_mean, std::abs(mean - next));
          ++interior;
        }
      }
    INFO("theta ", theta.transpose());
    CHECK(wrong_layer == 0);
    CHECK(worst_sum <= 1e-12);
    CHECK(worst_mean <= 1e-10);
    CHECK(interior > 100);
  }
}

TEST_CASE(
    "cancer: MLE is deterministic by seed, inside the bounds, and finds the drug shrinking the tumour") {
  CancerDomain d(2);
  const Eigen::VectorXd a = d.FitMle(5), b = d.FitMle(5), c = d.FitMle(6);
  CHECK(a == b);
  CHECK(a != c);
  d.model().CheckTheta(a, "MLE");
  CHECK(a[1] + a[2] < 0.0);  // concentration and dose effects together reduce MTD
  // Without noise the fit is still a least-squares compromise, not the (nonlinear) truth.
  CancerOptions noiseless;
  noiseless.sigma = 0.0;
  CancerDomain e(2, noiseless);
  CHECK(e.FitMle(5).allFinite());
}

TEST_CASE("cancer: patients vary with the seed, seed 0 is the papers' reference patient") {
  CHECK(PatientForSeed(0).P0 == 7.13);
  CHECK(PatientForSeed(0).Q0 == 41.2);
  CHECK(PatientForSeed(1).P0 != PatientForSeed(2).P0);
  CHECK(PatientForSeed(1).P0 == PatientForSeed(1).P0);
  // The log-normal draws keep the mean (loosely, over many seeds).
  double p = 0.0, q = 0.0;
  for (int s = 1; s <= 4000; ++s) {
    p += PatientForSeed(s).P0 / 4000;
    q += PatientForSeed(s).Q0 / 4000;
  }
  CHECK(p == doctest::Approx(7.13).epsilon(0.06));
  CHECK(q == doctest::Approx(41.2).epsilon(0.03));
}

TEST_CASE("cancer: the true tabular MDP agrees with the simulator on treatment schedules") {
  for (int seed : {0, 1, 2}) {
    const CancerDomain d(seed);
    ValidateTransitions(d.true_transitions(), 2, "cancer P*");
    for (auto [first, last] :
         std::vector<std::pair<int, int>>{{30, 0}, {6, 0}, {3, 0}, {0, 4}, {6, 4}, {10, 0}})
      for (double w : {0.25, 0.75}) {
        const double sim = SimulatorReturn(d, Schedule(first, last), w);
        const double tab = TabularReturn(d, Schedule(first, last), w);
        INFO("seed ", seed, ", dose first ", first, " and last ", last, " months, w = ", w, ": simulator ",
             sim, ", tabular ", tab);
        CHECK(std::abs(sim - tab) <= 2.0);
      }
    // Never treating: the tabular MDP under-predicts untreated growth (documented bias).
    const double sim = SimulatorReturn(d, Schedule(0, 0), 0.75), tab = TabularReturn(d, Schedule(0, 0), 0.75);
    CHECK(tab >= sim);
    CHECK(tab - sim <= 0.35 * std::abs(sim) + 1.0);
  }
}

TEST_CASE("cancer: simulated returns are deterministic and the greedy policy follows the planner's Q") {
  const CancerDomain d(4);
  const int n = d.problem().num_states;
  // A Q that prefers dosing in the first 5 months only.
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(2 * n);
  for (int s = 0; s < n; ++s) Q[2 * s + 1] = d.grid().TimeOf(s) < 5 ? 1.0 : -1.0;
  const Preference w = PreferenceFromScalar(0.75);
  const double a = *d.SimulatedReturn(Q, w, PolicyKind::kGreedy, 0.2, false);
  const double b = *d.SimulatedReturn(Q, w, PolicyKind::kGreedy, 0.2, false);
  CHECK(a == b);
  CancerOptions quiet;
  quiet.sigma = 0.0;
  quiet.rollouts = 1;
  const CancerDomain e(4, quiet);
  CHECK(*e.SimulatedReturn(Q, w, PolicyKind::kGreedy, 0.2, false) ==
        doctest::Approx(SimulatorReturn(e, Schedule(5, 0), 0.75)).epsilon(1e-12));
  CHECK(std::abs(a - SimulatorReturn(e, Schedule(5, 0), 0.75)) < 1.5);  // σ = 0.01 noise, 64 rollouts
}
