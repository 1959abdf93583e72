#pragma once
// A strict reader for the two Matrix Market forms numeric tools write by default
// (scipy.io.mmwrite, MATLAB mmwrite): "coordinate real general" (1-based i j value
// triplets) and "array real general" (dense, column-major). Anything else, a malformed
// line or an index out of range is an InputError "FILE:LINE: what is wrong".
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <istream>
#include <string>
#include <vector>

namespace rdfl {

struct MatrixMarket {
  int rows = 0;
  int cols = 0;
  std::vector<Eigen::Triplet<double>> entries;  // 0-based; array files give their non-zeros
  Eigen::MatrixXd ToDense() const;              // duplicates summed
};

MatrixMarket ReadMatrixMarket(const std::string& path);
// The same from a stream; `name` is used in messages.
MatrixMarket ParseMatrixMarket(std::istream& in, const std::string& name);

}  // namespace rdfl
