#pragma once
// Keyword arguments from Python set the same text fields the CLI's flags set
// (experiments/api/settings.h, train_settings.h), and are resolved by the same code: the
// same defaults, the same validation and the same one-line messages (naming the flag,
// which errors.cc spells as the keyword on the way to Python: `w_train` for `--w-train`).
#include <pybind11/pybind11.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "experiments/api/settings.h"
#include "experiments/api/train_settings.h"

namespace rdfl::python {

// keyword -> its values as text (one entry, or several for a repeatable flag such as pw)
using FlagValues = std::map<std::string, std::vector<std::string>>;

// A keyword's value as the text its flag would take: str as is, integers in decimal,
// other reals by repr (shortest text that round-trips); bool and anything else refused.
std::string FlagText(pybind11::handle value, const std::string& key);
// keyword -> values: None is dropped (the default), a list or tuple gives several values.
FlagValues ToFlagValues(const pybind11::dict& kwargs);

// Where each keyword goes. A keyword not in the table is an error listing the accepted.
class FlagTable {
 public:
  explicit FlagTable(std::string function) : function_(std::move(function)) {}
  FlagTable& Text(const std::string& key, std::string* field);
  FlagTable& List(const std::string& key, std::vector<std::string>* field);
  // seed and every solver setting (experiments/method/solver_settings.h), '-' spelled '_'.
  FlagTable& Solver(cli::SolverFlags* s);
  FlagTable& Pw(cli::PwFlags* p);  // pw pw_points pw_rule
  void Apply(const FlagValues& values) const;

 private:
  std::string function_;
  std::map<std::string, std::string*> text_;
  std::map<std::string, std::function<void(const std::string&)>> setters_;  // typed fields
  std::map<std::string, std::vector<std::string>*> lists_;
};

}  // namespace rdfl::python
