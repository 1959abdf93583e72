#include "domains/point_mass/affine_least_squares.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {
namespace {

LinearGaussian<double> EvaluateRaw(const LinearGaussianModelClass& model, const Eigen::VectorXd& theta) {
  LinearGaussian<double> out;
  model.Evaluate(theta.data(), &out);  // unchecked: θ = 0 and unit vectors may be out of bounds
  return out;
}

Eigen::VectorXd Apply(const LinearGaussian<double>& s, const ContinuousTransition& t) {
  return s.A * t.x + s.B * t.u + s.c;
}

double Distance(const LinearGaussian<double>& a, const LinearGaussian<double>& b) {
  return std::max({(a.A - b.A).cwiseAbs().maxCoeff(), (a.B - b.B).cwiseAbs().maxCoeff(),
                   (a.c - b.c).cwiseAbs().maxCoeff()});
}

}  // namespace

std::vector<ContinuousTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                                    double control_std, int episodes, int steps,
                                                    std::uint64_t seed) {
  if (episodes < 1 || steps < 1)
    throw InputError(
        Cat("sample transitions: episodes and steps must be >= 1 (got ", episodes, ", ", steps, ")"));
  if (!(control_std >= 0) || !std::isfinite(control_std))
    throw InputError(Cat("sample transitions: control_std must be >= 0 (got ", control_std, ")"));
  initial.Validate(simulator.state_dim, "sample transitions");
  // L Lᵀ = covariance by eigen-decomposition: the covariance may be singular.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(initial.covariance);
  const Eigen::MatrixXd root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  std::normal_distribution<double> normal;
  std::vector<ContinuousTransition> out;
  for (int episode = 0; episode < episodes; ++episode) {
    Rng rng(DeriveSeed(seed, static_cast<std::uint64_t>(episode)));
    auto draw = [&](int size) {
      Eigen::VectorXd v(size);
      for (int i = 0; i < size; ++i) v(i) = normal(rng);
      return v;
    };
    Eigen::VectorXd x = initial.mean + root * draw(simulator.state_dim);
    for (int t = 0; t < steps; ++t) {
      const Eigen::VectorXd u = control_std * draw(simulator.control_dim);
      const Eigen::VectorXd next = simulator.step(x, u, draw(simulator.noise_dim));
      out.push_back({x, u, next});
      x = next;
    }
  }
  return out;
}

Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<ContinuousTransition>& transitions,
                                      const std::string& where) {
  const int p = model.num_params(), n = model.state_dim();
  if (transitions.empty()) throw InputError(Cat(where, ": no transitions to fit"));
  // The affine structure f(θ) = f(0) + Σ_i θ_i (f(e_i) − f(0)), checked at the default θ.
  const LinearGaussian<double> base = EvaluateRaw(model, Eigen::VectorXd::Zero(p));
  std::vector<LinearGaussian<double>> directions;
  LinearGaussian<double> rebuilt = base;
  const Eigen::VectorXd theta0 = model.default_theta();
  for (int i = 0; i < p; ++i) {
    LinearGaussian<double> d = EvaluateRaw(model, Eigen::VectorXd::Unit(p, i));
    d.A -= base.A;
    d.B -= base.B;
    d.c -= base.c;
    rebuilt.A += theta0(i) * d.A;
    rebuilt.B += theta0(i) * d.B;
    rebuilt.c += theta0(i) * d.c;
    directions.push_back(std::move(d));
  }
  const LinearGaussian<double> at_default = EvaluateRaw(model, theta0);
  if (Distance(rebuilt, at_default) > 1e-9 * std::max(1.0, at_default.A.cwiseAbs().maxCoeff()))
    throw InputError(Cat(where,
                         ": least squares needs a model class affine in theta (A, B, c at the default "
                         "theta differ from the affine reconstruction)"));
  const Eigen::Index rows = static_cast<Eigen::Index>(transitions.size()) * n;
  Eigen::MatrixXd design(rows, p);
  Eigen::VectorXd target(rows);
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    const ContinuousTransition& t = transitions[k];
    if (t.x.size() != n || t.next.size() != n || t.u.size() != model.control_dim())
      throw InputError(Cat(where, ": transition ", k, " has the wrong sizes"));
    const Eigen::Index row = static_cast<Eigen::Index>(k) * n;
    target.segment(row, n) = t.next - Apply(base, t);
    for (int i = 0; i < p; ++i) design.block(row, i, n, 1) = Apply(directions[i], t);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  if (qr.rank() < p)
    throw InputError(Cat(where, ": the transitions identify only ", qr.rank(), " of the ", p,
                         " parameters (rank-deficient least squares)"));
  const Eigen::VectorXd theta = qr.solve(target);
  if (!theta.allFinite()) throw NumericalError(Cat(where, ": least squares gave a non-finite theta"));
  return theta.cwiseMax(model.lower_bounds()).cwiseMin(model.upper_bounds());
}

}  // namespace rdfl
