#include "experiments/methods.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/rng.h"

namespace rdfl {

Method ParseMethod(const std::string& text) {
  if (text == "mle") return Method::kMle;
  if (text == "df") return Method::kDf;
  if (text == "rdf") return Method::kRdf;
  if (text == "true") return Method::kTrue;
  throw InputError(Cat("--method: unknown method '", text, "' (accepted: mle, df, rdf, true)"));
}

std::string ToString(Method method) {
  switch (method) {
    case Method::kMle: return "mle";
    case Method::kDf: return "df";
    case Method::kRdf: return "rdf";
    case Method::kTrue: return "true";
  }
  return "?";
}

void TrainSettings::Validate() const {
  if (restarts < 1 || restarts > 10000) throw InputError(Cat("--restarts: must be in [1, 10000] (got ", restarts, ")"));
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw InputError(Cat("--lambda: must be a finite number >= 0 (got ", lambda, ")"));
  adam.Validate();
  objective.Validate();
}

namespace {

Eigen::VectorXd RestartPoint(const ModelClass& model, std::uint64_t seed, int restart) {
  if (restart == 0) return model.default_theta();
  Rng rng(DeriveSeed(seed, static_cast<std::uint64_t>(restart)));
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  Eigen::VectorXd theta(model.num_params());
  for (int j = 0; j < theta.size(); ++j) theta[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
  return theta;
}

}  // namespace

TrainResult Train(const Domain& domain, const TrainSettings& settings) {
  settings.Validate();
  const auto start = std::chrono::steady_clock::now();
  const Quadrature quadrature = MakeQuadrature(settings.pw, &settings.w_train);
  TrainResult result;
  result.objective = std::numeric_limits<double>::quiet_NaN();
  const ModelClass& model = domain.model();
  switch (settings.method) {
    case Method::kTrue:
      break;
    case Method::kMle:
      result.theta = domain.FitMle(settings.seed);
      model.CheckTheta(*result.theta, "MLE fit");
      break;
    case Method::kDf:
    case Method::kRdf: {
      auto terms = settings.method == Method::kDf ? DfTerms(settings.w_train)
                                                  : RdfTerms(quadrature, settings.w_train, settings.lambda);
      DecisionObjective objective(domain, std::move(terms), settings.objective);
      auto f = [&](const Eigen::VectorXd& theta) {
        const ObjectiveValue v = objective.Evaluate(theta, true);
        return ValueAndGradient{v.value, v.gradient};
      };
      double best = -std::numeric_limits<double>::infinity();
      for (int r = 0; r < settings.restarts; ++r) {
        const AdamResult run = MaximizeAdam(f, RestartPoint(model, settings.seed, r), model.lower_bounds(),
                                            model.upper_bounds(), settings.adam,
                                            Cat(ToString(settings.method), " restart ", r));
        result.restart_objectives.push_back(run.value);
        result.rollbacks += run.rollbacks;
        if (run.value > best) {
          best = run.value;
          result.theta = run.theta;
          result.history = run.history;
        }
      }
      const ObjectiveValue final_value = objective.Evaluate(*result.theta, true);
      result.objective = final_value.value;
      result.health = final_value.health;
      break;
    }
  }
  result.J_train = DeployedReturn(domain, result.theta, settings.w_train, settings.evaluation);
  result.test = EvaluateDeployed(domain, result.theta, quadrature, settings.evaluation);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rdfl
