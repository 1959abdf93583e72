// The soft-LQR family behind DecisionDomain: LqrObjective (experiments/method/lqr_objective.h)
// for training, and the deployed return of the planned (soft or greedy) LQR policy in
// the domain's truth: exact for a linear-Gaussian truth, Monte Carlo over its own fixed
// common random numbers (not the training draw) for a simulator.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rng.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/lqr_objective.h"

namespace rdfl {

namespace {

bool SameGmres(const GmresOptions& a, const GmresOptions& b) {
  return a.tolerance == b.tolerance && a.max_iterations == b.max_iterations && a.restart == b.restart;
}

// The tabular solver flags that were moved from their defaults.
std::vector<std::string> TabularOnlyFlags(const ObjectiveOptions& o) {
  const ObjectiveOptions d;
  std::vector<std::string> flags;
  if (o.planner.method != d.planner.method) flags.push_back("--planner");
  if (o.planner.lu != d.planner.lu) flags.push_back("--lu");
  if (o.planner.tolerance != d.planner.tolerance) flags.push_back("--tolerance");
  if (o.threads != d.threads) flags.push_back("--threads");
  if (o.reuse.enabled != d.reuse.enabled) flags.push_back("--reuse");
  if (o.reuse.chains != d.reuse.chains) flags.push_back("--chains");
  if (o.reuse.preconditioning != d.reuse.preconditioning) flags.push_back("--preconditioner");
  if (!SameGmres(o.reuse.krylov, d.reuse.krylov)) flags.push_back("--krylov-tolerance/--krylov-iterations");
  if (!SameGmres(o.reuse.ilu_krylov, d.reuse.ilu_krylov)) flags.push_back("--ilu-iterations");
  if (o.reuse.refresh_after != d.reuse.refresh_after) flags.push_back("--refresh-after");
  return flags;
}

// ift: the family's exact gradient (the adjoint with a linear truth; with a simulator,
// whose return has no adjoint here, the exact pathwise gradient by forward Jets);
// unroll: forward Jets through plan and deployment; fd: central differences.
LqrGradMode LqrMode(GradMode mode, bool monte_carlo) {
  switch (mode) {
    case GradMode::kIft:
      return monte_carlo ? LqrGradMode::kForwardJets : LqrGradMode::kAdjoint;
    case GradMode::kUnroll:
      return LqrGradMode::kForwardJets;
    case GradMode::kFd:
      return LqrGradMode::kFd;
  }
  return LqrGradMode::kAdjoint;
}

class LqrTrainingObjective final : public TrainingObjective {
 public:
  LqrTrainingObjective(const LinearGaussianModelClass& model, LqrTask task, std::vector<PreferenceTerm> terms,
                       LqrGradMode mode)
      : objective_(model, std::move(task), std::move(terms), mode) {}
  ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool with_gradient) override {
    return objective_.Evaluate(theta, with_gradient);
  }

 private:
  LqrObjective objective_;
};

class LqrDecisionDomain : public DecisionDomain {
 public:
  explicit LqrDecisionDomain(const LqrDomain& domain) : domain_(domain) {
    const LqrSetting& s = domain_.setting();
    if (s.truth.simulator) {
      train_crn_ = CommonRandomNumbers::Draw(DeriveSeed(s.truth.crn_seed, 1), s.truth.train_rollouts,
                                             s.horizon, *s.truth.simulator);
      eval_crn_ = CommonRandomNumbers::Draw(DeriveSeed(s.truth.crn_seed, 2), s.truth.eval_rollouts, s.horizon,
                                            *s.truth.simulator);
    }
  }
  DomainFamily family() const override { return DomainFamily::kLqr; }
  int num_bases() const override { return domain_.num_bases(); }
  std::vector<std::string> basis_names() const override { return domain_.setting().basis_names; }
  double default_tau() const override { return domain_.setting().tau; }
  double gamma() const override { return domain_.setting().gamma; }
  DomainDefaults defaults() const override { return domain_.defaults(); }
  int num_params() const override { return domain_.model().num_params(); }
  Eigen::VectorXd lower_bounds() const override { return domain_.model().lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return domain_.model().upper_bounds(); }
  Eigen::VectorXd default_theta() const override { return domain_.model().default_theta(); }
  std::vector<std::string> param_names() const override { return domain_.model().param_names(); }
  void CheckTheta(const Eigen::VectorXd& theta, const std::string& what) const override {
    domain_.model().CheckTheta(theta, what);
  }
  Eigen::VectorXd SeededStart(std::uint64_t seed) const override {
    const LinearGaussianModelClass& model = domain_.model();  // the tabular family's start and jitter
    return ::rdfl::SeededStart(model.default_theta(), model.lower_bounds(), model.upper_bounds(), seed);
  }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override { return domain_.FitMle(seed); }
  bool has_true_model() const override { return domain_.setting().truth.linear.has_value(); }
  void CheckApplicable(const ObjectiveOptions& options) const override {
    const std::vector<std::string> flags = TabularOnlyFlags(options);
    if (flags.empty()) return;
    std::string list;
    for (const std::string& f : flags) list += (list.empty() ? "" : ", ") + f;
    throw InputError(Cat(
        list,
        flags.size() > 1 ? ": tabular-planner options, which do" : ": a tabular-planner option, which does",
        " not apply to an LQR domain (family lqr); leave ", flags.size() > 1 ? "them" : "it", " out"));
  }
  std::unique_ptr<TrainingObjective> MakeObjective(std::vector<PreferenceTerm> terms,
                                                   const ObjectiveOptions& options) const override {
    CheckApplicable(options);
    const bool monte_carlo = domain_.setting().truth.simulator.has_value();
    return std::make_unique<LqrTrainingObjective>(domain_.model(),
                                                  Task(options.tau, PolicyKind::kSoft, /*training=*/true),
                                                  std::move(terms), LqrMode(options.grad_mode, monte_carlo));
  }
  double DeployedReturn(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                        const EvaluationOptions& options) const override {
    const double J = Returns(theta, w, options, false)[0];
    if (!std::isfinite(J))
      throw NumericalError(Cat("evaluation at w = ", FormatPreference(w), ": not finite"));
    return J;
  }
  Eigen::VectorXd DeployedBasisReturns(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                                       const EvaluationOptions& options) const override {
    return Returns(theta, w, options, true);
  }
  const LqrDomain* lqr() const override { return &domain_; }

 private:
  // The deployed return of the policy planned at w: under R_w itself ([0]), or (per_basis)
  // under every basis r_k alone, on the same rollouts.
  Eigen::VectorXd Returns(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                          const EvaluationOptions& options, bool per_basis) const {
    const LqrSetting& s = domain_.setting();
    const std::string where = Cat("evaluation at w = ", FormatPreference(w));
    if (w.size() != num_bases())
      throw InputError(Cat(where, ": ", w.size(), " weights for ", num_bases(), " reward bases"));
    LinearGaussian<double> plan_with;
    if (theta) {
      plan_with = domain_.model().Evaluate(*theta, "--theta");
    } else if (s.truth.linear) {
      plan_with = *s.truth.linear;
    } else {
      throw InputError(
          Cat("--method true: not applicable to an LQR domain whose truth is a nonlinear "
              "simulator (no linear-Gaussian true model to plan with; docs/cli.md)"));
    }
    const PolicyKind kind = options.policy;
    const LqrTask task = Task(options.tau, kind, /*training=*/false);
    const SoftLqrPolicy<double> policy =
        PlanSoftLqr<double>(plan_with, CombineQuadraticRewards(task.bases, w), task.planner, where);
    auto J = [&](const QuadraticReward& reward) {
      return task.monte_carlo ? MonteCarloReturn<double>(policy, reward, task.monte_carlo->simulator,
                                                         task.deployment.initial, task.planner.gamma, kind,
                                                         task.monte_carlo->crn, where)
                                    .mean
                              : ExactReturn<double>(policy, reward, task.deployment, where);
    };
    if (!per_basis) return Eigen::VectorXd::Constant(1, J(CombineQuadraticRewards(task.bases, w)));
    Eigen::VectorXd V(num_bases());
    for (int k = 0; k < num_bases(); ++k) V[k] = J(task.bases[k]);
    return V;
  }

  LqrTask Task(double tau, PolicyKind kind, bool training) const {
    const LqrSetting& s = domain_.setting();
    LqrTask task;
    task.bases = s.bases;
    task.planner.tau = tau > 0.0 ? tau : s.tau;
    task.planner.gamma = s.gamma;
    task.planner.horizon = s.horizon;
    task.deployment.initial = s.initial;
    task.deployment.gamma = s.gamma;
    task.deployment.policy = kind;
    if (s.truth.linear) {
      task.deployment.truth = *s.truth.linear;
    } else {
      // The deployment's linear truth is unused with a Monte Carlo truth; a zero system
      // of the right shape satisfies its validation.
      const int n = domain_.model().state_dim(), m = domain_.model().control_dim();
      task.deployment.truth = {Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, m),
                               Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n)};
      task.monte_carlo = MonteCarloTruth{*s.truth.simulator, training ? train_crn_ : eval_crn_};
    }
    return task;
  }

  const LqrDomain& domain_;
  CommonRandomNumbers train_crn_, eval_crn_;
};

class OwningLqrDecisionDomain final : public LqrDecisionDomain {
 public:
  explicit OwningLqrDecisionDomain(std::unique_ptr<LqrDomain> domain)
      : LqrDecisionDomain(*domain), owned_(std::move(domain)) {}

 private:
  std::unique_ptr<LqrDomain> owned_;
};

}  // namespace

std::unique_ptr<DecisionDomain> ViewDecisionDomain(const LqrDomain& domain) {
  return std::make_unique<LqrDecisionDomain>(domain);
}

std::unique_ptr<DecisionDomain> MakeOwningLqrDecisionDomain(std::unique_ptr<LqrDomain> domain) {
  return std::make_unique<OwningLqrDecisionDomain>(std::move(domain));
}

}  // namespace rdfl
