#pragma once
// Sparse transition matrices P (n*m rows, n columns) in compressed-row form over a
// fixed sparsity pattern. A model class declares its pattern once; every evaluation at
// any θ (double or Jet) fills the same value array, which is what lets the solvers
// compute a symbolic factorisation once per pattern and reuse it everywhere.
// A row whose entries sum to less than one terminates with the missing mass.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

#include "core/problem.h"

namespace rdfl {

struct SparsityPattern {
  int rows = 0;
  int cols = 0;
  std::vector<int> row_ptr;  // size rows + 1
  std::vector<int> col;      // size nnz, strictly increasing within each row

  int nnz() const { return static_cast<int>(col.size()); }
  // The index of entry (row, column) in `col` / a value array, or −1 if it is not in the
  // pattern: check it before indexing. Model classes write through TransitionWriter
  // (core/transition_writer.h), whose At/Add check for them.
  int FindOrMinusOne(int row, int column) const;
  // Throws InputError if the arrays are inconsistent (sizes, ordering, ranges).
  void Validate(const std::string& what) const;

  // Builds a pattern from per-row column lists (each sorted and deduplicated here).
  static SparsityPattern FromRows(int cols, std::vector<std::vector<int>> rows);
};

template <class T>
struct Transitions {
  std::shared_ptr<const SparsityPattern> pattern;
  std::vector<T> values;  // aligned with pattern->col

  int rows() const { return pattern->rows; }
  int cols() const { return pattern->cols; }
  // A read-only Eigen view (CSR) sharing the arrays.
  Eigen::Map<const Eigen::SparseMatrix<T, Eigen::RowMajor, int>> view() const {
    return {pattern->rows,           pattern->cols,       pattern->nnz(),
            pattern->row_ptr.data(), pattern->col.data(), values.data()};
  }
};

using TransitionsD = Transitions<double>;

// Checks a double transition matrix: finite, entries in [0, 1], row sums ≤ 1 (+tol).
// Throws NumericalError naming `what`, the row (as state/action) and the value.
void ValidateTransitions(const TransitionsD& P, int num_actions, const std::string& what);

// Checks that every row summing below one (by more than 1e-9) is one that `termination`
// allows to terminate; NumericalError naming `what`, the row (as state/action), its sum
// and how to declare it (Problem::termination, docs/writing-a-domain.md).
void CheckTermination(const TransitionsD& P, const Termination& termination, int num_actions,
                      const std::string& what);

// Builds transitions from a dense-ish list of triplets (row, col, prob); used by domains
// that construct P* directly. Duplicate entries are summed.
TransitionsD TransitionsFromTriplets(int rows, int cols, const std::vector<Eigen::Triplet<double>>& triplets);

}  // namespace rdfl
