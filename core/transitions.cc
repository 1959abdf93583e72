#include "core/transitions.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace rdfl {

void SparsityPattern::Validate(const std::string& what) const {
  if (rows < 0 || cols < 0) throw InputError(Cat(what, ": negative size"));
  if (static_cast<int>(row_ptr.size()) != rows + 1 || row_ptr.front() != 0 || row_ptr.back() != nnz())
    throw InputError(Cat(what, ": row_ptr must have rows+1 = ", rows + 1, " entries from 0 to nnz"));
  for (int i = 0; i < rows; ++i) {
    if (row_ptr[i + 1] < row_ptr[i]) throw InputError(Cat(what, ": row_ptr decreases at row ", i));
    for (int e = row_ptr[i]; e < row_ptr[i + 1]; ++e) {
      if (col[e] < 0 || col[e] >= cols)
        throw InputError(Cat(what, ": row ", i, " has column ", col[e], " outside [0, ", cols, ")"));
      if (e > row_ptr[i] && col[e] <= col[e - 1])
        throw InputError(Cat(what, ": row ", i, " columns are not strictly increasing"));
    }
  }
}

int SparsityPattern::FindOrMinusOne(int row, int column) const {
  const auto begin = col.begin() + row_ptr[row], end = col.begin() + row_ptr[row + 1];
  const auto it = std::lower_bound(begin, end, column);
  return it != end && *it == column ? static_cast<int>(it - col.begin()) : -1;
}

SparsityPattern SparsityPattern::FromRows(int num_cols, std::vector<std::vector<int>> row_cols) {
  SparsityPattern p;
  p.rows = static_cast<int>(row_cols.size());
  p.cols = num_cols;
  p.row_ptr.assign(1, 0);
  for (auto& r : row_cols) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    p.col.insert(p.col.end(), r.begin(), r.end());
    p.row_ptr.push_back(static_cast<int>(p.col.size()));
  }
  p.Validate("sparsity pattern");
  return p;
}

void ValidateTransitions(const TransitionsD& P, int num_actions, const std::string& what) {
  const SparsityPattern& pat = *P.pattern;
  if (static_cast<int>(P.values.size()) != pat.nnz())
    throw NumericalError(
        Cat(what, ": ", P.values.size(), " values for a pattern with ", pat.nnz(), " entries"));
  constexpr double kTol = 1e-9;
  for (int i = 0; i < pat.rows; ++i) {
    double sum = 0.0;
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) {
      const double v = P.values[e];
      if (!std::isfinite(v) || v < -kTol || v > 1.0 + kTol)
        throw NumericalError(Cat(what, ": P(s'=", pat.col[e], " | s=", i / num_actions,
                                 ", a=", i % num_actions, ") = ", v, " is not a probability"));
      sum += v;
    }
    if (sum > 1.0 + kTol)
      throw NumericalError(
          Cat(what, ": row s=", i / num_actions, ", a=", i % num_actions, " sums to ", sum, " > 1"));
  }
}

void CheckTermination(const TransitionsD& P, const Termination& termination, int num_actions,
                      const std::string& what) {
  if (termination.kind == Termination::Kind::kAnyRow) return;
  const SparsityPattern& pat = *P.pattern;
  constexpr double kTol = 1e-9;
  for (int i = 0; i < pat.rows; ++i) {
    double sum = 0.0;
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) sum += P.values[e];
    if (sum < 1.0 - kTol && !termination.Allows(i))
      throw NumericalError(Cat(what, ": row s=", i / num_actions, ", a=", i % num_actions, " (row ", i,
                               ") sums to ", sum,
                               " < 1, but the domain declares no termination there"
                               " (declared: ",
                               termination.Describe(),
                               "); add the missing mass, or declare"
                               " the row terminating (Problem::termination, docs/writing-a-domain.md)"));
  }
}

TransitionsD TransitionsFromTriplets(int rows, int cols,
                                     const std::vector<Eigen::Triplet<double>>& triplets) {
  Eigen::SparseMatrix<double, Eigen::RowMajor, int> m(rows, cols);
  m.setFromTriplets(triplets.begin(), triplets.end());
  m.makeCompressed();
  auto pat = std::make_shared<SparsityPattern>();
  pat->rows = rows;
  pat->cols = cols;
  pat->row_ptr.assign(m.outerIndexPtr(), m.outerIndexPtr() + rows + 1);
  pat->col.assign(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
  TransitionsD P;
  P.values.assign(m.valuePtr(), m.valuePtr() + m.nonZeros());
  P.pattern = std::move(pat);
  return P;
}

}  // namespace rdfl
