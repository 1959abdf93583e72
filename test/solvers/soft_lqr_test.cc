// The soft-LQR planner family (solvers/soft_lqr.h), its deployment in a true system
// (solvers/linear_gaussian_return.h, solvers/monte_carlo_return.h) and its three
// gradients (autodiff/lqr_gradient.h), checked against closed forms, Monte Carlo, each
// other and Ridders' finite differences.
#include "solvers/soft_lqr.h"

#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "autodiff/finite_difference.h"
#include "autodiff/lqr_gradient.h"
#include "core/affine_linear_gaussian_model.h"
#include "core/error.h"
#include "core/pw_spec.h"
#include "experiments/method/lqr_objective.h"
#include "solvers/linear_gaussian_return.h"
#include "solvers/monte_carlo_return.h"
#include "solvers/stein_equation.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

Eigen::MatrixXd RandomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = scale * normal(rng);
  return M;
}

// A mildly stable random system: A = 0.8 I + 0.15 N, B, c, Σ random.
LinearGaussian<double> RandomSystem(int n, int m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  LinearGaussian<double> s;
  s.A = 0.8 * Eigen::MatrixXd::Identity(n, n) + RandomMatrix(n, n, rng, 0.15);
  s.B = RandomMatrix(n, m, rng, 0.5);
  s.c = RandomMatrix(n, 1, rng, 0.1);
  const Eigen::MatrixXd L = RandomMatrix(n, n, rng, 0.1);
  s.Sigma = 0.01 * Eigen::MatrixXd::Identity(n, n) + L * L.transpose();
  return s;
}

// The truth: the model's system with its entries moved (a misspecified model class).
LinearGaussian<double> Perturbed(const LinearGaussian<double>& s, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  LinearGaussian<double> out = s;
  out.A += RandomMatrix(s.A.rows(), s.A.cols(), rng, 0.05);
  out.B += RandomMatrix(s.B.rows(), s.B.cols(), rng, 0.1);
  out.c += RandomMatrix(s.c.rows(), 1, rng, 0.05);
  out.Sigma *= 1.5;
  return out;
}

// −½ (z − z*)ᵀ D (z − z*) with D = diag(state weight, control weight): a tracking basis.
QuadraticReward Tracking(int n, int m, double state_weight, double control_weight, double target) {
  Eigen::VectorXd diag(n + m);
  diag << Eigen::VectorXd::Constant(n, state_weight), Eigen::VectorXd::Constant(m, control_weight);
  Eigen::VectorXd z_star = Eigen::VectorXd::Zero(n + m);
  z_star.head(n).setConstant(target);
  QuadraticReward r;
  r.H = diag.asDiagonal();
  r.h = r.H * z_star;
  r.r0 = -0.5 * z_star.dot(r.H * z_star);
  return r;
}

// Two bases that trade off: track +1 cheaply vs. track −0.5 with costly control.
std::vector<QuadraticReward> TwoBases(int n, int m) {
  return {Tracking(n, m, 1.0, 0.2, 1.0), Tracking(n, m, 0.3, 1.5, -0.5)};
}

InitialState Start(int n) {
  return {Eigen::VectorXd::LinSpaced(n, -0.5, 0.5), 0.04 * Eigen::MatrixXd::Identity(n, n)};
}

LinearDeployment Deployment(const LinearGaussian<double>& truth, double gamma, PolicyKind kind) {
  LinearDeployment d;
  d.truth = truth;
  d.initial = Start(truth.state_dim());
  d.gamma = gamma;
  d.policy = kind;
  return d;
}

SoftLqrOptions Options(double tau, double gamma, int horizon) {
  SoftLqrOptions o;
  o.tau = tau;
  o.gamma = gamma;
  o.horizon = horizon;
  return o;
}

// V(x0 ~ N(μ, S)) = −½ μᵀPμ − ½ tr(P S) + pᵀμ + v.
double ExpectedValue(const Eigen::MatrixXd& P, const Eigen::VectorXd& p, double v, const InitialState& x0) {
  return -0.5 * x0.mean.dot(P * x0.mean) - 0.5 * (P * x0.covariance).trace() + p.dot(x0.mean) + v;
}

// Entropy of N(0, C): ½ log det(2πe C).
double GaussianEntropy(const Eigen::MatrixXd& C) {
  return 0.5 * std::log(Eigen::MatrixXd(2.0 * M_PI * std::exp(1.0) * C).determinant());
}

}  // namespace

TEST_CASE("soft LQR: a 1-D system matches the textbook scalar Riccati recursion and DARE for every tau") {
  // x' = a x + b u, r = −½(q x² + ρ u²): P_t = q + γa²P' − (γabP')²/(ρ + γb²P'),
  // K_t = −γabP'/(ρ + γb²P'); the DARE's P is the positive root of
  // γb² P² + (ρ(1 − γa²) − qγb²) P − qρ = 0.
  const double a = 1.2, b = 0.5, q = 1.0, rho = 0.1, gamma = 0.95;
  LinearGaussian<double> s{Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                           Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Constant(1, 1, 0.01)};
  QuadraticReward r{Eigen::Vector2d(q, rho).asDiagonal(), Eigen::VectorXd::Zero(2), 0.0};
  for (double tau : {0.0, 1e-9, 0.7}) {
    CAPTURE(tau);
    const int H = 6;
    const SoftLqrPolicy<double> pol = PlanSoftLqr<double>(s, r, Options(tau, gamma, H), "test");
    double P = 0.0;
    for (int t = H - 1; t >= 0; --t) {
      const double K = -gamma * a * b * P / (rho + gamma * b * b * P);
      const double Pn = q + gamma * a * a * P - std::pow(gamma * a * b * P, 2) / (rho + gamma * b * b * P);
      CHECK(pol.K[t](0, 0) == doctest::Approx(K).epsilon(1e-13));
      CHECK(pol.covariance[t](0, 0) == doctest::Approx(tau / (rho + gamma * b * b * P)).epsilon(1e-13));
      P = Pn;
      CHECK(pol.P[t](0, 0) == doctest::Approx(P).epsilon(1e-13));
    }
    const double lin = rho * (1 - gamma * a * a) - q * gamma * b * b;
    const double P_dare = (-lin + std::sqrt(lin * lin + 4 * gamma * b * b * q * rho)) / (2 * gamma * b * b);
    const SoftLqrPolicy<double> dare = PlanSoftLqr<double>(s, r, Options(tau, gamma, 0), "test");
    CHECK(dare.P[0](0, 0) == doctest::Approx(P_dare).epsilon(1e-12));
    CHECK(dare.K[0](0, 0) ==
          doctest::Approx(-gamma * a * b * P_dare / (rho + gamma * b * b * P_dare)).epsilon(1e-12));
  }
}

TEST_CASE("soft LQR: as tau -> 0 the soft return tends to the greedy (standard LQR) return") {
  const LinearGaussian<double> model = RandomSystem(3, 2, 1), truth = Perturbed(model, 2);
  const QuadraticReward r = CombineQuadraticRewards(TwoBases(3, 2), PreferenceFromScalar(0.7));
  for (int horizon : {12, 0}) {
    CAPTURE(horizon);
    const double greedy = ExactReturn<double>(PlanSoftLqr<double>(model, r, Options(0.5, 0.9, horizon), "t"),
                                              r, Deployment(truth, 0.9, PolicyKind::kGreedy), "t");
    double previous_gap = INFINITY;
    for (double tau : {1e-1, 1e-3, 1e-5, 1e-8}) {
      const double soft = ExactReturn<double>(PlanSoftLqr<double>(model, r, Options(tau, 0.9, horizon), "t"),
                                              r, Deployment(truth, 0.9, PolicyKind::kSoft), "t");
      const double gap = std::abs(soft - greedy);
      CHECK(gap < previous_gap);
      previous_gap = gap;
    }
    CHECK(previous_gap < 1e-6 * std::max(1.0, std::abs(greedy)));
  }
}

TEST_CASE("soft LQR: the soft value is the model's expected reward plus tau times the policy's entropy") {
  // Deployed in its own model, V_0(x0) = J_soft + τ Σ_t γ^t H(π_t): checks v_t (the
  // log-det term) and the exact return against each other.
  const LinearGaussian<double> model = RandomSystem(3, 2, 3);
  const QuadraticReward r = CombineQuadraticRewards(TwoBases(3, 2), PreferenceFromScalar(0.4));
  const double tau = 0.6, gamma = 0.93;
  const LinearDeployment own = Deployment(model, gamma, PolicyKind::kSoft);
  const SoftLqrPolicy<double> finite = PlanSoftLqr<double>(model, r, Options(tau, gamma, 15), "t");
  double entropy = 0.0;
  for (int t = 0; t < 15; ++t) entropy += std::pow(gamma, t) * GaussianEntropy(finite.covariance[t]);
  CHECK(ExpectedValue(finite.P[0], finite.p[0], finite.v[0], own.initial) ==
        doctest::Approx(ExactReturn<double>(finite, r, own, "t") + tau * entropy).epsilon(1e-11));
  const SoftLqrPolicy<double> dare = PlanSoftLqr<double>(model, r, Options(tau, gamma, 0), "t");
  CHECK(ExpectedValue(dare.P[0], dare.p[0], dare.v[0], own.initial) ==
        doctest::Approx(ExactReturn<double>(dare, r, own, "t") +
                        tau * GaussianEntropy(dare.covariance[0]) / (1 - gamma))
            .epsilon(1e-10));
}

TEST_CASE("soft LQR: the DARE solution satisfies the DARE to 1e-10 and is stabilising") {
  for (std::uint64_t seed = 10; seed < 16; ++seed) {
    CAPTURE(seed);
    const int n = 2 + static_cast<int>(seed % 5), m = 1 + static_cast<int>(seed % 2);
    const LinearGaussian<double> model = RandomSystem(n, m, seed);
    const QuadraticReward r = CombineQuadraticRewards(TwoBases(n, m), PreferenceFromScalar(0.5));
    for (double gamma : {0.5, 0.9, 0.99}) {
      const SoftLqrPolicy<double> dare = PlanSoftLqr<double>(model, r, Options(0.3, gamma, 0), "t");
      CHECK(DareResidual(model, r, dare.P[0], gamma) <= 1e-10);
      CHECK(dare.residual <= 1e-10);
      CHECK(SpectralRadius(model.A + model.B * dare.K[0]) * std::sqrt(gamma) < 1.0);
    }
  }
}

TEST_CASE("soft LQR: the exact return equals the mean of Monte Carlo rollouts in a linear truth") {
  const LinearGaussian<double> model = RandomSystem(3, 2, 4), truth = Perturbed(model, 5);
  const QuadraticReward r = CombineQuadraticRewards(TwoBases(3, 2), PreferenceFromScalar(0.6));
  const Simulator simulator = LinearGaussianSimulator(truth);
  for (int horizon : {15, 0}) {
    for (PolicyKind kind : {PolicyKind::kSoft, PolicyKind::kGreedy}) {
      CAPTURE(horizon);
      CAPTURE(ToString(kind));
      const double gamma = 0.85;
      const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(model, r, Options(0.5, gamma, horizon), "t");
      const double exact = ExactReturn<double>(policy, r, Deployment(truth, gamma, kind), "t");
      // A stationary policy is rolled out 120 steps: the tail is below γ^120 ≈ 3e-9 of it.
      const CommonRandomNumbers crn =
          CommonRandomNumbers::Draw(7, 6000, horizon > 0 ? horizon : 120, simulator);
      const MonteCarloEstimate<double> mc =
          MonteCarloReturn<double>(policy, r, simulator, Start(3), gamma, kind, crn, "t");
      CHECK(mc.standard_error > 0);
      CHECK(std::abs(mc.mean - exact) <= 4 * mc.standard_error);
    }
  }
}

TEST_CASE("soft LQR: refusals name the control cost, the DARE, the deployment and the options") {
  const LinearGaussian<double> s{Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Constant(1, 1, 1.0),
                                 Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)};
  const QuadraticReward concave{Eigen::Vector2d(1.0, 0.5).asDiagonal(), Eigen::VectorXd::Zero(2), 0.0};
  SUBCASE("control cost not positive definite") {
    const QuadraticReward convex_u{Eigen::Vector2d(1.0, -0.5).asDiagonal(), Eigen::VectorXd::Zero(2), 0.0};
    for (int horizon : {5, 0}) {
      const std::string message = test::MessageOf<NumericalError>(
          [&] { PlanSoftLqr<double>(s, convex_u, Options(0.1, 0.9, horizon), "w1"); });
      CHECK(message.find("w1: soft LQR: control cost not positive definite") != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
    // H_uu = 0 is not enough either (the Gaussian policy would not exist).
    const QuadraticReward flat_u{Eigen::Vector2d(1.0, 0.0).asDiagonal(), Eigen::VectorXd::Zero(2), 0.0};
    CHECK(test::MessageOf<NumericalError>([&] {
            PlanSoftLqr<double>(s, flat_u, Options(0.1, 0.9, 5), "w");
          }).find("at t = 4") != std::string::npos);
  }
  SUBCASE("DARE: no stabilising solution") {
    // Uncontrollable and unstable with a state cost: the Riccati iteration diverges.
    LinearGaussian<double> stuck = s;
    stuck.B(0, 0) = 0.0;
    CHECK(test::MessageOf<NumericalError>([&] {
            PlanSoftLqr<double>(stuck, concave, Options(0.1, 0.99, 0), "d");
          }).find("d: DARE has no stabilising solution: the Riccati iteration did not converge") !=
          std::string::npos);
    // No state cost: P = 0 is a fixed point, K = 0, and ρ(A) = 2 ≥ 1/√0.3.
    const QuadraticReward effort_only{Eigen::Vector2d(0.0, 1.0).asDiagonal(), Eigen::VectorXd::Zero(2), 0.0};
    CHECK(test::MessageOf<NumericalError>([&] {
            PlanSoftLqr<double>(s, effort_only, Options(0.1, 0.3, 0), "d");
          }).find("d: DARE has no stabilising solution: spectral radius of A+BK is 2") != std::string::npos);
  }
  SUBCASE("deployment: the true closed loop is unstable") {
    const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(s, concave, Options(0.1, 0.9, 0), "p");
    LinearGaussian<double> wild = s;
    wild.A(0, 0) = 9.0;
    CHECK(test::MessageOf<NumericalError>([&] {
            ExactReturn<double>(policy, concave, Deployment(wild, 0.9, PolicyKind::kSoft), "e");
          }).find("e: deployment: the true closed loop A*+B*K has spectral radius") != std::string::npos);
  }
  SUBCASE("options and shapes") {
    CHECK(test::MessageOf<InputError>([&] {
            PlanSoftLqr<double>(s, concave, Options(-1, 0.9, 5), "o");
          }).find("tau must be >= 0") != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] {
            PlanSoftLqr<double>(s, concave, Options(0.1, 0.0, 5), "o");
          }).find("gamma must be in (0, 1]") != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] {
            PlanSoftLqr<double>(s, concave, Options(0.1, 1.0, 0), "o");
          }).find("horizon 0 (discounted DARE) needs gamma < 1") != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] {
            PlanSoftLqr<double>(s, concave, Options(0.1, 0.9, -2), "o");
          }).find("horizon must be >= 0") != std::string::npos);
    const QuadraticReward wrong{Eigen::Matrix3d::Identity(), Eigen::VectorXd::Zero(3), 0.0};
    CHECK(test::MessageOf<InputError>([&] {
            PlanSoftLqr<double>(s, wrong, Options(0.1, 0.9, 5), "o");
          }).find("o: reward: H is 3x3, expected 2x2") != std::string::npos);
    LinearGaussian<double> bad_sigma = s;
    bad_sigma.Sigma(0, 0) = -1.0;
    CHECK(test::MessageOf<InputError>([&] {
            ValidateLinearGaussian(bad_sigma, "m");
          }).find("m: Sigma must be positive semi-definite") != std::string::npos);
    const AffineLinearGaussianModel model = AffineLinearGaussianModel::AllEntries(s);
    CHECK(test::MessageOf<InputError>([&] {
            model.Evaluate(Eigen::VectorXd::Zero(2));
          }).find("theta has 2 entries, the model has 3") != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] {
            ParsePolicyKind("mean");
          }).find("--policy: unknown policy 'mean' (accepted: greedy, soft)") != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] { ParseLqrGradMode("reverse"); }).find("adjoint, jets, fd") !=
          std::string::npos);
  }
}

namespace {

// J(θ) of one preference through the checked model class, in double.
double ReturnAt(const AffineLinearGaussianModel& model, const Eigen::VectorXd& theta,
                const QuadraticReward& r, const SoftLqrOptions& o, const LinearDeployment& d) {
  return ExactReturn<double>(PlanSoftLqr<double>(model.Evaluate(theta), r, o, "t"), r, d, "t");
}

void CheckThreeGradientsAgree(int horizon, double gamma) {
  const int n = 3, m = 2;
  const LinearGaussian<double> nominal = RandomSystem(n, m, 20), truth = Perturbed(nominal, 21);
  const AffineLinearGaussianModel model = AffineLinearGaussianModel::AllEntries(nominal);
  const std::vector<QuadraticReward> bases = TwoBases(n, m);
  std::mt19937_64 rng(horizon * 100 + 7);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const Eigen::VectorXd theta = model.default_theta() + RandomMatrix(model.num_params(), 1, rng, 0.05);
    const QuadraticReward r = CombineQuadraticRewards(bases, PreferenceFromScalar(0.05 * trial));
    const SoftLqrOptions o = Options(trial % 3 == 0 ? 0.0 : 0.4, gamma, horizon);
    const LinearDeployment d = Deployment(truth, gamma, trial % 2 ? PolicyKind::kGreedy : PolicyKind::kSoft);
    const ScalarFunction f = [&](const Eigen::VectorXd& t) { return ReturnAt(model, t, r, o, d); };
    // (b)/(c) the adjoint sweep or the DARE's IFT, contracted through the model class.
    LinearGaussianAdjoint adjoint = LinearGaussianAdjoint::Zero(n, m);
    AdjointReturnInfo info;
    info.ift_residual = 1.0;
    const double J = AdjointReturn(model.Evaluate(theta), r, o, d, 1.0, "t", &adjoint, &info);
    const Eigen::VectorXd g_adjoint = ContractModelAdjoint(model, theta, adjoint);
    CHECK(info.ift_residual <= 1e-10);
    if (horizon == 0) CHECK(info.planner_residual <= 1e-10);
    // (a) forward Jets through plan and deployment.
    double J_jets = 0.0;
    const Eigen::VectorXd g_jets = ForwardJetGradient(
        model, theta,
        [&](const LinearGaussian<Jet>& s) {
          return ExactReturn<Jet>(PlanSoftLqr<Jet>(s, r, o, "t"), r, d, "t");
        },
        &J_jets);
    CHECK(J_jets == doctest::Approx(J).epsilon(1e-12));
    CHECK(J == doctest::Approx(f(theta)).epsilon(1e-14));
    CHECK(RelativeError(g_adjoint, g_jets) <= 1e-8);
    // Ridders along a random direction, within its own error estimate.
    const Eigen::VectorXd dir = RandomMatrix(model.num_params(), 1, rng, 1.0).normalized();
    const DerivativeEstimate fd =
        DifferentiateAlongLine([&](double t) { return f(theta + t * dir); }, 1e-2, {});
    const double analytic = g_adjoint.dot(dir);
    CHECK(std::abs(fd.value - analytic) <= 10 * fd.error + 1e-8 * std::max(1.0, std::abs(analytic)));
    // Taylor remainder: O(ε²).
    const TaylorTest taylor = TaylorRemainderTest(f, theta, g_adjoint, dir, 1e-2, 8);
    CHECK_MESSAGE(taylor.passed, taylor.verdict);
  }
}

}  // namespace

TEST_CASE("soft LQR gradients: adjoint, forward Jets and Ridders agree at 20 random theta (finite horizon)") {
  CheckThreeGradientsAgree(10, 0.97);
}

TEST_CASE("soft LQR gradients: IFT on the DARE, forward Jets and Ridders agree at 20 random theta") {
  CheckThreeGradientsAgree(0, 0.9);
}

TEST_CASE("soft LQR gradients: pathwise Jets through a nonlinear simulator match finite differences") {
  const int n = 2, m = 1;
  const LinearGaussian<double> nominal = RandomSystem(n, m, 30);
  const AffineLinearGaussianModel model = AffineLinearGaussianModel::AllEntries(nominal);
  // A point mass with drag and a saturating actuator: nonlinear, smooth in (x, u).
  const Simulator simulator =
      MakeSimulator(n, m, n, [](const auto& x, const auto& u, const Eigen::VectorXd& e) {
        using T = typename std::decay_t<decltype(x)>::Scalar;
        using std::tanh;
        VectorX<T> next(2);
        next(0) = x(0) + T(0.1) * x(1);
        next(1) = x(1) + T(0.1) * (T(2.0) * tanh(u(0)) - T(0.5) * x(1) * (T(1.0) + x(1) * x(1) * T(0.1))) +
                  T(0.05) * e(1);
        next(0) += T(0.02) * e(0);
        return next;
      });
  const CommonRandomNumbers crn = CommonRandomNumbers::Draw(3, 40, 12, simulator);
  const QuadraticReward r = CombineQuadraticRewards(TwoBases(n, m), PreferenceFromScalar(0.8));
  const SoftLqrOptions o = Options(0.2, 0.95, 12);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd theta = model.default_theta() + RandomMatrix(model.num_params(), 1, rng, 0.05);
    const ScalarFunction f = [&](const Eigen::VectorXd& t) {
      const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(model.Evaluate(t), r, o, "t");
      return MonteCarloReturn<double>(policy, r, simulator, Start(n), 0.95, PolicyKind::kSoft, crn, "t").mean;
    };
    double value = 0.0;
    const Eigen::VectorXd g = ForwardJetGradient(
        model, theta,
        [&](const LinearGaussian<Jet>& s) {
          return MonteCarloReturn<Jet>(PlanSoftLqr<Jet>(s, r, o, "t"), r, simulator, Start(n), 0.95,
                                       PolicyKind::kSoft, crn, "t")
              .mean;
        },
        &value);
    CHECK(value == doctest::Approx(f(theta)).epsilon(1e-13));
    const Eigen::VectorXd dir = RandomMatrix(model.num_params(), 1, rng, 1.0).normalized();
    const DerivativeEstimate fd =
        DifferentiateAlongLine([&](double t) { return f(theta + t * dir); }, 1e-2, {});
    CHECK(std::abs(fd.value - g.dot(dir)) <= 10 * fd.error + 1e-8 * std::max(1.0, std::abs(g.dot(dir))));
    CHECK_MESSAGE(TaylorRemainderTest(f, theta, g, dir, 1e-2, 8).passed, "Taylor remainder");
  }
}

TEST_CASE("LqrObjective: DF and RDF terms, every gradient mode agrees and the value is the weighted sum") {
  const int n = 3, m = 2;
  const LinearGaussian<double> nominal = RandomSystem(n, m, 40);
  const AffineLinearGaussianModel model = AffineLinearGaussianModel::AllEntries(nominal);
  for (int horizon : {8, 0}) {
    CAPTURE(horizon);
    LqrTask task;
    task.bases = TwoBases(n, m);
    task.planner = Options(0.3, 0.9, horizon);
    task.deployment = Deployment(Perturbed(nominal, 41), 0.9, PolicyKind::kSoft);
    const Preference w = PreferenceFromScalar(0.75);
    const std::vector<PreferenceTerm> rdf = RdfTerms(MakeQuadrature({"uniform:0.5:1", 5}), w, 0.5);
    const Eigen::VectorXd theta = model.default_theta();
    const ObjectiveValue adjoint =
        LqrObjective(model, task, rdf, LqrGradMode::kAdjoint).Evaluate(theta, true);
    const ObjectiveValue jets =
        LqrObjective(model, task, rdf, LqrGradMode::kForwardJets).Evaluate(theta, true);
    const ObjectiveValue fd = LqrObjective(model, task, rdf, LqrGradMode::kFd).Evaluate(theta, true);
    double sum = 0.0;
    for (std::size_t i = 0; i < rdf.size(); ++i) sum += rdf[i].weight * adjoint.terms[i].J;
    CHECK(adjoint.value == doctest::Approx(sum).epsilon(1e-14));
    CHECK(jets.value == doctest::Approx(adjoint.value).epsilon(1e-12));
    CHECK(RelativeError(adjoint.gradient, jets.gradient) <= 1e-8);
    CHECK(RelativeError(adjoint.gradient, fd.gradient) <= 1e-6);
    CHECK(adjoint.health.jet_passes == 3);  // 18 parameters: the model-class contraction only
    CHECK(adjoint.profile.groups == 5);     // w_train = 0.75 is a quadrature point: planned once
    CHECK(rdf.size() == 6);
    CHECK(adjoint.terms.size() == 6);
    CHECK(adjoint.terms[5].J == adjoint.terms[2].J);
    CHECK(adjoint.health.max_adjoint_residual <= 1e-10);
    CHECK(jets.health.jet_passes == 3);
    const ObjectiveValue df = LqrObjective(model, task, DfTerms(w)).Evaluate(theta, false);
    CHECK(df.value == doctest::Approx(ReturnAt(model, theta, CombineQuadraticRewards(task.bases, w),
                                               task.planner, task.deployment))
                          .epsilon(1e-14));
  }
  LqrTask bad;
  bad.bases = TwoBases(n, m);
  bad.planner = Options(0.3, 0.9, 8);
  bad.deployment = Deployment(Perturbed(nominal, 41), 0.8, PolicyKind::kSoft);
  CHECK(test::MessageOf<InputError>([&] {
          LqrObjective(model, bad, DfTerms(PreferenceFromScalar(0.5)));
        }).find("deployment.gamma (0.8) must equal planner.gamma (0.9)") != std::string::npos);
}
