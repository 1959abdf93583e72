// experiments/report/separating_digits.h: compare's return columns print enough decimals
// that methods whose returns differ read differently (issue 31, class 7: at 2 decimals,
// returns near 1 all read "0.95"), and no more than that.
#include "experiments/report/separating_digits.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace rdfl {
namespace {

TEST_CASE("separating digits: returns close together print differently, equal returns print equal") {
  // Two methods 6e-4 apart near 1: 2 decimals read "0.95" for both, 3 tell them apart.
  const auto close = FormatSeparating({0.9512, 0.9518});
  CHECK(close[0] != close[1]);
  CHECK(close[0] == "0.951");
  CHECK(close[1] == "0.952");
  // 4e-5 apart: 4 decimals read 0.9512 twice, 5 do not.
  const auto closer = FormatSeparating({0.95120, 0.95124, 0.5});
  CHECK(closer[0] == "0.95120");
  CHECK(closer[1] == "0.95124");
  CHECK(closer[2] == "0.50000");
  // Equal values, and values that differ only beyond 6 significant digits, print equal
  // and do not widen the column beyond the 2 decimals the table always had.
  const auto equal = FormatSeparating({0.95, 0.95, 0.95});
  CHECK(equal[0] == "0.95");
  CHECK(equal[1] == "0.95");
  const auto noise = FormatSeparating({0.9512341, 0.95123412});
  CHECK(noise[0] == noise[1]);
  CHECK(noise[0] == "0.95");
  // The cap counts significant digits of the largest magnitude: 12345.678 and 12345.679
  // agree in 6 digits (and 2 decimals are the floor).
  const auto large = FormatSeparating({12345.678, 12345.679});
  CHECK(large[0] == large[1]);
  // A negative zero reads as zero.
  CHECK(FormatSeparating({-1e-9, 0.5})[0] == "0.00");
  CHECK(FormatSeparating({}).empty());
}

TEST_CASE("separating digits: on random columns, values apart by more than the cap's rounding differ") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int widened = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Returns near a random scale, 2 to 6 methods, spread 10^-1 … 10^-8 of the scale.
    const double scale = std::pow(10.0, std::floor(unit(rng) * 6.0) - 2.0) * (unit(rng) < 0.5 ? -1 : 1);
    const double spread = std::pow(10.0, -1.0 - 7.0 * unit(rng));
    const int n = 2 + static_cast<int>(unit(rng) * 5.0);
    std::vector<double> column;
    for (int i = 0; i < n; ++i) column.push_back(scale * (1.0 - spread * unit(rng)));
    if (unit(rng) < 0.2) column.push_back(column.front());  // a tie
    const int d = SeparatingDecimals(column);
    const auto text = FormatSeparating(column);
    double largest = 0.0;
    for (double v : column) largest = std::max(largest, std::abs(v));
    // The cap: 6 significant digits of the largest magnitude, never fewer than 2 decimals.
    const int cap = std::max(2, 6 - static_cast<int>(std::floor(std::log10(largest))) - 1);
    CHECK(d >= 2);
    CHECK(d <= cap);
    widened += d > 2;
    for (std::size_t i = 0; i < column.size(); ++i) {
      // Each string is its value rounded to d decimals.
      CHECK(std::abs(std::stod(text[i]) - column[i]) <= 0.5000001 * std::pow(10.0, -d));
      for (std::size_t j = 0; j < i; ++j) {
        // Apart by more than one unit of the cap's last digit: never printed equal.
        if (std::abs(column[i] - column[j]) > std::pow(10.0, -cap)) CHECK(text[i] != text[j]);
        if (column[i] == column[j]) CHECK(text[i] == text[j]);
      }
    }
    // Minimal: one decimal fewer merges two values that the chosen count tells apart.
    if (d > 2) {
      bool merges = false;
      for (std::size_t i = 0; i < column.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          merges |= text[i] != text[j] && FixedDecimals(column[i], d - 1) == FixedDecimals(column[j], d - 1);
      CHECK(merges);
    }
  }
  CHECK(widened > 500);  // the trials reach the case the fix is for
}

}  // namespace
}  // namespace rdfl
