#pragma once
// Arrays from Python, checked before they reach the engine. A bad array (wrong dtype,
// shape or memory layout, not an array at all) is an InputError naming the argument
// and what it accepts, so Python sees one ValueError, never a crash or a silent cast.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>

#include "domains/file/matrix_market.h"

namespace rdfl::python {

// A vector of float64: a 1-D C-contiguous float64 ndarray, or a list/tuple of numbers.
// Copied (θ is small, and the engine may run without the GIL while Python mutates the
// array). expected_size < 0 accepts any size.
Eigen::VectorXd VectorArg(pybind11::handle value, const std::string& name, Eigen::Index expected_size = -1);

// A matrix for the tabular domain: a 2-D float64 ndarray (C- or Fortran-contiguous; its
// non-zeros are the entries, as for a Matrix Market array file) or a SciPy sparse matrix
// of float64 (its stored entries, duplicates summed). Copied into triplets.
MatrixMarket MatrixArg(pybind11::handle value, const std::string& name);
// The same for a vector (1-D ndarray or list): an n x 1 matrix.
MatrixMarket ColumnArg(pybind11::handle value, const std::string& name);

}  // namespace rdfl::python
