#include "py_domain.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "core/domain_config.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/registry.h"
#include "flags.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

// P as (data, indices, indptr, shape): scipy.sparse.csr_matrix((data, indices, indptr), shape).
py::tuple CsrParts(const TransitionsD& P) {
  const SparsityPattern& pat = *P.pattern;
  return py::make_tuple(py::array_t<double>(static_cast<py::ssize_t>(P.values.size()), P.values.data()),
                        py::array_t<int>(static_cast<py::ssize_t>(pat.col.size()), pat.col.data()),
                        py::array_t<int>(static_cast<py::ssize_t>(pat.row_ptr.size()), pat.row_ptr.data()),
                        py::make_tuple(pat.rows, pat.cols));
}

py::dict Defaults(const DomainDefaults& d) {
  py::dict out;
  out["w_train"] = d.w_train;
  out["pw"] = d.pw;
  out["pw_points"] = d.pw_points;
  out["lam"] = d.lambda;
  out["learning_rate"] = d.learning_rate;
  out["iterations"] = d.iterations;
  out["restarts"] = d.restarts;
  return out;
}

}  // namespace

std::shared_ptr<PyDomain> MakeRegisteredDomain(const std::string& name, py::handle seed,
                                               const py::kwargs& options) {
  auto d = std::make_shared<PyDomain>();
  DomainConfig config;
  config.seed = ParseUint64(FlagText(seed, "seed"), "--seed");
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    d->options.push_back(k + "=" + FlagText(value, k));
    config.Set(d->options.back());
  }
  const DomainRegistry& registry = DomainRegistry::Global();
  if (registry.Contains(name) && registry.Family(name) == DomainFamily::kLqr)
    throw InputError(Cat("rdfl.Domain: '", name,
                         "' is an LQR domain (family lqr); the Python module builds "
                         "tabular domains only (its objective, export and torch layer are over P_theta's "
                         "pattern): use the rdfl binary, e.g. `rdfl train --domain ",
                         name, " --method rdf` (docs/python.md, \"LQR domains\")"));
  d->domain = registry.Create(name, config);
  d->name = name;
  d->seed = config.seed;
  return d;
}

void BindDomain(py::module_& m) {
  using D = PyDomain;
  const auto problem = [](const D& d) -> const Problem& { return d.domain->problem(); };
  py::class_<D, std::shared_ptr<D>>(m, "Domain", R"(A domain instance: Domain(name, seed=0, **options).

name is one of rdfl.domains(); options are its --domain-option keys (e.g. size=112 for
navigation), seed the instance seed (--seed). rdfl.TabularDomain(...) builds one from arrays.)")
      .def(py::init(&MakeRegisteredDomain), py::arg("name"), py::arg("seed") = 0)
      .def("__repr__",
           [](const D& d) {
             return Cat("rdfl.Domain('", d.name, "', ", d.domain->problem().num_states, " states x ",
                        d.domain->problem().num_actions, " actions, ", d.domain->model().num_params(),
                        " parameters)");
           })
      .def_readonly("name", &D::name)
      .def_readonly("options", &D::options)
      .def_readonly("seed", &D::seed)
      .def_property_readonly(
          "num_states", [=](const D& d) { return problem(d).num_states; }, "n: the model MDP's states (int)")
      .def_property_readonly(
          "num_actions", [=](const D& d) { return problem(d).num_actions; }, "m: actions per state (int)")
      .def_property_readonly(
          "num_rows", [=](const D& d) { return problem(d).num_rows(); },
          "n*m: state-action rows, row s*m + a (int)")
      .def_property_readonly(
          "num_bases", [=](const D& d) { return problem(d).num_bases(); },
          "K: reward bases; a preference is K weights (int)")
      .def_property_readonly(
          "gamma", [=](const D& d) { return problem(d).gamma; }, "the discount gamma in (0, 1] (float)")
      .def_property_readonly(
          "tau", [=](const D& d) { return problem(d).tau; }, "the soft-Bellman temperature tau > 0 (float)")
      .def_property_readonly(
          "basis_names", [=](const D& d) { return problem(d).basis_names; },
          "the K reward bases' names (list of str)")
      .def_property_readonly(
          "rewards", [=](const D& d) { return Eigen::MatrixXd(problem(d).rewards); },
          "the reward bases, float64 (n*m, K); row s*m + a")
      .def_property_readonly(
          "d0", [=](const D& d) { return Eigen::VectorXd(problem(d).start); },
          "the start distribution, float64 (n,)")
      .def_property_readonly(
          "num_true_states", [](const D& d) { return d.domain->true_problem().num_states; },
          "the true MDP's states (int; larger than num_states when the truth is finer)")
      .def_property_readonly(
          "num_params", [](const D& d) { return d.domain->model().num_params(); },
          "p: the model class's parameters (int)")
      .def_property_readonly(
          "param_names", [](const D& d) { return d.domain->model().param_names(); },
          "the p parameters' names (list of str)")
      .def_property_readonly(
          "default_theta", [](const D& d) { return d.domain->model().default_theta(); },
          "the model's default theta, float64 (p,)")
      .def_property_readonly(
          "lower_bounds", [](const D& d) { return d.domain->model().lower_bounds(); },
          "theta's box, lower ends, float64 (p,) (-inf: unbounded)")
      .def_property_readonly(
          "upper_bounds", [](const D& d) { return d.domain->model().upper_bounds(); },
          "theta's box, upper ends, float64 (p,) (inf: unbounded)")
      .def_property_readonly(
          "defaults", [](const D& d) { return Defaults(d.domain->defaults()); },
          "the domain's train defaults (w_train, pw, lambda, ...) as a dict")
      .def(
          "true_transitions_csr", [](const D& d) { return CsrParts(d.domain->true_transitions()); },
          "P*, the true transitions, as (data, indices, indptr, shape) for scipy.sparse.csr_matrix; shape "
          "(n_true*m, n_true)")
      .def(
          "transitions_csr",
          [](const D& d, py::handle theta) {
            const ModelClass& model = d.domain->model();
            const Eigen::VectorXd th = VectorArg(theta, "theta", model.num_params());
            model.CheckTheta(th, "theta");
            return CsrParts(model.Evaluate(th));
          },
          py::arg("theta"),
          "P_theta as (data, indices, indptr, shape) for scipy.sparse.csr_matrix; shape (n*m, n), row s*m + "
          "a")
      .def(
          "fit_mle",
          [](const D& d, std::uint64_t seed) {
            py::gil_scoped_release release;
            return d.domain->FitMle(seed);
          },
          py::arg("seed"), "theta fitted by maximum likelihood (paper Eq 2), float64 (p,)");
}

}  // namespace rdfl::python
