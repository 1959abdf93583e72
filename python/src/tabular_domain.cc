#include "tabular_domain.h"

#include <pybind11/stl.h>

#include "arrays.h"
#include "core/error.h"
#include "core/model_validation.h"
#include "domains/file/file_domain.h"
#include "py_domain.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

constexpr const char* kName = "rdfl.TabularDomain";

}  // namespace

namespace {

Termination TerminationArg(py::handle terminates) {
  if (terminates.is_none()) return Termination::None();
  if (py::isinstance<py::str>(terminates)) {
    const std::string text = terminates.cast<std::string>();
    if (text == "none") return Termination::None();
    if (text == "any") return Termination::AnyRow();
  } else if (py::isinstance<py::sequence>(terminates)) {
    std::vector<int> rows;
    for (py::handle row : py::reinterpret_borrow<py::sequence>(terminates)) {
      if (!py::isinstance<py::int_>(row) || py::isinstance<py::bool_>(row))
        throw InputError("terminates: the rows must be integers s*m + a");
      rows.push_back(row.cast<int>());
    }
    return Termination::Rows(std::move(rows));
  }
  throw InputError("terminates: expected None, \"none\", \"any\" or a list of rows s*m + a");
}

}  // namespace

FileDomainInput TabularMdpInput(py::handle P_true, py::handle rewards, py::handle d0, double gamma,
                                double tau, py::handle terminates) {
  FileDomainInput in;
  in.termination = TerminationArg(terminates);
  in.problem_name = kName;
  in.P_true = {"P_true", MatrixArg(P_true, "P_true")};
  const int rows = in.P_true.matrix.rows, n = in.P_true.matrix.cols;
  if (n < 1 || rows < n || rows % n != 0)
    throw InputError(Cat("P_true: must be (n*m) x n, n states and m actions (got ", rows, " x ", n, ")"));
  in.n = n;
  in.m = rows / n;
  in.gamma = gamma;
  in.tau = tau;
  in.rewards = {"rewards", MatrixArg(rewards, "rewards")};
  in.rewards_label = "rewards";
  in.d0 = {"d0", ColumnArg(d0, "d0")};
  return in;
}

namespace {

std::shared_ptr<PyDomain> MakeTabularDomain(py::handle P_true, py::handle kernels, py::handle rewards,
                                            py::handle d0, double gamma, double tau, py::handle terminates) {
  FileDomainInput in = TabularMdpInput(P_true, rewards, d0, gamma, tau, terminates);
  if (py::isinstance<py::str>(kernels) || !py::isinstance<py::sequence>(kernels))
    throw InputError("kernels: expected a list of (n*m) x n arrays or sparse matrices");
  const auto list = py::reinterpret_borrow<py::sequence>(kernels);
  if (list.size() == 0) throw InputError("kernels: give at least one model kernel");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string name = Cat("kernels[", k, "]");
    in.kernels.push_back({name, MatrixArg(list[k], name)});
  }
  auto d = std::make_shared<PyDomain>();
  d->domain = std::make_unique<FileDomain>(in);
  d->name = "tabular";
  ValidateDomainModel(*d->domain, d->name);
  return d;
}

}  // namespace

void BindTabularDomain(py::module_& m) {
  m.def("tabular_domain", &MakeTabularDomain, py::arg("P_true"), py::arg("kernels"), py::arg("rewards"),
        py::arg("d0"), py::arg("gamma"), py::arg("tau"), py::arg("terminates"));
}

}  // namespace rdfl::python
