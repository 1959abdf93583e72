#include "domains/cancer_lqr/cancer_lqr_domain.h"

#include <type_traits>

#include "core/rng.h"
#include "domains/cancer/cancer_simulator.h"
#include "domains/common/lqr_mle.h"

namespace rdfl {

using namespace cancer;

namespace {
constexpr int kHorizon = 31;           // 30 dosing months + the step that pays month 30's shrinkage
constexpr double kTumourWeight = 1.1;  // r1 telescoped: Σ (MTD_t − MTD_{t+1})/10 + (MTD_0 − MTD_T)
constexpr double kDecay = 1.0 - kKde;
}  // namespace

template <class T>
void CancerLqrModel::EvaluateT(const T* theta, LinearGaussian<T>* out) const {
  const T& g = theta[0];
  const T& kill_p = theta[1];
  const T& kill_q = theta[2];
  out->A = MatrixX<T>::Zero(5, 5);
  out->B = MatrixX<T>::Zero(5, 1);
  out->c = VectorX<T>::Zero(5);
  // Rows P, Q, Q_p, C, M_prev; every kill acts on C1 = (1 − KDE)(C + u).
  out->A(0, 0) = T(1.0 - kKPQ) + g;
  out->A(0, 2) = T(kKQpP);
  out->A(0, 3) = -kill_p * kDecay;
  out->B(0, 0) = -kill_p * kDecay;
  out->A(1, 0) = T(kKPQ);
  out->A(1, 1) = T(1.0);
  out->A(1, 3) = -kill_q * kDecay;
  out->B(1, 0) = -kill_q * kDecay;
  out->A(2, 2) = T(1.0 - kKQpP - kDeltaQP);
  out->A(2, 3) = (kill_p + kill_q) * kDecay;
  out->B(2, 0) = (kill_p + kill_q) * kDecay;
  out->A(3, 3) = T(kDecay);
  out->B(3, 0) = T(kDecay);
  out->A(4, 0) = out->A(4, 1) = out->A(4, 2) = T(1.0);
  // Σ enters the soft value's constant only (not the gains); the truth's noise scale.
  out->Sigma = MatrixX<T>::Zero(5, 5);
  for (int i = 0; i < 4; ++i) out->Sigma(i, i) = T(sigma_ * sigma_);
}

RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(CancerLqrModel)

Simulator CancerLqrSimulator(double sigma) {
  // domains/cancer/cancer_simulator.cc's SimulateMonth with a continuous dose in [0, 1].
  return MakeSimulator(5, 1, 4, [sigma](const auto& x, const auto& u, const Eigen::VectorXd& e) {
    using T = typename std::decay_t<decltype(x)>::Scalar;
    T dose = u[0];
    if (ValueOf(dose) < 0.0) dose = T(0.0);
    if (ValueOf(dose) > 1.0) dose = T(1.0);
    const T P = x[0], Q = x[1], Qp = x[2], C = x[3];
    const T mtd = P + Q + Qp;
    const T C1 = (C + dose) * kDecay;
    const T kill = kGammaC * kKde * C1;
    const T P1 = P + kLambdaP * P * (1.0 - mtd / kCapacity) + kKQpP * Qp - kKPQ * P - kill * P;
    const T Q1 = Q + kKPQ * P1 - kill * Q;
    const T Qp1 = Qp + kill * Q1 - kKQpP * Qp - kDeltaQP * Qp;
    VectorX<T> next(5);
    next << P1 * (1.0 + sigma * e[1]), Q1 * (1.0 + sigma * e[2]), Qp1 * (1.0 + sigma * e[3]),
        C1 * (1.0 + sigma * e[0]), mtd;
    return next;
  });
}

CancerLqrDomain::CancerLqrDomain(std::uint64_t seed, CancerLqrOptions options) : options_(options) {
  const Patient patient = PatientForSeed(seed);
  model_ = std::make_unique<CancerLqrModel>(options.sigma);
  const double rho = options.control_cost;
  QuadraticReward tumour{Eigen::MatrixXd::Zero(6, 6), Eigen::VectorXd::Zero(6), 0.0};
  QuadraticReward conc = tumour;
  tumour.h << -kTumourWeight, -kTumourWeight, -kTumourWeight, 0.0, kTumourWeight, 0.0;
  conc.h[3] = -1.0;
  tumour.H(5, 5) = conc.H(5, 5) = rho;
  setting_.bases = {tumour, conc};
  setting_.basis_names = {"tumour", "concentration"};
  setting_.initial.mean = (Eigen::VectorXd(5) << patient.P0, patient.Q0, 0.0, 0.0, patient.mtd0()).finished();
  setting_.initial.covariance = Eigen::MatrixXd::Zero(5, 5);
  setting_.horizon = kHorizon;
  setting_.gamma = 1.0;
  setting_.tau = options.tau;
  setting_.truth.simulator = CancerLqrSimulator(options.sigma);
  setting_.truth.train_rollouts = options.train_rollouts;
  setting_.truth.eval_rollouts = options.eval_rollouts;
  setting_.truth.crn_seed = DeriveSeed(seed, 0xc1a);
  // The grid cancer domain's defaults, so the two are trained alike.
  defaults_.w_train = "0.75";
  defaults_.pw = "uniform:0.5:1";
  defaults_.pw_points = 6;
  defaults_.learning_rate = 0.1;
  defaults_.iterations = 60;
  defaults_.restarts = 4;
}

Eigen::VectorXd CancerLqrDomain::FitMle(std::uint64_t seed) const {
  // Uniform random doses in [0, 1] cover never- to always-dose regimes (as the grid's MLE).
  const auto behaviour = [](int, const Eigen::VectorXd&, double uniform) {
    return Eigen::VectorXd::Constant(1, uniform);
  };
  return FitAffineLeastSquares(*model_,
                               SampleTransitions(*setting_.truth.simulator, setting_.initial, behaviour,
                                                 options_.mle_episodes, kHorizon - 1, seed));
}

}  // namespace rdfl
