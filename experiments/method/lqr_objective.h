#pragma once
// The decision-focused objectives of experiments/method/objective.h for the soft-LQR planner
// family: Σ_terms weight · J_w(θ) over the same PreferenceTerm lists (DfTerms, RdfTerms),
// returned as the same ObjectiveValue, so that putting an LQR domain behind train /
// compare / sweep is an adapter choosing this objective instead of DecisionObjective.
//
//   J_w(θ) = return in the truth of the soft (or greedy) LQR policy planned with
//            model(θ) under R_w = Σ_k w_k r_k
// The truth is linear-Gaussian (exact return) or a simulator (Monte Carlo with common
// random numbers, differentiated pathwise by forward Jets).
#include <optional>
#include <string>
#include <vector>

#include "core/linear_gaussian_model.h"
#include "experiments/method/objective.h"
#include "solvers/linear_gaussian_return.h"
#include "solvers/monte_carlo_return.h"
#include "solvers/soft_lqr.h"

namespace rdfl {

// kAdjoint: reverse Riccati sweep (finite horizon) or the DARE's IFT, then one set of Jet
// passes through the model class for all terms. kForwardJets: Jets through plan and
// deployment, ⌈p/8⌉ passes. kFd: central differences (checks only).
enum class LqrGradMode { kAdjoint, kForwardJets, kFd };
LqrGradMode ParseLqrGradMode(const std::string& text);  // "adjoint" | "jets" | "fd"
std::string ToString(LqrGradMode mode);

struct MonteCarloTruth {
  Simulator simulator;
  CommonRandomNumbers crn;  // crn.horizon rollout steps (= a finite planner horizon)
};

// Everything of an LQR decision problem but θ and the preferences: what an LQR domain provides.
struct LqrTask {
  std::vector<QuadraticReward> bases;          // the K reward bases r_k
  SoftLqrOptions planner;                      // τ, γ, horizon (0: discounted DARE)
  LinearDeployment deployment;                 // truth, x0, γ (must equal planner.gamma), soft/greedy
  std::optional<MonteCarloTruth> monte_carlo;  // set: J by rollouts in this simulator instead
  // InputError naming the field; n, m are the model class's dimensions.
  void Validate(int n, int m) const;
};

class LqrObjective {
 public:
  // Throws InputError: task invalid, a term's preference of the wrong size, or kAdjoint
  // with a Monte Carlo truth (the adjoint needs the linear truth's value function).
  LqrObjective(const LinearGaussianModelClass& model, LqrTask task, std::vector<PreferenceTerm> terms,
               LqrGradMode mode = LqrGradMode::kAdjoint);

  ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool with_gradient) const;
  const std::vector<PreferenceTerm>& terms() const { return terms_; }

 private:
  double Value(const Eigen::VectorXd& theta, ObjectiveValue* out) const;
  Jet JetValue(const LinearGaussian<Jet>& model) const;

  // Terms whose preferences agree to 1e-12 (RDF's λ term is often a quadrature point)
  // are planned once, with their weights summed.
  struct Group {
    Preference w;
    QuadraticReward reward;  // R_w
    double weight = 0.0;     // Σ of its terms' weights
    std::vector<int> terms;
  };

  const LinearGaussianModelClass& model_;
  LqrTask task_;
  std::vector<PreferenceTerm> terms_;
  std::vector<Group> groups_;
  LqrGradMode mode_;
};

}  // namespace rdfl
