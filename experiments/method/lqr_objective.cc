#include "experiments/method/lqr_objective.h"

#include <algorithm>
#include <chrono>

#include "autodiff/finite_difference.h"
#include "autodiff/lqr_gradient.h"
#include "core/enum_names.h"
#include "core/error.h"

namespace rdfl {

namespace {
constexpr EnumName<LqrGradMode> kLqrGradModeNames[] = {
    {LqrGradMode::kAdjoint, "adjoint"}, {LqrGradMode::kForwardJets, "jets"}, {LqrGradMode::kFd, "fd"}};
}  // namespace

LqrGradMode ParseLqrGradMode(const std::string& text) {
  return ParseEnum(text, kLqrGradModeNames, "LQR gradient mode", "mode");
}

std::string ToString(LqrGradMode mode) { return EnumToString(mode, kLqrGradModeNames); }

void LqrTask::Validate(int n, int m) const {
  planner.Validate();
  if (bases.empty()) throw InputError("LQR task: bases: at least one reward basis is needed");
  for (std::size_t k = 0; k < bases.size(); ++k) bases[k].Validate(n, m, Cat("LQR task: bases[", k, "]"));
  deployment.Validate(n, m, "LQR task: deployment");
  if (deployment.gamma != planner.gamma)
    throw InputError(Cat("LQR task: deployment.gamma (", deployment.gamma, ") must equal planner.gamma (",
                         planner.gamma, ")"));
  if (monte_carlo) {
    const Simulator& s = monte_carlo->simulator;
    if (s.state_dim != n || s.control_dim != m || !s.step || !s.step_jet)
      throw InputError(Cat("LQR task: monte_carlo.simulator must have ", n, " states, ", m,
                           " controls and both step functions"));
    if (monte_carlo->crn.rollouts < 2 || (planner.horizon > 0 && monte_carlo->crn.horizon != planner.horizon))
      throw InputError("LQR task: monte_carlo.crn must have >= 2 rollouts and the planner's horizon");
  }
}

LqrObjective::LqrObjective(const LinearGaussianModelClass& model, LqrTask task,
                           std::vector<PreferenceTerm> terms, LqrGradMode mode)
    : model_(model), task_(std::move(task)), terms_(std::move(terms)), mode_(mode) {
  task_.Validate(model_.state_dim(), model_.control_dim());
  if (terms_.empty()) throw InputError("LQR objective: no preference terms");
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const PreferenceTerm& term = terms_[i];
    if (term.w.size() != static_cast<Eigen::Index>(task_.bases.size()))
      throw InputError(Cat("LQR objective: term ", i, " has ", term.w.size(), " weights for ",
                           task_.bases.size(), " reward bases"));
    auto same = [&](const Group& g) { return (g.w - term.w).cwiseAbs().maxCoeff() <= 1e-12; };
    auto group = std::find_if(groups_.begin(), groups_.end(), same);
    if (group == groups_.end()) {
      groups_.push_back({term.w, CombineQuadraticRewards(task_.bases, term.w), 0.0, {}});
      group = groups_.end() - 1;
    }
    group->weight += term.weight;
    group->terms.push_back(static_cast<int>(i));
  }
  if (mode_ == LqrGradMode::kAdjoint && task_.monte_carlo)
    throw InputError(
        "LQR objective: --grad adjoint needs a linear-Gaussian truth; use jets or fd with Monte Carlo");
}

double LqrObjective::Value(const Eigen::VectorXd& theta, ObjectiveValue* out) const {
  const LinearGaussian<double> model = model_.Evaluate(theta, "LQR objective");
  double total = 0.0;
  if (out) out->terms.assign(terms_.size(), TermValue{});
  for (const Group& group : groups_) {
    const std::string where = Cat("LQR term ", group.terms[0], " (w = ", FormatPreference(group.w), ")");
    const SoftLqrPolicy<double> policy = PlanSoftLqr<double>(model, group.reward, task_.planner, where);
    const double J = task_.monte_carlo
                         ? MonteCarloReturn<double>(policy, group.reward, task_.monte_carlo->simulator,
                                                    task_.deployment.initial, task_.planner.gamma,
                                                    task_.deployment.policy, task_.monte_carlo->crn, where)
                               .mean
                         : ExactReturn<double>(policy, group.reward, task_.deployment, where);
    total += group.weight * J;
    if (out) {
      for (int i : group.terms) {
        out->terms[i].J = J;
        out->terms[i].planner.iterations = policy.iterations;
        out->terms[i].planner.residual = policy.residual;
      }
      out->health.max_planner_iterations = std::max(out->health.max_planner_iterations, policy.iterations);
      out->health.max_planner_residual = std::max(out->health.max_planner_residual, policy.residual);
    }
  }
  return total;
}

Jet LqrObjective::JetValue(const LinearGaussian<Jet>& model) const {
  Jet total(0);
  for (const Group& group : groups_) {
    const std::string where = Cat("LQR term ", group.terms[0], " (forward Jets)");
    const SoftLqrPolicy<Jet> policy = PlanSoftLqr<Jet>(model, group.reward, task_.planner, where);
    const Jet J = task_.monte_carlo
                      ? MonteCarloReturn<Jet>(policy, group.reward, task_.monte_carlo->simulator,
                                              task_.deployment.initial, task_.planner.gamma,
                                              task_.deployment.policy, task_.monte_carlo->crn, where)
                            .mean
                      : ExactReturn<Jet>(policy, group.reward, task_.deployment, where);
    total += Jet(group.weight) * J;
  }
  return total;
}

ObjectiveValue LqrObjective::Evaluate(const Eigen::VectorXd& theta, bool with_gradient) const {
  const auto start = std::chrono::steady_clock::now();
  ObjectiveValue out;
  out.profile.groups = static_cast<int>(groups_.size());
  if (!with_gradient || mode_ == LqrGradMode::kFd) out.value = Value(theta, &out);
  if (with_gradient) {
    switch (mode_) {
      case LqrGradMode::kFd:
        out.gradient = CentralDifferences([this](const Eigen::VectorXd& t) { return Value(t, nullptr); },
                                          theta, model_.lower_bounds(), model_.upper_bounds());
        break;
      case LqrGradMode::kForwardJets: {
        Value(theta, &out);  // checks θ and the model, and fills the per-term health
        out.gradient = ForwardJetGradient(
            model_, theta, [this](const LinearGaussian<Jet>& m) { return JetValue(m); }, &out.value,
            &out.health.jet_passes);
        break;
      }
      case LqrGradMode::kAdjoint: {
        const LinearGaussian<double> model = model_.Evaluate(theta, "LQR objective");
        LinearGaussianAdjoint adjoint = LinearGaussianAdjoint::Zero(model.state_dim(), model.control_dim());
        out.terms.assign(terms_.size(), TermValue{});
        for (const Group& group : groups_) {
          const std::string where =
              Cat("LQR term ", group.terms[0], " (w = ", FormatPreference(group.w), ")");
          AdjointReturnInfo info;
          const double J = AdjointReturn(model, group.reward, task_.planner, task_.deployment, group.weight,
                                         where, &adjoint, &info);
          out.value += group.weight * J;
          for (int i : group.terms) {
            out.terms[i].J = J;
            out.terms[i].planner.iterations = info.planner_iterations;
            out.terms[i].planner.residual = info.planner_residual;
          }
          out.health.max_planner_iterations =
              std::max(out.health.max_planner_iterations, info.planner_iterations);
          out.health.max_planner_residual = std::max(out.health.max_planner_residual, info.planner_residual);
          out.health.max_adjoint_residual = std::max(out.health.max_adjoint_residual, info.ift_residual);
        }
        out.gradient = ContractModelAdjoint(model_, theta, adjoint, &out.health.jet_passes);
        break;
      }
    }
    if (!out.gradient.allFinite())
      throw NumericalError(Cat("LQR objective: the ", ToString(mode_), " gradient is not finite"));
  }
  if (!std::isfinite(out.value)) throw NumericalError("LQR objective: the objective is not finite");
  out.profile.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rdfl
