#include "experiments/report/separating_digits.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace rdfl {

namespace {

// Decimals that give the largest magnitude `significant` significant digits (at least
// `floor`): 0.95 → 6 for 6 digits, 12.3 → 4, 0 → 6.
int CapDecimals(const std::vector<double>& column, const SeparatingDigitsOptions& options) {
  double largest = 0.0;
  for (double v : column)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  const int integer_digits = largest >= 1.0 ? static_cast<int>(std::floor(std::log10(largest))) + 1 : 0;
  // Below 1 the leading zeros after the point are not significant: 0.0123 needs 6 + 1 decimals.
  const int leading_zeros =
      largest > 0.0 && largest < 1.0 ? -static_cast<int>(std::floor(std::log10(largest))) - 1 : 0;
  return std::max(options.min_decimals, options.max_significant_digits - integer_digits + leading_zeros);
}

// Which values print the same at `decimals`: the class index of each value.
std::vector<std::size_t> Classes(const std::vector<double>& column, int decimals) {
  std::vector<std::string> text;
  for (double v : column) text.push_back(FixedDecimals(v, decimals));
  std::vector<std::size_t> classes;
  for (const auto& t : text)
    classes.push_back(static_cast<std::size_t>(std::find(text.begin(), text.end(), t) - text.begin()));
  return classes;
}

}  // namespace

std::string FixedDecimals(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(std::max(0, decimals)) << value;
  std::string s = out.str();
  // "-0.00" reads as a sign that is not there.
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

int SeparatingDecimals(const std::vector<double>& column, const SeparatingDigitsOptions& options) {
  const int cap = CapDecimals(column, options);
  const std::vector<std::size_t> at_cap = Classes(column, cap);
  for (int d = options.min_decimals; d < cap; ++d) {
    const std::vector<std::size_t> at_d = Classes(column, d);
    bool separates = true;
    for (std::size_t i = 0; i < column.size() && separates; ++i)
      for (std::size_t j = 0; j < i && separates; ++j)
        if (at_cap[i] != at_cap[j] && at_d[i] == at_d[j]) separates = false;
    if (separates) return d;
  }
  return cap;
}

std::vector<std::string> FormatSeparating(const std::vector<double>& column,
                                          const SeparatingDigitsOptions& options) {
  const int decimals = SeparatingDecimals(column, options);
  std::vector<std::string> out;
  for (double v : column) out.push_back(FixedDecimals(v, decimals));
  return out;
}

}  // namespace rdfl
