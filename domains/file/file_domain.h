#pragma once
// "file": an MDP brought in as files, for people who build their MDP in Python.
// `--domain file --domain-option dir=PATH` reads, from PATH,
//   problem.json              {"n": states, "m": actions, "gamma": γ in (0, 1], "tau": τ > 0}
//   P_true.mtx                the true transitions, (n·m) × n, row s·m + a
//   K_0.mtx … K_{J−1}.mtx     model kernels, each (n·m) × n with rows of probabilities
//   rewards.mtx               reward bases, (n·m) × K
//   d0.mtx                    start distribution, n × 1 (or 1 × n), summing to one
// all Matrix Market (coordinate or array, real general). The model class is the
// mixture P_θ = Σ_j softmax(θ)_j K_j on the union of the kernels' patterns, θ ∈ [−10, 10]^J,
// default θ = 0 (the uniform mixture). Without dir, a built-in 3-state example in
// the same layout (so the domain can be created with no options, like every other).
#include <memory>
#include <string>

#include "core/basic_domain.h"
#include "domains/file/matrix_market.h"

namespace rdfl {

class KernelMixtureModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  explicit KernelMixtureModel(std::vector<TransitionsD> kernels);  // kernels on one shared pattern
  int num_params() const override { return static_cast<int>(kernels_.size()); }
  std::vector<std::string> param_names() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(num_params(), -10.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(num_params(), 10.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Zero(num_params()); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }
  const std::vector<TransitionsD>& kernels() const { return kernels_; }

 private:
  std::vector<TransitionsD> kernels_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

// The file domain's contents once read, from files (FileDomain(dir)) or from memory (the
// Python module's rdfl.TabularDomain builds one from NumPy/SciPy arrays). Every check of
// the files (sizes, probabilities, rows <= 1, d0) happens in the constructor below, on
// this, so both sources are validated alike; `name` of each matrix is used in messages.
struct NamedMatrix {
  std::string name;
  MatrixMarket matrix;
};
struct FileDomainInput {
  std::string problem_name;  // names n, m, gamma, tau in messages
  int n = 0, m = 0;
  double gamma = 1.0, tau = 1.0;
  // problem.json's optional "terminates": "none" (the default: every row of P* and of each
  // kernel sums to one), "any", or a list of rows s·m + a whose missing mass terminates.
  Termination termination;
  NamedMatrix P_true, rewards, d0;
  std::vector<NamedMatrix> kernels;
  std::string rewards_label;  // reward basis k is named "column k of <rewards_label>"
};

class FileDomain final : public BasicDomain<KernelMixtureModel> {
 public:
  explicit FileDomain(const std::string& dir);  // "" = the built-in example
  explicit FileDomain(const FileDomainInput& input);
  DomainDefaults defaults() const override;  // valid for the files' K (defaults_for_bases.h)
  // Expected transition counts of P* under uniform (s, a), fitted by count MLE.
  Eigen::VectorXd FitMle(std::uint64_t seed) const override;
};

}  // namespace rdfl
