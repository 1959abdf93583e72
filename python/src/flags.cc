#include "flags.h"

#include "core/error.h"

namespace py = pybind11;

namespace rdfl::python {

std::string FlagText(py::handle value, const std::string& key) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  const std::string type = py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
  if (py::isinstance<py::bool_>(value) || type == "bool_")
    throw InputError(Cat(key, ": expected a number or text (got a bool)"));
  if (PyIndex_Check(value.ptr())) return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
    return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  throw InputError(Cat(key, ": expected a number or text (got ", type, ")"));
}

FlagValues ToFlagValues(const py::dict& kwargs) {
  FlagValues out;
  for (const auto& [k, v] : kwargs) {
    const std::string key = py::str(k);
    if (v.is_none()) continue;
    std::vector<std::string>& values = out[key];
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      for (const auto& item : v) values.push_back(FlagText(item, key));
    } else {
      values.push_back(FlagText(v, key));
    }
  }
  return out;
}

FlagTable& FlagTable::Text(const std::string& key, std::string* field) {
  text_[key] = field;
  return *this;
}

FlagTable& FlagTable::List(const std::string& key, std::vector<std::string>* field) {
  lists_[key] = field;
  return *this;
}

FlagTable& FlagTable::Solver(cli::SolverFlags* s) {
  return Text("seed", &s->seed)
      .Text("tau", &s->tau)
      .Text("planner", &s->planner)
      .Text("lu", &s->lu)
      .Text("tolerance", &s->tolerance)
      .Text("threads", &s->threads)
      .Text("preconditioner", &s->preconditioner);
}

FlagTable& FlagTable::Pw(cli::PwFlags* p) {
  return List("pw", &p->pw).Text("pw_points", &p->points).Text("pw_rule", &p->rule);
}

void FlagTable::Apply(const FlagValues& values) const {
  for (const auto& [key, given] : values) {
    if (const auto it = text_.find(key); it != text_.end()) {
      if (given.size() != 1)
        throw InputError(Cat(function_, ": ", key, " takes one value (got ", given.size(), ")"));
      *it->second = given.front();
    } else if (const auto jt = lists_.find(key); jt != lists_.end()) {
      *jt->second = given;
    } else {
      std::string accepted;
      for (const auto& [k, f] : text_) accepted += (accepted.empty() ? "" : ", ") + k;
      for (const auto& [k, f] : lists_) accepted += ", " + k;
      throw InputError(Cat(function_, ": unknown keyword '", key, "' (accepted: ", accepted, ")"));
    }
  }
}

}  // namespace rdfl::python
