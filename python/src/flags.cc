#include "flags.h"

#include <algorithm>

#include "core/error.h"
#include "experiments/method/solver_settings.h"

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
  setters_["seed"] = [s](const std::string& text) { s->Set("seed", text); };
  for (const auto& setting : SolverSettings()) {
    std::string key = setting.flag;
    std::replace(key.begin(), key.end(), '-', '_');
    setters_[key] = [s, flag = setting.flag](const std::string& text) { s->Set(flag, text); };
  }
  return *this;
}

FlagTable& FlagTable::Pw(cli::PwFlags* p) {
  return List("pw", &p->pw).Text("pw_points", &p->points).Text("pw_rule", &p->rule);
}

void FlagTable::Apply(const FlagValues& values) const {
  for (const auto& [key, given] : values) {
    if (const auto st = setters_.find(key); st != setters_.end()) {
      if (given.size() != 1)
        throw InputError(Cat(function_, ": ", key, " takes one value (got ", given.size(), ")"));
      st->second(given.front());
    } else if (const auto it = text_.find(key); it != text_.end()) {
      if (given.size() != 1)
        throw InputError(Cat(function_, ": ", key, " takes one value (got ", given.size(), ")"));
      *it->second = given.front();
    } else if (const auto jt = lists_.find(key); jt != lists_.end()) {
      *jt->second = given;
    } else {
      std::string accepted;
      for (const auto& [k, f] : setters_) accepted += (accepted.empty() ? "" : ", ") + k;
      for (const auto& [k, f] : text_) accepted += (accepted.empty() ? "" : ", ") + k;
      for (const auto& [k, f] : lists_) accepted += (accepted.empty() ? "" : ", ") + k;
      throw InputError(Cat(function_, ": unknown keyword '", key, "' (accepted: ", accepted, ")"));
    }
  }
}

}  // namespace rdfl::python
