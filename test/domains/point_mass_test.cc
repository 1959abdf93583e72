// The point-mass LQR domain's pieces (domains/point_mass/): option checks, the pathwise
// Monte Carlo gradient (forward Jets vs finite differences and the Taylor remainder), the
// least-squares MLE on a linear truth, and a short DF run measured against θ_MLE.
#include <doctest/doctest.h>

#include <random>

#include "autodiff/finite_difference.h"
#include "core/adam.h"
#include "core/error.h"
#include "core/pw_spec.h"
#include "domains/common/lqr_mle.h"
#include "test/fixtures/point_mass_lqr_task.h"
#include "test/test_util.h"

using namespace rdfl;

namespace {

PointMassOptions FastOptions() {
  PointMassOptions o;
  o.rollouts = 8;  // the gradient identities hold for any fixed sample
  return o;
}

// A model class that is not affine in θ (for the least-squares refusal).
class SquaredGain : public LinearGaussianModelClass {
 public:
  int num_params() const override { return 1; }
  int state_dim() const override { return 1; }
  int control_dim() const override { return 1; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -5); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 5); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(1, 2); }
  RDFL_LINEAR_GAUSSIAN_MODEL_SCALARS()
};
template <class T>
void SquaredGain::EvaluateT(const T* theta, LinearGaussian<T>* out) const {
  out->A = MatrixX<T>::Identity(1, 1);
  out->B = MatrixX<T>::Constant(1, 1, theta[0] * theta[0]);
  out->c = VectorX<T>::Zero(1);
  out->Sigma = MatrixX<T>::Zero(1, 1);
}
RDFL_DEFINE_LINEAR_GAUSSIAN_MODEL_SCALARS(SquaredGain)

}  // namespace

TEST_CASE("point mass: every option is checked, naming the field") {
  const std::vector<std::pair<std::string, std::function<void(PointMassOptions*)>>> cases = {
      {"dt", [](PointMassOptions* o) { o->dt = 0; }},
      {"mass", [](PointMassOptions* o) { o->mass = -1; }},
      {"quadratic_drag", [](PointMassOptions* o) { o->quadratic_drag = -0.1; }},
      {"linear_drag", [](PointMassOptions* o) { o->linear_drag = std::nan(""); }},
      {"speed_floor", [](PointMassOptions* o) { o->speed_floor = 0; }},
      {"velocity_noise", [](PointMassOptions* o) { o->velocity_noise = -1; }},
      {"horizon", [](PointMassOptions* o) { o->horizon = 51; }},
      {"target_a", [](PointMassOptions* o) { o->target_b(1) = INFINITY; }},
      {"position_weight", [](PointMassOptions* o) { o->position_weight = 0; }},
      {"velocity_weight", [](PointMassOptions* o) { o->velocity_weight = -1; }},
      {"control_weight", [](PointMassOptions* o) { o->control_weight = 0; }},
      {"tau", [](PointMassOptions* o) { o->tau = -1; }},
      {"rollouts", [](PointMassOptions* o) { o->rollouts = 1; }},
  };
  for (const auto& [field, spoil] : cases) {
    CAPTURE(field);
    PointMassOptions o;
    spoil(&o);
    CHECK(test::MessageOf<InputError>([&] { MakePointMassTask(o); }).find(field) != std::string::npos);
    CHECK(test::MessageOf<InputError>([&] { PointMassModel{o}; }).find(field) != std::string::npos);
  }
  PointMassOptions fine;
  CHECK_NOTHROW(MakePointMassTask(fine).Validate(4, 2));
}

TEST_CASE("point mass: pathwise Jet gradients of the Monte Carlo objective at 20 random theta and w") {
  const PointMassOptions o = FastOptions();
  const PointMassModel model(o);
  const LqrTask task = MakePointMassTask(o);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> drag(0.2, 3.0), gain(0.5, 2.0), weight(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    CAPTURE(trial);
    const Eigen::VectorXd theta = Eigen::Vector3d(drag(rng), drag(rng), gain(rng));
    // DF at a random w, or an RDF objective (3 points of a random interval) every third trial.
    const Preference w = PreferenceFromScalar(weight(rng));
    const double lo = 0.5 * weight(rng);
    const std::vector<PreferenceTerm> terms =
        trial % 3 == 0 ? RdfTerms(MakeQuadrature({Cat("uniform:", lo, ":", lo + 0.5), 3}), w, 0.5)
                       : DfTerms(w);
    const LqrObjective jets(model, task, terms, LqrGradMode::kForwardJets);
    const LqrObjective fd(model, task, terms, LqrGradMode::kFd);
    const ObjectiveValue v = jets.Evaluate(theta, true);
    const ScalarFunction f = [&](const Eigen::VectorXd& t) { return jets.Evaluate(t, false).value; };
    CHECK(v.value == doctest::Approx(f(theta)).epsilon(1e-13));
    CHECK(RelativeError(v.gradient, fd.Evaluate(theta, true).gradient) <= 1e-6);
    std::normal_distribution<double> normal;
    const Eigen::VectorXd dir = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const DerivativeEstimate ridders =
        DifferentiateAlongLine([&](double t) { return f(theta + t * dir); }, 0.1, {});
    const double analytic = v.gradient.dot(dir);
    CHECK(std::abs(ridders.value - analytic) <=
          10 * ridders.error + 1e-8 * std::max(1.0, std::abs(analytic)));
    const TaylorTest taylor = TaylorRemainderTest(f, theta, v.gradient, dir, 0.05, 8);
    CHECK_MESSAGE(taylor.passed, taylor.verdict);
  }
}

TEST_CASE("point mass: least squares recovers a linear truth's parameters") {
  PointMassOptions o;
  o.quadratic_drag = 0.0;
  o.linear_drag = 0.8;
  o.mass = 1.25;  // gain 0.8
  o.velocity_noise = 0.0;
  const Eigen::Vector3d truth(0.8, 0.8, 0.8);
  CHECK((PointMassMle(o, 3, 5) - truth).cwiseAbs().maxCoeff() <= 1e-10);  // noise-free: exact
  o.velocity_noise = 0.02;
  const Eigen::VectorXd noisy = PointMassMle(o, 20, 5);
  MESSAGE("linear truth (0.8, 0.8, 0.8), noisy fit: ", noisy.transpose());
  CHECK((noisy - truth).cwiseAbs().maxCoeff() <= 0.1);
  // The quadratic-drag truth: a linear drag somewhere between rest and the data's speeds.
  const Eigen::VectorXd mle = PointMassMle(PointMassOptions{});
  MESSAGE("quadratic-drag truth, theta_MLE = ", mle.transpose());
  CHECK(mle(0) > 0.0);
  CHECK(mle(1) > 0.0);
}

TEST_CASE("point mass: least squares refuses a non-affine model class and data that identify too little") {
  const Simulator linear =
      LinearGaussianSimulator({Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Ones(1, 1),
                               Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)});
  const InitialState x0{Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Identity(1, 1)};
  const auto data =
      SampleTransitions(linear, x0, GaussianBehaviour(1.0, 1), 2, 5, 1, EpisodeStreams::kPerEpisode);
  CHECK(test::MessageOf<InputError>([&] {
          FitAffineLeastSquares(SquaredGain(), data, "fit");
        }).find("affine in theta") != std::string::npos);
  const PointMassOptions o;
  const auto no_control = SampleTransitions(MakePointMassSimulator(o), PointMassInitialState(),
                                            GaussianBehaviour(0.0, 2), 2, 5, 1, EpisodeStreams::kPerEpisode);
  CHECK(test::MessageOf<InputError>([&] {
          FitAffineLeastSquares(PointMassModel(o), no_control, "fit");
        }).find("rank-deficient") != std::string::npos);
}

TEST_CASE("point mass: a short DF run from theta_MLE, measured against MLE at w_train") {
  const PointMassOptions o;
  const PointMassModel model(o);
  const DomainDefaults defaults = PointMassDefaults();
  const Preference w_train = ParsePreference(defaults.w_train, 2, "--w-train");
  const LqrObjective df(model, MakePointMassTask(o), DfTerms(w_train), LqrGradMode::kForwardJets);
  const Eigen::VectorXd mle = PointMassMle(o);
  AdamOptions adam;
  adam.iterations = 20;
  adam.learning_rate = defaults.learning_rate;
  const AdamResult result = MaximizeAdam(
      [&](const Eigen::VectorXd& t) {
        const ObjectiveValue v = df.Evaluate(t, true);
        return ValueAndGradient{v.value, v.gradient};
      },
      mle, model.lower_bounds(), model.upper_bounds(), adam, "point mass DF");
  MESSAGE("J(w_train): MLE ", result.start_value, " at ", mle.transpose(), "; DF ", result.value, " at ",
          result.theta.transpose());
  CHECK(result.value >= result.start_value);  // the best iterate is kept
  CHECK(result.start_gradient_norm > 0.0);    // the objective moves with theta
}

TEST_CASE("point mass: RDF from theta_MLE, and each theta's return across w (measured, printed)") {
  const PointMassOptions o;
  const PointMassModel model(o);
  const LqrTask task = MakePointMassTask(o);
  const DomainDefaults defaults = PointMassDefaults();
  const Preference w_train = ParsePreference(defaults.w_train, 2, "--w-train");
  const auto rdf_terms =
      RdfTerms(MakeQuadrature({defaults.pw, defaults.pw_points}), w_train, defaults.lambda);
  const LqrObjective rdf(model, task, rdf_terms, LqrGradMode::kForwardJets);
  const Eigen::VectorXd mle = PointMassMle(o);
  AdamOptions adam;
  adam.iterations = 10;
  adam.learning_rate = defaults.learning_rate;
  const AdamResult result = MaximizeAdam(
      [&](const Eigen::VectorXd& t) {
        const ObjectiveValue v = rdf.Evaluate(t, true);
        return ValueAndGradient{v.value, v.gradient};
      },
      mle, model.lower_bounds(), model.upper_bounds(), adam, "point mass RDF");
  CHECK(result.value >= result.start_value);
  MESSAGE("RDF objective: MLE ", result.start_value, "; RDF ", result.value, " at ",
          result.theta.transpose());
  for (double w : {0.0, 0.5, 1.0}) {
    const LqrObjective at_w(model, task, DfTerms(PreferenceFromScalar(w)), LqrGradMode::kForwardJets);
    MESSAGE("J(w = ", w, "): MLE ", at_w.Evaluate(mle, false).value, ", RDF ",
            at_w.Evaluate(result.theta, false).value);
  }
}

TEST_CASE("lqr MLE sampler: m-dimensional behaviour controls, per-episode streams, wrong sizes refused") {
  const PointMassOptions o;
  const Simulator truth = MakePointMassSimulator(o);
  const auto sample = [&](int episodes, EpisodeStreams streams) {
    return SampleTransitions(truth, PointMassInitialState(), GaussianBehaviour(1.0, 2), episodes, 5, 3,
                             streams);
  };
  const auto per_episode = sample(3, EpisodeStreams::kPerEpisode);
  REQUIRE(per_episode.size() == 15);
  for (const auto& t : per_episode) CHECK(t.u.size() == 2);
  CHECK(per_episode[0].u(0) != per_episode[0].u(1));  // two draws per step, not one repeated
  // Per-episode streams: the first episode of a three-episode sample is the one-episode sample.
  const auto one = sample(1, EpisodeStreams::kPerEpisode);
  for (std::size_t k = 0; k < one.size(); ++k) CHECK(one[k].next == per_episode[k].next);
  CHECK(sample(3, EpisodeStreams::kOneStream)[5].x != per_episode[5].x);
  // A behaviour giving the wrong number of controls is named.
  const BehaviourPolicy scalar = [](int, const Eigen::VectorXd&, BehaviourDraws& d) {
    return Eigen::VectorXd::Constant(1, d.Uniform());
  };
  CHECK(test::MessageOf<InputError>([&] {
          SampleTransitions(truth, PointMassInitialState(), scalar, 1, 2, 1);
        }).find("gave 1 controls for 2") != std::string::npos);
}
