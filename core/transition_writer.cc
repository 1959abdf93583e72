#include "core/transition_writer.h"

#include "core/error.h"

namespace rdfl {

namespace {

// "P(s'=c | s=S, a=A)" when the pattern is (n·m) × n, else "entry (row, c)".
std::string EntryName(const SparsityPattern& p, int row, int column) {
  if (p.cols > 0 && p.rows % p.cols == 0 && row >= 0 && row < p.rows) {
    const int m = p.rows / p.cols;
    return Cat("P(s'=", column, " | s=", row / m, ", a=", row % m, ") (row ", row, ", column ", column, ")");
  }
  return Cat("entry (row ", row, ", column ", column, ")");
}

std::string RowHolds(const SparsityPattern& p, int row) {
  if (row < 0 || row >= p.rows) return Cat("the pattern has rows 0..", p.rows - 1);
  const int begin = p.row_ptr[row], end = p.row_ptr[row + 1];
  if (begin == end) return Cat("row ", row, " has no entries");
  return Cat("row ", row, " holds ", end - begin, " columns in [", p.col[begin], ", ", p.col[end - 1], "]");
}

}  // namespace

void ThrowNotInPattern(const SparsityPattern& pattern, int row, int column, const char* model) {
  throw NumericalError(Cat(model, " writes ", EntryName(pattern, row, column),
                           ", which is not in its sparsity pattern (", RowHolds(pattern, row),
                           "); pattern() must hold every entry P_θ can reach for θ in the bounds"));
}

void ThrowEntryOutOfRange(const SparsityPattern& pattern, int row, int offset, const char* model) {
  if (row < 0)
    throw NumericalError(Cat(model, " writes entry ", offset, " of a pattern with ", pattern.nnz(),
                             " entries (valid: 0..", pattern.nnz() - 1, ")"));
  throw NumericalError(Cat(model, " writes entry ", offset, " of row ", row,
                           ", which is not in its sparsity pattern (", RowHolds(pattern, row), ")"));
}

}  // namespace rdfl
