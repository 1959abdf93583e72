#include "py_objective.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "arrays.h"
#include "core/error.h"
#include "core/parse.h"
#include "experiments/method/objective.h"
#include "experiments/method/result_json.h"
#include "flags.h"
#include "json_to_python.h"
#include "py_domain.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

class PyObjective {
 public:
  PyObjective(std::shared_ptr<PyDomain> domain, const std::string& method, const py::dict& kwargs)
      : domain_(std::move(domain)) {
    const Domain& d = *domain_->domain;
    cli::SolverFlags solver;
    cli::PwFlags pw;
    std::string w_train, lambda, grad_mode = "ift";
    FlagTable("rdfl.Objective")
        .Solver(&solver)
        .Pw(&pw)
        .Text("w_train", &w_train)
        .Text("lam", &lambda)
        .Text("grad_mode", &grad_mode)
        .Apply(ToFlagValues(kwargs));
    const DomainDefaults defaults = d.defaults();
    const int K = d.problem().num_bases();
    const Preference wt = ParsePreference(w_train.empty() ? defaults.w_train : w_train, K, "--w-train");
    const double lam = lambda.empty() ? defaults.lambda : cli::ParseLambda(lambda, "--lambda");
    std::vector<PreferenceTerm> terms;
    if (method == "df") {
      terms = DfTerms(wt);
    } else if (method == "rdf") {
      terms = RdfTerms(MakeQuadrature(pw.Resolve(defaults, K, &wt), &wt), wt, lam);
    } else {
      throw InputError(Cat("method: unknown objective '", method, "' (accepted: df, rdf)"));
    }
    method_ = method;
    objective_ = std::make_unique<DecisionObjective>(d, std::move(terms), solver.Objective(grad_mode));
  }

  // One evaluation without the GIL; a mutex keeps concurrent Python threads from sharing
  // the objective's workspaces (it warm-starts from its previous solutions).
  ObjectiveValue Evaluate(py::handle theta_arg, bool with_gradient) {
    const ModelClass& model = domain_->domain->model();
    const Eigen::VectorXd theta = VectorArg(theta_arg, "theta", model.num_params());
    model.CheckTheta(theta, "theta");
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    ObjectiveValue v = objective_->Evaluate(theta, with_gradient);
    last_health_ = v.health;
    last_terms_.clear();
    for (const auto& t : v.terms) last_terms_.push_back(t.J);
    ++evaluations_;
    return v;
  }

  py::list Terms() const {
    py::list out;
    for (const auto& t : objective_->terms()) {
      py::dict term;
      term["w"] = ToPython(PreferenceJson(t.w));
      term["weight"] = t.weight;
      term["role"] = t.role;
      out.append(term);
    }
    return out;
  }

  const std::shared_ptr<PyDomain>& domain() const { return domain_; }
  const std::string& method() const { return method_; }
  double tau() const { return objective_->tau(); }
  py::object health() const { return ToPython(ToJson(last_health_)); }
  const std::vector<double>& term_values() const { return last_terms_; }
  long long evaluations() const { return evaluations_; }

 private:
  std::shared_ptr<PyDomain> domain_;
  std::string method_;
  std::unique_ptr<DecisionObjective> objective_;
  std::mutex mutex_;
  GradientHealth last_health_;
  std::vector<double> last_terms_;
  long long evaluations_ = 0;
};

}  // namespace

void BindObjective(py::module_& m) {
  using O = PyObjective;
  py::class_<O>(m, "Objective")
      .def(py::init<std::shared_ptr<PyDomain>, const std::string&, const py::dict&>(), py::arg("domain"),
           py::arg("method"), py::arg("flags"))
      .def(
          "__call__", [](O& o, py::handle theta) { return o.Evaluate(theta, false).value; }, py::arg("theta"))
      .def(
          "value_and_grad",
          [](O& o, py::handle theta) {
            ObjectiveValue v = o.Evaluate(theta, true);
            return py::make_tuple(v.value, py::cast(std::move(v.gradient)));
          },
          py::arg("theta"))
      .def_property_readonly("domain", &O::domain)
      .def_property_readonly("method", &O::method)
      .def_property_readonly("tau", &O::tau)
      .def_property_readonly("terms", &O::Terms)
      .def_property_readonly("health", &O::health)
      .def_property_readonly("term_values", &O::term_values)
      .def_property_readonly("evaluations", &O::evaluations);
}

}  // namespace rdfl::python
