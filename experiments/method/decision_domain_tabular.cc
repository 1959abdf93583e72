// The tabular family behind DecisionDomain: the soft-Bellman planner's DecisionObjective
// and the exact (or simulated) deployed return of experiments/method/deployment.h.
#include "core/registry.h"
#include "experiments/method/basis_returns.h"
#include "experiments/method/decision_domain.h"

namespace rdfl {

namespace {

class TabularObjective final : public TrainingObjective {
 public:
  TabularObjective(const Domain& domain, std::vector<PreferenceTerm> terms, const ObjectiveOptions& options)
      : objective_(domain, std::move(terms), options) {}
  ObjectiveValue Evaluate(const Eigen::VectorXd& theta, bool with_gradient) override {
    return objective_.Evaluate(theta, with_gradient);
  }

 private:
  DecisionObjective objective_;
};

class TabularDecisionDomain : public DecisionDomain {
 public:
  explicit TabularDecisionDomain(const Domain& domain) : domain_(domain) {}
  DomainFamily family() const override { return DomainFamily::kTabular; }
  int num_bases() const override { return domain_.problem().num_bases(); }
  std::vector<std::string> basis_names() const override { return domain_.problem().basis_names; }
  double default_tau() const override { return domain_.problem().tau; }
  double gamma() const override { return domain_.problem().gamma; }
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
    return ::rdfl::SeededStart(domain_.model(), seed);
  }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override { return domain_.FitMle(seed); }
  bool has_true_model() const override { return true; }
  void CheckApplicable(const ObjectiveOptions&) const override {}  // every solver option applies
  std::unique_ptr<TrainingObjective> MakeObjective(std::vector<PreferenceTerm> terms,
                                                   const ObjectiveOptions& options) const override {
    return std::make_unique<TabularObjective>(domain_, std::move(terms), options);
  }
  double DeployedReturn(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                        const EvaluationOptions& options) const override {
    return ::rdfl::DeployedReturn(domain_, theta, w, options);
  }
  Eigen::VectorXd DeployedBasisReturns(const std::optional<Eigen::VectorXd>& theta, const Preference& w,
                                       const EvaluationOptions& options) const override {
    return ::rdfl::DeployedBasisReturns(domain_, theta, w, options);
  }
  const Domain* tabular() const override { return &domain_; }

 private:
  const Domain& domain_;
};

class OwningTabularDecisionDomain final : public TabularDecisionDomain {
 public:
  explicit OwningTabularDecisionDomain(std::unique_ptr<Domain> domain)
      : TabularDecisionDomain(*domain), owned_(std::move(domain)) {}

 private:
  std::unique_ptr<Domain> owned_;  // outlives nothing it refers to: the base only holds a reference
};

}  // namespace

std::unique_ptr<DecisionDomain> ViewDecisionDomain(const Domain& domain) {
  return std::make_unique<TabularDecisionDomain>(domain);
}

std::unique_ptr<DecisionDomain> MakeOwningLqrDecisionDomain(std::unique_ptr<LqrDomain> domain);

std::unique_ptr<DecisionDomain> CreateDecisionDomain(const std::string& name, const DomainConfig& config) {
  const DomainRegistry& registry = DomainRegistry::Global();
  if (registry.Family(name) == DomainFamily::kLqr)
    return MakeOwningLqrDecisionDomain(registry.CreateLqr(name, config));
  return std::make_unique<OwningTabularDecisionDomain>(registry.Create(name, config));
}

DeployedEvaluation EvaluateDeployed(const DecisionDomain& domain, const std::optional<Eigen::VectorXd>& theta,
                                    const Quadrature& quadrature, const EvaluationOptions& options) {
  return EvaluateAtNodes(quadrature,
                         [&](const Preference& w) { return domain.DeployedReturn(theta, w, options); });
}

}  // namespace rdfl
