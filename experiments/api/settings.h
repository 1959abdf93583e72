#pragma once
// Flag families and settings shared by the rdfl commands and the Python module. Every value is taken as text
// and parsed by rdfl's strict parsers, so a bad value is one line naming the flag and what it accepts. The
// solver flags are parsed as Boost stores them, once, into typed ObjectiveOptions
// (experiments/method/solver_settings.h), and validated once by ObjectiveOptions::Validate.
#include <boost/program_options.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/pw_spec.h"
#include "experiments/method/decision_domain.h"
#include "experiments/method/deployment.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/objective.h"

namespace rdfl::cli {

namespace po = boost::program_options;

// --domain, --domain-option, --seed and every solver setting of SolverSettings()
// (--tau, --planner, --lu, --tolerance, --threads, --reuse, --preconditioner, --chains,
// --krylov-tolerance, --krylov-iterations, --ilu-iterations, --refresh-after).
struct SolverFlags {
  std::string domain;
  std::vector<std::string> domain_options;
  std::uint64_t seed = 0;
  ObjectiveOptions options;  // as parsed; tau 0 = the domain's; grad_mode is set by Objective()
  void Add(po::options_description& desc, bool need_domain = true);
  // Sets "seed" or one solver setting from its text (the Python keywords come here).
  void Set(const std::string& flag, const std::string& text);
  std::unique_ptr<Domain> MakeDomain() const;  // with --seed as the instance seed
  // Either planner family (experiments/method/decision_domain.h), with --seed as the instance seed.
  std::unique_ptr<DecisionDomain> MakeDecisionDomain() const;
  std::uint64_t Seed() const { return seed; }
  // Validated (ObjectiveOptions::Validate) copies of the parsed settings.
  PlannerOptions Planner() const;
  ObjectiveOptions Objective(const std::string& grad_mode) const;
  double Tau() const;  // 0 = domain default
};

// --pw, --pw-points, --pw-rule
struct PwFlags {
  std::vector<std::string> pw;
  std::string points, rule = "trapezoid";
  // repeatable: --pw may be given several times (a sweep axis); else once.
  void Add(po::options_description& desc, const std::string& pw_help, bool repeatable = false);
  // K = the domain's reward bases; w_train (may be null) for ";exclude=train".
  PwOptions Resolve(const DomainDefaults& defaults, int bases, const Preference* w_train,
                    std::size_t index = 0) const;
};

Eigen::VectorXd ParseTheta(const std::string& text, const ModelClass& model);
Eigen::VectorXd ParseTheta(const std::string& text, const DecisionDomain& domain);
std::string FormatTheta(const Eigen::VectorXd& theta, const ModelClass& model, int max_items = 8);
std::string FormatTheta(const Eigen::VectorXd& theta, const DecisionDomain& domain, int max_items = 8);
std::string FormatThetaNamed(const Eigen::VectorXd& theta, const std::vector<std::string>& names,
                             int max_items = 8);
int ParsePositiveInt(const std::string& text, const std::string& flag, int lo, int hi);

// The ranges of the scale flags, where the numerics hold (docs/cli.md, "Flag ranges"):
// beyond them a result would be garbage that looks fine, so they are refused (exit 2).
// τ's and the tolerance's are ObjectiveOptions::kMinTau … and PlannerOptions::kMinTolerance …,
// λ's kMaxLambda (experiments/method/objective.h), checked where the options are validated.
constexpr double kMaxLearningRate = 100.0;  // Adam's step in θ units; boxes are smaller
// A finite number in [lo, hi]; otherwise InputError naming `flag` and the range.
double ParseBoundedDouble(const std::string& text, const std::string& flag, double lo, double hi);
// A λ parsed and checked by ValidateLambda (experiments/method/objective.h).
double ParseLambda(const std::string& text, const std::string& flag);

// `rdfl gradcheck`'s settings as text (flags, or the Python binding's keywords), resolved by
// GradientCheckJson, which runs the check and returns the stamped, finite-checked JSON
// document that `--json` prints (the report and the resolved options through the pointers).
struct GradcheckSettings {
  SolverFlags solver;
  PwFlags pw;
  std::string w_train, objective = "df", lambda = "1", rtol = "1e-6", atol = "0", fd_step = "auto";
  GradientCheckOptions Check() const;  // --rtol, --atol, --fd-step parsed and validated
  // The preference terms of --objective (df: w_train alone; rdf: P(w)'s quadrature and
  // λ·w_train, Eq 7/10) for a domain with these defaults and K bases, either family;
  // *w_train_out receives the training preference.
  std::vector<PreferenceTerm> Terms(const DomainDefaults& defaults, int K, Preference* w_train_out) const;
};
nlohmann::json GradientCheckJson(const Domain& domain, const std::string& domain_name,
                                 const GradcheckSettings& settings, const Eigen::VectorXd& theta,
                                 GradientCheckReport* report, GradientCheckOptions* check_used = nullptr);

// `rdfl evaluate`'s settings as text (flags or the Python binding's keywords): exactly one
// of the preferences `w` (equal weights) and `pw` is set, which each caller checks with its
// own spelling. DeployedEvaluationJson evaluates and returns the stamped, finite-checked
// document `--json` prints (the evaluation itself through the pointer).
struct EvaluateSettings {
  SolverFlags solver;
  PwFlags pw;
  std::vector<std::string> w;
  std::string policy = "greedy";
};
nlohmann::json DeployedEvaluationJson(const DecisionDomain& domain, const std::string& domain_name,
                                      const EvaluateSettings& settings,
                                      const std::optional<Eigen::VectorXd>& theta,
                                      DeployedEvaluation* evaluation);
nlohmann::json DeployedEvaluationJson(const Domain& domain, const std::string& domain_name,
                                      const EvaluateSettings& settings,
                                      const std::optional<Eigen::VectorXd>& theta,
                                      DeployedEvaluation* evaluation);

// `rdfl export`'s settings as text (flags or the Python binding's keywords). ExportProblem
// writes the problem at θ (default: the model's default) into the folder `out` and returns
// the stamped problem.json document it wrote last.
struct ExportSettings {
  SolverFlags solver;
  PwFlags pw;
  std::string w_train, lambda = "1", out;
};
nlohmann::json ExportProblem(const Domain& domain, const std::string& domain_name,
                             const ExportSettings& settings, const std::optional<Eigen::VectorXd>& theta);

}  // namespace rdfl::cli
