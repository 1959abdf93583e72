#include "domains/common/lqr_mle.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"

namespace rdfl {

Eigen::VectorXd BehaviourDraws::Normals(int n) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = Normal();
  return v;
}

BehaviourPolicy GaussianBehaviour(double control_std, int control_dim) {
  if (!(control_std >= 0) || !std::isfinite(control_std))
    throw InputError(Cat("sample transitions: control_std must be finite and >= 0 (got ", control_std, ")"));
  return [control_std, control_dim](int, const Eigen::VectorXd&, BehaviourDraws& draws) {
    return Eigen::VectorXd(control_std * draws.Normals(control_dim));
  };
}

std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const BehaviourPolicy& behaviour, int episodes, int horizon,
                                             std::uint64_t seed, EpisodeStreams streams) {
  if (episodes < 1 || horizon < 1)
    throw InputError(
        Cat("sample transitions: episodes and horizon must be >= 1 (got ", episodes, ", ", horizon, ")"));
  initial.Validate(simulator.state_dim, "sample transitions");
  // x0 = mean + root z with root rootᵀ = covariance, by eigen-decomposition: the covariance may
  // be singular (a point mass, or a deterministic component).
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(initial.covariance);
  const Eigen::MatrixXd root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  // One normal distribution for every draw of the sample (it caches the second value of a
  // pair), whichever stream it reads.
  std::normal_distribution<double> normal(0.0, 1.0);
  Rng one_stream(DeriveSeed(seed, 0x1a5));
  std::optional<Rng> episode_stream;
  BehaviourDraws draws(&one_stream, &normal);
  std::vector<LqrTransition> data;
  data.reserve(static_cast<std::size_t>(episodes) * static_cast<std::size_t>(horizon));
  for (int e = 0; e < episodes; ++e) {
    if (streams == EpisodeStreams::kPerEpisode) {
      episode_stream.emplace(DeriveSeed(seed, static_cast<std::uint64_t>(e)));
      draws.set_rng(&*episode_stream);
    }
    Eigen::VectorXd x = initial.mean + root * draws.Normals(simulator.state_dim);
    for (int t = 0; t < horizon; ++t) {
      const Eigen::VectorXd u = behaviour(t, x, draws);
      if (u.size() != simulator.control_dim)
        throw InputError(Cat("sample transitions: the behaviour policy gave ", u.size(), " controls for ",
                             simulator.control_dim));
      Eigen::VectorXd next = simulator.step(x, u, draws.Normals(simulator.noise_dim));
      data.push_back({x, u, next});
      x = std::move(next);
    }
  }
  return data;
}

std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const UniformBehaviourPolicy& behaviour, int episodes,
                                             int horizon, std::uint64_t seed, EpisodeStreams streams) {
  return SampleTransitions(simulator, initial,
                           BehaviourPolicy([&](int t, const Eigen::VectorXd& x, BehaviourDraws& draws) {
                             return behaviour(t, x, draws.Uniform());
                           }),
                           episodes, horizon, seed, streams);
}

namespace {

// x' predicted by (A, B, c) at one transition.
Eigen::VectorXd Predict(const LinearGaussian<double>& s, const LqrTransition& d) {
  return s.A * d.x + s.B * d.u + s.c;
}

// (A, B, c)(θ) without the bounds check: θ = 0 and the unit vectors may be outside the box.
LinearGaussian<double> EvaluateRaw(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta) {
  LinearGaussian<double> s;
  model.Evaluate(theta.data(), &s);
  return s;
}

}  // namespace

Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<LqrTransition>& data, const std::string& where) {
  const int p = model.num_params(), n = model.state_dim();
  if (data.empty()) throw InputError(Cat(where, ": no transitions to fit"));
  const LinearGaussian<double> base = EvaluateRaw(model, Eigen::VectorXd::Zero(p));
  std::vector<LinearGaussian<double>> direction;
  for (int i = 0; i < p; ++i) {
    LinearGaussian<double> s = EvaluateRaw(model, Eigen::VectorXd::Unit(p, i));
    s.A -= base.A;
    s.B -= base.B;
    s.c -= base.c;
    direction.push_back(std::move(s));
  }
  // Affinity, at the default θ: (A, B, c)(θ) must equal base + Σ θ_i direction_i.
  const Eigen::VectorXd theta0 = model.default_theta();
  const LinearGaussian<double> check = EvaluateRaw(model, theta0);
  LinearGaussian<double> affine = base;
  for (int i = 0; i < p; ++i) {
    affine.A += theta0[i] * direction[i].A;
    affine.B += theta0[i] * direction[i].B;
    affine.c += theta0[i] * direction[i].c;
  }
  const double scale = 1.0 + check.A.cwiseAbs().maxCoeff() + check.B.cwiseAbs().maxCoeff();
  if ((check.A - affine.A).cwiseAbs().maxCoeff() > 1e-9 * scale ||
      (check.B - affine.B).cwiseAbs().maxCoeff() > 1e-9 * scale ||
      (check.c - affine.c).cwiseAbs().maxCoeff() > 1e-9 * (1.0 + check.c.cwiseAbs().maxCoeff()))
    throw InputError(Cat(where,
                         ": least squares needs a model class affine in theta (A, B, c at the default "
                         "theta differ from the affine reconstruction)"));
  const Eigen::Index rows = static_cast<Eigen::Index>(data.size()) * n;
  Eigen::MatrixXd X(rows, p);
  Eigen::VectorXd y(rows);
  for (std::size_t k = 0; k < data.size(); ++k) {
    const LqrTransition& d = data[k];
    if (d.x.size() != n || d.next.size() != n || d.u.size() != model.control_dim())
      throw InputError(Cat(where, ": transition ", k, " has the wrong sizes"));
    const Eigen::Index r = static_cast<Eigen::Index>(k) * n;
    y.segment(r, n) = d.next - Predict(base, d);
    for (int i = 0; i < p; ++i) X.block(r, i, n, 1) = Predict(direction[i], d);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < p)
    throw InputError(Cat(where, ": the transitions identify only ", qr.rank(), " of the ", p,
                         " parameters (rank-deficient least squares; a behaviour policy that varies the "
                         "controls more is needed)"));
  const Eigen::VectorXd theta = qr.solve(y);
  if (!theta.allFinite()) throw NumericalError(Cat(where, ": least squares gave a non-finite theta"));
  return theta.cwiseMax(model.lower_bounds()).cwiseMin(model.upper_bounds());
}

}  // namespace rdfl
