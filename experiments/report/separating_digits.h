// Numbers of one table column printed with as many decimals as it takes to tell the rows
// apart (issue 31, class 7: with returns near 1, two decimals made every method read the
// same). One count of decimals per column, so the column stays aligned.
#pragma once

#include <string>
#include <vector>

namespace rdfl {

struct SeparatingDigitsOptions {
  int min_decimals = 2;            // what the table printed before: never fewer
  int max_significant_digits = 6;  // beyond, differences are training noise, not a result
};

// The smallest count of decimals d ≥ min_decimals such that any two values of the column
// that print differently at the cap (max_significant_digits significant digits of the
// largest magnitude) also print differently at d. Values equal at the cap do not add
// decimals: they print equal. Non-finite values are not looked at (the table refuses them).
int SeparatingDecimals(const std::vector<double>& column, const SeparatingDigitsOptions& options = {});

// `value` in fixed notation with `decimals` decimals.
std::string FixedDecimals(double value, int decimals);

// Every value of `column` printed with SeparatingDecimals(column, options).
std::vector<std::string> FormatSeparating(const std::vector<double>& column,
                                          const SeparatingDigitsOptions& options = {});

}  // namespace rdfl
