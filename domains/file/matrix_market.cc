#include "domains/file/matrix_market.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/regular_file.h"

namespace rdfl {

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool IsBlankOrComment(const std::string& line) {
  const auto p = line.find_first_not_of(" \t\r");
  return p == std::string::npos || line[p] == '%';
}

}  // namespace

Eigen::MatrixXd MatrixMarket::ToDense() const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (const auto& t : entries) m(t.row(), t.col()) += t.value();
  return m;
}

MatrixMarket ReadMatrixMarket(const std::string& path) {
  std::istringstream in(ReadRegularFile(path, path));
  return ParseMatrixMarket(in, path);
}

MatrixMarket ParseMatrixMarket(std::istream& in, const std::string& path) {
  int line_no = 0;
  std::string line;
  const auto fail = [&](const std::string& what) { return InputError(Cat(path, ":", line_no, ": ", what)); };

  ++line_no;
  if (!std::getline(in, line)) throw fail("empty file (expected a %%MatrixMarket header)");
  std::istringstream header(Lower(line));
  std::string banner, object, format, field, symmetry;
  header >> banner >> object >> format >> field >> symmetry;
  if (banner != "%%matrixmarket" || object != "matrix")
    throw fail("expected the header '%%MatrixMarket matrix coordinate|array real general'");
  if (format != "coordinate" && format != "array")
    throw fail(Cat("unsupported format '", format, "' (accepted: coordinate, array)"));
  if (field != "real" && field != "integer" && field != "double")
    throw fail(Cat("unsupported field '", field, "' (accepted: real)"));
  if (symmetry != "general") throw fail(Cat("unsupported symmetry '", symmetry, "' (accepted: general)"));
  const bool coordinate = format == "coordinate";

  while (std::getline(in, line) && (++line_no, IsBlankOrComment(line))) {
  }
  if (!in) throw fail("missing the size line");
  MatrixMarket m;
  long long count = 0;
  {
    std::istringstream size(line);
    std::string extra;
    if (!(size >> m.rows >> m.cols) || (coordinate && !(size >> count)) || (size >> extra) || m.rows < 1 ||
        m.cols < 1 || count < 0)
      throw fail(coordinate ? "expected the size line 'rows cols entries' (positive integers)"
                            : "expected the size line 'rows cols' (positive integers)");
  }
  if (!coordinate) count = static_cast<long long>(m.rows) * m.cols;
  if (coordinate && count > static_cast<long long>(m.rows) * m.cols)
    throw fail("more entries than rows * cols");
  // The size line is a claim, not a promise: reserve no more than a modest amount up front.
  m.entries.reserve(static_cast<std::size_t>(std::min<long long>(count, 1 << 20)));
  long long read = 0;
  while (read < count && std::getline(in, line)) {
    ++line_no;
    if (IsBlankOrComment(line)) continue;
    std::istringstream entry(line);
    std::string extra;
    long long i = 0, j = 0;
    double v = 0.0;
    if (coordinate) {
      if (!(entry >> i >> j >> v) || (entry >> extra)) throw fail("expected an entry 'row col value'");
      if (i < 1 || i > m.rows || j < 1 || j > m.cols)
        throw fail(Cat("entry (", i, ", ", j, ") is outside the ", m.rows, " x ", m.cols,
                       " matrix (indices are 1-based)"));
    } else {
      if (!(entry >> v) || (entry >> extra)) throw fail("expected one value per line");
      i = read % m.rows + 1;  // column-major
      j = read / m.rows + 1;
    }
    if (!std::isfinite(v)) throw fail(Cat("value ", v, " is not finite"));
    // Dense files list zeros too; they are not part of a sparsity pattern.
    if (coordinate || v != 0.0) m.entries.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), v);
    ++read;
  }
  if (read < count) throw fail(Cat("the file ends after ", read, " of ", count, " entries"));
  while (std::getline(in, line)) {
    ++line_no;
    if (!IsBlankOrComment(line)) throw fail(Cat("unexpected data after the ", count, " entries"));
  }
  return m;
}

}  // namespace rdfl
