#pragma once
// θ_MLE of an LQR domain (paper Eq 2): transitions sampled in the truth under a
// behaviour policy, then least squares for a model class that is affine in θ,
//   x' ≈ A_θ x + B_θ u + c_θ,   (A, B, c)(θ) = (A, B, c)(0) + Σ_i θ_i ∂(A, B, c)/∂θ_i,
// i.e. argmin_θ Σ ‖x' − A_θ x − B_θ u − c_θ‖², the Gaussian likelihood's mean with an
// isotropic Σ. The directions are read off the model class itself (θ = 0 and unit
// vectors), so an author writes no fitting code; a model that is not affine is refused.
// The one sampler and fitter of every LQR domain (cancer-lqr, linear-lqr, point-mass).
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/linear_gaussian.h"
#include "core/linear_gaussian_model.h"
#include "core/rng.h"
#include "core/simulator.h"

namespace rdfl {

struct LqrTransition {
  Eigen::VectorXd x, u, next;
};

// The random numbers a behaviour policy draws its control from: the sampler's own
// streams, so that a policy may take any number of draws per step (one uniform dose, or
// an m-dimensional Gaussian force) and a sample is reproducible from its seed.
class BehaviourDraws {
 public:
  double Uniform() { return uniform_(*rng_); }   // U(0, 1)
  double Normal() { return (*normal_)(*rng_); }  // N(0, 1)
  Eigen::VectorXd Normals(int n);                // n independent N(0, 1)

  BehaviourDraws(Rng* rng, std::normal_distribution<double>* normal) : rng_(rng), normal_(normal) {}
  void set_rng(Rng* rng) { rng_ = rng; }

 private:
  Rng* rng_;
  std::normal_distribution<double>* normal_;  // shared with the state and noise draws
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// The control at step t of an episode in state x.
using BehaviourPolicy =
    std::function<Eigen::VectorXd(int t, const Eigen::VectorXd& x, BehaviourDraws& draws)>;
// The same from one uniform per step (the form cancer-lqr and linear-lqr use).
using UniformBehaviourPolicy =
    std::function<Eigen::VectorXd(int t, const Eigen::VectorXd& x, double uniform01)>;
// u ~ N(0, std² I_m) at every step, whatever the state.
BehaviourPolicy GaussianBehaviour(double control_std, int control_dim);

// Where the episodes draw their random numbers: one stream for the whole sample, or a
// stream per episode (episode e from DeriveSeed(seed, e), so the first k episodes of a
// larger sample are the same transitions).
enum class EpisodeStreams { kOneStream, kPerEpisode };

// `episodes` rollouts of `horizon` steps in `simulator` from x0 ~ `initial` (x0 = mean +
// V √Λ z for covariance V Λ Vᵀ: a singular covariance is fine), noise N(0, I), the control
// from `behaviour`; reproducible from `seed`. InputError on episodes or horizon < 1, an
// invalid initial state, or a control of the wrong size.
std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const BehaviourPolicy& behaviour, int episodes, int horizon,
                                             std::uint64_t seed,
                                             EpisodeStreams streams = EpisodeStreams::kOneStream);
std::vector<LqrTransition> SampleTransitions(const Simulator& simulator, const InitialState& initial,
                                             const UniformBehaviourPolicy& behaviour, int episodes,
                                             int horizon, std::uint64_t seed,
                                             EpisodeStreams streams = EpisodeStreams::kOneStream);

// Least squares of the transitions for an affine model class, clamped to its box.
// InputError naming `where` if the model is not affine in θ (checked at its default θ),
// a transition has the wrong sizes, or the data do not determine θ (rank-deficient).
Eigen::VectorXd FitAffineLeastSquares(const LinearGaussianModelClass& model,
                                      const std::vector<LqrTransition>& data,
                                      const std::string& where = "MLE");

}  // namespace rdfl
