#pragma once
// The one way a model class writes P_θ: a checked view over the value array of
// its fixed sparsity pattern. Writing an entry that is not in the pattern is a
// NumericalError naming the row (as s, a), the column and the model, never a
// write into another entry or past the array (a plugin that indexed
// values[pattern.Find(...)] with a missing entry wrote values[-1] and corrupted
// the heap).
//
// The checks cost one comparison per write (At: a binary search in one short
// row); model code is dominated by Jet arithmetic, so there is no unchecked
// variant here.
#include <string>

#include "core/transitions.h"

namespace rdfl {

// Throws the NumericalError for entry (row, column) missing from `pattern`,
// naming `model` (the class, from RDFL_DEFINE_MODEL_CLASS_SCALARS). Out of
// line: the error path stays out of the inner loops.
[[noreturn]] void ThrowNotInPattern(const SparsityPattern& pattern, int row, int column, const char* model);
[[noreturn]] void ThrowEntryOutOfRange(const SparsityPattern& pattern, int row, int offset,
                                       const char* model);

template <class T>
class TransitionWriter {
 public:
  TransitionWriter(const SparsityPattern& pattern, T* values, const char* model)
      : pattern_(pattern), values_(values), model_(model) {}

  const SparsityPattern& pattern() const { return pattern_; }
  int rows() const { return pattern_.rows; }
  int nnz() const { return pattern_.nnz(); }

  // Every entry set to zero (then add the row's mass with Add or At).
  void Clear() {
    for (int e = 0; e < pattern_.nnz(); ++e) values_[e] = T(0.0);
  }
  // P(column | row): the value of entry (row, column). Throws if it is not in
  // the pattern.
  T& At(int row, int column) {
    if (row < 0 || row >= pattern_.rows) ThrowNotInPattern(pattern_, row, column, model_);
    int lo = pattern_.row_ptr[row], hi = pattern_.row_ptr[row + 1];
    while (lo < hi) {  // lower_bound over the row's sorted columns
      const int mid = lo + (hi - lo) / 2;
      if (pattern_.col[mid] < column)
        lo = mid + 1;
      else
        hi = mid;
    }
    if (lo == pattern_.row_ptr[row + 1] || pattern_.col[lo] != column)
      ThrowNotInPattern(pattern_, row, column, model_);
    return values_[lo];
  }
  void Add(int row, int column, const T& value) { At(row, column) += value; }
  // The k-th entry of `row` (column pattern().col[row_ptr[row] + k]), for
  // models that loop over their own rows' entries. Throws unless 0 <= k < the
  // row's length.
  T& InRow(int row, int k) {
    if (row < 0 || row >= pattern_.rows || k < 0 || k >= pattern_.row_ptr[row + 1] - pattern_.row_ptr[row])
      ThrowEntryOutOfRange(pattern_, row, k, model_);
    return values_[pattern_.row_ptr[row] + k];
  }
  // Entry e of the pattern's arrays (pattern().col[e]), for models whose
  // parameters or precomputed slots are per entry. Throws unless 0 <= e <
  // nnz().
  T& Entry(int e) {
    if (e < 0 || e >= pattern_.nnz()) ThrowEntryOutOfRange(pattern_, -1, e, model_);
    return values_[e];
  }

 private:
  const SparsityPattern& pattern_;
  T* values_;
  const char* model_;
};

}  // namespace rdfl
