#include "core/preference.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

Preference PreferenceFromScalar(double w) {
  Preference p(2);
  p << w, 1.0 - w;
  return p;
}

Preference ParsePreference(const std::string& text, int num_bases, const std::string& flag) {
  const std::vector<std::string> parts = Split(text, '/');
  Preference w;
  if (parts.size() == 1 && num_bases == 2) {
    const double x = ParseDouble(parts[0], flag);
    if (x < 0.0 || x > 1.0) throw InputError(Cat(flag, ": preference w must be in [0, 1] (got ", text, ")"));
    return PreferenceFromScalar(x);
  }
  if (static_cast<int>(parts.size()) != num_bases)
    throw InputError(Cat(flag, ": expected ", num_bases == 2 ? "a number in [0, 1] or " : "", num_bases,
                         " weights separated by '/' (got ", Quoted(text), ")"));
  w.resize(num_bases);
  for (int k = 0; k < num_bases; ++k) {
    w[k] = ParseDouble(parts[k], flag);
    if (w[k] < 0.0) throw InputError(Cat(flag, ": preference weights must be ≥ 0 (got ", Quoted(text), ")"));
  }
  if (std::abs(w.sum() - 1.0) > 1e-9)
    throw InputError(
        Cat(flag, ": preference weights must sum to 1 (got ", Quoted(text), ", sum ", w.sum(), ")"));
  return w;
}

std::string FormatPreference(const Preference& w) {
  std::ostringstream out;
  out.precision(12);
  if (w.size() == 2) {
    out << w[0];
    return out.str();
  }
  for (int k = 0; k < w.size(); ++k) out << (k ? "/" : "") << w[k];
  return out.str();
}

Eigen::VectorXd CombineRewards(const Eigen::MatrixXd& rewards, const Preference& w) {
  if (rewards.cols() != w.size())
    throw InputError(
        Cat("preference has ", w.size(), " weights but the domain has ", rewards.cols(), " reward bases"));
  return rewards * w;
}

}  // namespace rdfl
