#include "py_methods.h"

#include <pybind11/stl.h>
#include <sys/stat.h>

#include "arrays.h"
#include "core/error.h"
#include "core/parse.h"
#include "core/plugin_loader.h"
#include "core/registry.h"
#include "experiments/io/json_io.h"
#include "experiments/io/version.h"
#include "experiments/method/gradcheck.h"
#include "experiments/method/training.h"
#include "experiments/sweep/results_store.h"
#include "flags.h"
#include "json_to_python.h"
#include "py_domain.h"
#include "stop_on_signal.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

// Solver flags start from the domain instance: its name, options and seed.
cli::SolverFlags SolverOf(const PyDomain& d) {
  cli::SolverFlags s;
  s.domain = d.name;
  s.domain_options = d.options;
  s.seed = d.seed;
  return s;
}

// `rdfl train --json`.
py::object Train(const std::shared_ptr<PyDomain>& d, const std::string& method, const py::dict& kwargs) {
  cli::TrainFlags f;
  f.solver = SolverOf(*d);
  FlagTable("rdfl.train")
      .Solver(&f.solver)
      .Pw(&f.pw)
      .Text("w_train", &f.w_train)
      .Text("lam", &f.lambda)
      .Text("delta", &f.delta)
      .Text("dual_steps", &f.dual_steps)
      .Text("restarts", &f.restarts)
      .Text("iterations", &f.iterations)
      .Text("learning_rate", &f.learning_rate)
      .Text("grad_mode", &f.grad_mode)
      .Text("policy", &f.policy)
      .Text("pw_schedule", &f.pw_schedule)
      .Apply(ToFlagValues(kwargs));
  const Method m = ParseMethod(method);
  const TrainSettings settings = f.Resolve(*d->domain, m);
  // Ctrl-C stops training after its current Adam step (stop_on_signal.h): the partial
  // result comes back with "interrupted": true, which rdfl.train raises as
  // rdfl.TrainingInterrupted (docs/python.md, "Interrupting").
  StopOnSignal signals;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    const TrainResult result = rdfl::Train(*d->domain, settings, signals.Token());
    j = cli::TrainResultJson(*d->domain, d->name, d->options, settings, result);
  }
  py::object out = ToPython(j);
  signals.RaiseOther(out);
  return out;
}

// `rdfl evaluate --json`: theta None plans with the true dynamics (--true-model); w (a
// list of preferences as text) or pw, exactly one.
py::object Evaluate(const std::shared_ptr<PyDomain>& d, py::object theta, const py::dict& kwargs) {
  cli::EvaluateSettings settings;
  settings.solver = SolverOf(*d);
  FlagTable("rdfl.evaluate")
      .Solver(&settings.solver)
      .Pw(&settings.pw)
      .List("w", &settings.w)
      .Text("policy", &settings.policy)
      .Apply(ToFlagValues(kwargs));
  if (settings.w.empty() == settings.pw.pw.empty())
    throw InputError("rdfl.evaluate: give exactly one of w=[...] or pw=SPEC");
  if (settings.pw.pw.size() > 1) throw InputError("--pw: rdfl evaluate takes one P(w) spec");
  const Domain& domain = *d->domain;
  std::optional<Eigen::VectorXd> th;
  if (!theta.is_none()) th = VectorArg(theta, "theta", domain.model().num_params());
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    DeployedEvaluation evaluation;
    j = cli::DeployedEvaluationJson(domain, d->name, settings, th, &evaluation);
  }
  return ToPython(j);
}

// `rdfl gradcheck --json`: the CLI's own resolution and document (cli::GradientCheckJson).
py::object Gradcheck(const std::shared_ptr<PyDomain>& d, py::object theta, const std::string& objective,
                     const py::dict& kwargs) {
  cli::GradcheckSettings settings;
  settings.solver = SolverOf(*d);
  settings.objective = objective;
  FlagTable("rdfl.gradcheck")
      .Solver(&settings.solver)
      .Pw(&settings.pw)
      .Text("w_train", &settings.w_train)
      .Text("lam", &settings.lambda)
      .Text("rtol", &settings.rtol)
      .Text("atol", &settings.atol)
      .Text("fd_step", &settings.fd_step)
      .Apply(ToFlagValues(kwargs));
  const Domain& domain = *d->domain;
  Eigen::VectorXd th = domain.model().default_theta();
  if (!theta.is_none()) th = VectorArg(theta, "theta", domain.model().num_params());
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    GradientCheckReport report;
    j = cli::GradientCheckJson(domain, d->name, settings, th, &report);
  }
  return ToPython(j);
}

// `rdfl export`: the files in `out` and problem.json's document (cli::ExportProblem).
py::object Export(const std::shared_ptr<PyDomain>& d, const std::string& out, py::object theta,
                  const py::dict& kwargs) {
  cli::ExportSettings settings;
  settings.solver = SolverOf(*d);
  settings.out = out;
  FlagTable("rdfl.export")
      .Solver(&settings.solver)
      .Pw(&settings.pw)
      .Text("w_train", &settings.w_train)
      .Text("lam", &settings.lambda)
      .Apply(ToFlagValues(kwargs));
  const Domain& domain = *d->domain;
  std::optional<Eigen::VectorXd> th;
  if (!theta.is_none()) th = VectorArg(theta, "theta", domain.model().num_params());
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    j = cli::ExportProblem(domain, d->name, settings, th);
  }
  return ToPython(j);
}

py::list Domains() {
  py::list out;
  // Both families are listed; rdfl.Domain builds the tabular ones (an LQR name is refused
  // with a message saying to use the rdfl binary: docs/python.md, "LQR domains").
  for (const auto& info : DomainRegistry::Global().List()) {
    py::dict row;
    row["name"] = info.name;
    row["description"] = info.description;
    row["plugin"] = PluginOrigin(info.name);
    row["family"] = ToString(info.family);
    out.append(row);
  }
  return out;
}

py::list SweepRows(const std::string& folder) {
  struct stat st {};
  if (::stat((folder + "/results.jsonl").c_str(), &st) != 0)
    throw InputError(Cat("rdfl.read_sweep: '", folder, "' has no results.jsonl (not an rdfl sweep folder?)"));
  std::vector<nlohmann::json> rows;
  {
    py::gil_scoped_release release;
    rows = ResultsStore::ReadRows(folder);
  }
  py::list out;
  for (const auto& row : rows) out.append(ToPython(row));
  return out;
}

}  // namespace

void BindMethods(py::module_& m) {
  m.def("domains", &Domains);
  m.def(
      "load_plugin", [](const std::string& path) { LoadPlugin(path); }, py::arg("path"));
  m.def("train", &Train, py::arg("domain"), py::arg("method"), py::arg("flags"));
  m.def("evaluate", &Evaluate, py::arg("domain"), py::arg("theta"), py::arg("flags"));
  m.def("gradcheck", &Gradcheck, py::arg("domain"), py::arg("theta"), py::arg("objective"), py::arg("flags"));
  m.def("export", &Export, py::arg("domain"), py::arg("out"), py::arg("theta"), py::arg("flags"));
  m.def("sweep_rows", &SweepRows, py::arg("folder"));
}

}  // namespace rdfl::python
