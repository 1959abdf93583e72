// libFuzzer harness: the strict Matrix Market reader (domains/file/matrix_market.h) that
// the file domain and `rdfl export` round trips rely on. Bad input must throw
// InputError; an accepted file must give in-range entries and a dense form of the
// stated shape. Anything else is a finding.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "core/error.h"
#include "domains/file/matrix_market.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  rdfl::MatrixMarket m;
  try {
    m = rdfl::ParseMatrixMarket(in, "fuzz.mtx");
  } catch (const rdfl::InputError& e) {
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  }
  if (m.rows < 1 || m.cols < 1) {
    std::fprintf(stderr, "fuzz_matrix_market: accepted a %d x %d matrix\n", m.rows, m.cols);
    std::abort();
  }
  for (const auto& t : m.entries)
    if (t.row() < 0 || t.row() >= m.rows || t.col() < 0 || t.col() >= m.cols || !std::isfinite(t.value())) {
      std::fprintf(stderr, "fuzz_matrix_market: accepted entry (%ld, %ld, %g) in a %d x %d matrix\n",
                   static_cast<long>(t.row()), static_cast<long>(t.col()), t.value(), m.rows, m.cols);
      std::abort();
    }
  // The dense form is what the file domain uses for small arrays; keep it bounded here.
  if (static_cast<double>(m.rows) * m.cols <= 1e6) {
    const Eigen::MatrixXd dense = m.ToDense();
    if (dense.rows() != m.rows || dense.cols() != m.cols) std::abort();
  }
  return 0;
}
