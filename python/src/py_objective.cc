#include "py_objective.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>

#include "arrays.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/transition_values.h"
#include "experiments/io/json_io.h"
#include "experiments/method/objective.h"
#include "experiments/method/result_json.h"
#include "flags.h"
#include "json_to_python.h"
#include "py_domain.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

// The pattern of an objective over transition values: the non-zeros of `pattern`, whose
// values (in pattern order) are the model's default θ.
std::unique_ptr<TransitionValuesDomain> ValuesDomain(const Domain& base, py::handle pattern) {
  if (pattern.is_none()) return std::make_unique<TransitionValuesDomain>(base);
  const MatrixMarket mm = MatrixArg(pattern, "pattern");
  const SparsityPattern& own = *base.model().pattern();
  if (mm.rows != own.rows || mm.cols != own.cols)
    throw InputError(Cat("pattern: expected a ", own.rows, " x ", own.cols, " matrix (n*m x n) (got ",
                         mm.rows, " x ", mm.cols, ")"));
  std::vector<std::vector<int>> rows(mm.rows);
  for (const auto& t : mm.entries) rows[t.row()].push_back(t.col());
  auto pat = std::make_shared<const SparsityPattern>(SparsityPattern::FromRows(mm.cols, std::move(rows)));
  Eigen::VectorXd values = Eigen::VectorXd::Zero(pat->nnz());
  for (const auto& t : mm.entries) values[pat->FindOrMinusOne(t.row(), t.col())] += t.value();
  return std::make_unique<TransitionValuesDomain>(base, pat, &values);
}

class PyObjective {
 public:
  // over_transitions: θ is P's values on `pattern` (default: the domain model's pattern),
  // the objective of core/transition_values.h.
  PyObjective(std::shared_ptr<PyDomain> domain, const std::string& method, const py::dict& kwargs,
              bool over_transitions = false, py::handle pattern = py::none())
      : domain_(std::move(domain)) {
    if (over_transitions) values_domain_ = ValuesDomain(*domain_->domain, pattern);
    const Domain& d = values_domain_ ? *values_domain_ : *domain_->domain;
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
    std::vector<PreferenceTerm> terms = MakeTerms(
        ParseObjectiveKind(method, "method"), wt,
        [&] { return MakeQuadrature(pw.Resolve(defaults, K, &wt), &wt); }, [lam] { return lam; });
    method_ = method;
    objective_ = std::make_unique<DecisionObjective>(d, std::move(terms), solver.Objective(grad_mode));
  }

  // One evaluation without the GIL; a mutex keeps concurrent Python threads from sharing
  // the objective's workspaces (it warm-starts from its previous solutions).
  ObjectiveValue Evaluate(py::handle theta_arg, bool with_gradient) {
    const ModelClass& model = objective_domain().model();
    const Eigen::VectorXd theta = VectorArg(theta_arg, "theta", model.num_params());
    model.CheckTheta(theta, "theta");
    if (values_domain_) {  // P given by the caller: a row above one is bad input, not a numerical failure
      try {
        ValidateTransitions(model.Evaluate(theta), objective_domain().problem().num_actions, "P");
      } catch (const NumericalError& e) {
        throw InputError(e.what());
      }
    }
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
  const Domain& objective_domain() const { return values_domain_ ? *values_domain_ : *domain_->domain; }
  // The pattern θ's gradient with respect to P lives on: (indices, indptr, shape) of CSR.
  py::tuple Pattern() const {
    const SparsityPattern& pat = *objective_domain().model().pattern();
    return py::make_tuple(py::array_t<int>(static_cast<py::ssize_t>(pat.col.size()), pat.col.data()),
                          py::array_t<int>(static_cast<py::ssize_t>(pat.row_ptr.size()), pat.row_ptr.data()),
                          py::make_tuple(pat.rows, pat.cols));
  }
  Eigen::VectorXd DefaultTheta() const { return objective_domain().model().default_theta(); }
  const std::string& method() const { return method_; }
  double tau() const { return objective_->tau(); }
  py::object health() const { return ToPython(ToJson(last_health_)); }
  const std::vector<double>& term_values() const { return last_terms_; }
  long long evaluations() const { return evaluations_; }

 private:
  std::shared_ptr<PyDomain> domain_;
  std::unique_ptr<TransitionValuesDomain> values_domain_;  // over transition values (it refers to domain_)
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
      .def(py::init<std::shared_ptr<PyDomain>, const std::string&, const py::dict&, bool, py::handle>(),
           py::arg("domain"), py::arg("method"), py::arg("flags"), py::arg("over_transitions") = false,
           py::arg("pattern") = py::none())
      .def(
          "__call__", [](O& o, py::handle theta) { return o.Evaluate(theta, false).value; }, py::arg("theta"))
      .def(
          "value_and_grad",
          [](O& o, py::handle theta) {
            ObjectiveValue v = o.Evaluate(theta, true);
            return py::make_tuple(v.value, py::cast(std::move(v.gradient)));
          },
          py::arg("theta"))
      .def(
          "value_grad_and_dP",
          [](O& o, py::handle theta) {
            ObjectiveValue v = o.Evaluate(theta, true);
            if (v.transition_gradient.empty())
              throw InputError("value_grad_and_dP: dJ/dP is computed by grad_mode='ift' only");
            py::array_t<double> dP(static_cast<py::ssize_t>(v.transition_gradient.size()),
                                   v.transition_gradient.data());
            return py::make_tuple(v.value, py::cast(std::move(v.gradient)), dP);
          },
          py::arg("theta"))
      .def_property_readonly("pattern", &O::Pattern)
      .def_property_readonly("default_theta", &O::DefaultTheta)
      .def_property_readonly("domain", &O::domain)
      .def_property_readonly("method", &O::method)
      .def_property_readonly("tau", &O::tau)
      .def_property_readonly("terms", &O::Terms)
      .def_property_readonly("health", &O::health)
      .def_property_readonly("term_values", &O::term_values)
      .def_property_readonly("evaluations", &O::evaluations);
}

}  // namespace rdfl::python
