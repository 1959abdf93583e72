#include "experiments/api/settings.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "experiments/method/solver_settings.h"

namespace rdfl::cli {

void SolverFlags::Add(po::options_description& desc, bool need_domain) {
  auto opt = desc.add_options();
  if (need_domain) opt("domain", po::value(&domain)->required(), "domain name (see `rdfl domains`)");
  opt("domain-option", po::value(&domain_options)->composing(),
      "domain construction option key=value (repeatable)");
  opt("seed", po::value<std::string>()->notifier([this](const std::string& t) { Set("seed", t); }),
      "root seed: domain instance, restarts, sampled data (default 0)");
  // Each value is parsed into `options` as it is stored; ranges wait for Validate().
  for (const SolverSetting& s : SolverSettings()) {
    const std::string flag = s.flag;
    const auto set = [this, flag](const std::string& t) { Set(flag, t); };
    opt(flag.c_str(), po::value<std::string>()->notifier(set), s.help.c_str());
  }
}

void SolverFlags::Set(const std::string& flag, const std::string& text) {
  if (flag == "seed") {
    seed = ParseUint64(text, "--seed");
  } else {
    SetSolverSetting(flag, text, &options);
  }
}

std::unique_ptr<Domain> SolverFlags::MakeDomain() const {
  DomainConfig config;
  config.seed = Seed();
  for (const auto& kv : domain_options) config.Set(kv);
  return DomainRegistry::Global().Create(domain, config);
}

std::unique_ptr<DecisionDomain> SolverFlags::MakeDecisionDomain() const {
  DomainConfig config;
  config.seed = Seed();
  for (const auto& kv : domain_options) config.Set(kv);
  return CreateDecisionDomain(domain, config);
}

PlannerOptions SolverFlags::Planner() const { return Objective(ToString(options.grad_mode)).planner; }

double SolverFlags::Tau() const { return Objective(ToString(options.grad_mode)).tau; }

ObjectiveOptions SolverFlags::Objective(const std::string& grad_mode) const {
  ObjectiveOptions o = options;
  o.grad_mode = ParseGradMode(grad_mode);
  o.Validate();
  return o;
}

void PwFlags::Add(po::options_description& desc, const std::string& pw_help, bool repeatable) {
  // Single-valued where one P(w) is used: a second --pw is refused (Boost: "cannot be
  // specified more than once"), never silently dropped.
  if (repeatable)
    desc.add_options()("pw", po::value(&pw)->composing(), (pw_help + " (repeatable)").c_str());
  else
    desc.add_options()("pw", po::value<std::string>()->notifier([this](const std::string& s) { pw = {s}; }),
                       pw_help.c_str());
  desc.add_options()("pw-points", po::value(&points),
                     "quadrature points per interval of P(w) (default: the domain's)")(
      "pw-rule", po::value(&rule)->default_value(rule),
      "quadrature rule: trapezoid | mean (paper Eq 10: 1/|W|) | gauss (Gauss-Legendre; Gauss-Jacobi for "
      "beta:) | "
      "clenshaw-curtis | adaptive (Gauss-Kronrod pieces bisected by --pw-tolerance; without it --pw-points "
      "equal pieces of 15 nodes)");
}

PwOptions PwFlags::Resolve(const DomainDefaults& defaults, int bases, const Preference* w_train,
                           std::size_t index) const {
  PwOptions o;
  o.spec = index < pw.size() ? pw[index] : defaults.pw;
  o.points = points.empty() ? defaults.pw_points : ParsePositiveInt(points, "--pw-points", 1, 100000);
  o.rule = ParseQuadratureRule(rule);
  o.bases = bases;
  MakeQuadrature(o, w_train);  // validates the spec now, before any work
  return o;
}

namespace {

template <class Model>
Eigen::VectorXd ParseThetaFor(const std::string& text, const Model& model) {
  const std::vector<double> values = ParseDoubleList(text, "--theta");
  Eigen::VectorXd theta =
      Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  model.CheckTheta(theta, "--theta");
  return theta;
}

}  // namespace

Eigen::VectorXd ParseTheta(const std::string& text, const ModelClass& model) {
  return ParseThetaFor(text, model);
}
Eigen::VectorXd ParseTheta(const std::string& text, const DecisionDomain& domain) {
  return ParseThetaFor(text, domain);
}

std::string FormatTheta(const Eigen::VectorXd& theta, const ModelClass& model, int max_items) {
  return FormatThetaNamed(theta, model.param_names(), max_items);
}

std::string FormatTheta(const Eigen::VectorXd& theta, const DecisionDomain& domain, int max_items) {
  return FormatThetaNamed(theta, domain.param_names(), max_items);
}

std::string FormatThetaNamed(const Eigen::VectorXd& theta, const std::vector<std::string>& names,
                             int max_items) {
  std::ostringstream out;
  out.precision(4);
  for (int j = 0; j < std::min<int>(theta.size(), max_items); ++j)
    out << (j ? " " : "") << names[j] << "=" << theta[j];
  if (theta.size() > max_items) out << " … (" << theta.size() << " parameters)";
  return out.str();
}

double ParseBoundedDouble(const std::string& text, const std::string& flag, double lo, double hi) {
  const double v = ParseDouble(text, flag);
  if (!(v >= lo && v <= hi))
    throw InputError(Cat(flag, ": must be in [", lo, ", ", hi, "] (got ", Quoted(text), ")"));
  return v;
}

double ParseLambda(const std::string& text, const std::string& flag) {
  const double lambda = ParseDouble(text, flag);
  ValidateLambda(lambda);
  return lambda;
}

int ParsePositiveInt(const std::string& text, const std::string& flag, int lo, int hi) {
  const long long v = ParseInt(text, flag);
  if (v < lo || v > hi) throw InputError(Cat(flag, ": must be in [", lo, ", ", hi, "] (got ", text, ")"));
  return static_cast<int>(v);
}

}  // namespace rdfl::cli
