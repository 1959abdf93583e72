#include "arrays.h"

#include <string>

#include "core/error.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

std::string DtypeName(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

void CheckFloat64(const py::array& a, const std::string& name) {
  if (!py::array_t<double>::check_(a))  // float64 in native byte order (PyArray_EquivTypes)
    throw InputError(Cat(name, ": expected float64 values (got dtype ", DtypeName(a),
                         "); convert with numpy.asarray(x, dtype=numpy.float64)"));
}

bool IsSparse(py::handle value) {
  return py::hasattr(value, "tocoo") && py::hasattr(value, "nnz") && py::hasattr(value, "shape");
}

// A list/tuple of real numbers (int or float: not bool, str or complex) becomes a float64
// array; anything else that is not an ndarray is refused. NumPy itself would cast '2' and
// True to 2.0 and 1.0: the dtype NumPy infers without a cast says which it was.
py::array AsArray(py::handle value, const std::string& name) {
  if (py::isinstance<py::array>(value)) return py::reinterpret_borrow<py::array>(value);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    const auto expected = [&] {
      return InputError(Cat(name,
                            ": expected real numbers (a list or tuple of ints or floats, or a float64 "
                            "array)"));
    };
    py::array inferred;
    try {
      inferred = py::module_::import("numpy").attr("asarray")(value);
    } catch (const py::error_already_set&) {
      throw expected();
    }
    const char kind = inferred.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
      const std::string what = kind == 'b'   ? "booleans"
                               : kind == 'U' ? "strings"
                               : kind == 'c' ? "complex numbers"
                                             : Cat("dtype ", DtypeName(inferred));
      throw InputError(Cat(name, ": expected real numbers (got ", what,
                           "; a list or tuple of ints or floats, or a float64 array)"));
    }
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(inferred);
  }
  throw InputError(Cat(name, ": expected a float64 numpy array or a list of numbers (got ",
                       py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>(), ")"));
}

MatrixMarket FromDense(const py::array& a, const std::string& name) {
  CheckFloat64(a, name);
  if (a.ndim() != 2) throw InputError(Cat(name, ": expected a 2-D array (got ", a.ndim(), "-D)"));
  const bool c = a.flags() & py::array::c_style, f = a.flags() & py::array::f_style;
  if (!c && !f)
    throw InputError(
        Cat(name, ": the array is not contiguous (a strided view?); pass numpy.ascontiguousarray(x)"));
  if (a.shape(0) > (1 << 30) || a.shape(1) > (1 << 30))
    throw InputError(Cat(name, ": too large (", a.shape(0), " x ", a.shape(1), ")"));
  MatrixMarket mm;
  mm.rows = static_cast<int>(a.shape(0));
  mm.cols = static_cast<int>(a.shape(1));
  const double* data = static_cast<const double*>(a.data());
  for (int i = 0; i < mm.rows; ++i)
    for (int j = 0; j < mm.cols; ++j) {
      const double v = c ? data[static_cast<std::size_t>(i) * mm.cols + j]
                         : data[static_cast<std::size_t>(j) * mm.rows + i];
      if (v != 0.0) mm.entries.emplace_back(i, j, v);  // NaN != 0: kept, and refused by validation
    }
  return mm;
}

MatrixMarket FromSparse(py::handle value, const std::string& name) {
  const py::object coo = value.attr("tocoo")();
  const py::tuple shape = coo.attr("shape");
  const py::array data = coo.attr("data"), row = coo.attr("row"), col = coo.attr("col");
  CheckFloat64(data, name);
  MatrixMarket mm;
  mm.rows = shape[0].cast<int>();
  mm.cols = shape[1].cast<int>();
  const auto r = py::array_t<long long, py::array::c_style | py::array::forcecast>(row);
  const auto c = py::array_t<long long, py::array::c_style | py::array::forcecast>(col);
  const auto d = py::array_t<double, py::array::c_style>(data);
  if (r.size() != d.size() || c.size() != d.size())
    throw InputError(Cat(name, ": inconsistent sparse matrix"));
  for (py::ssize_t e = 0; e < d.size(); ++e) {
    const long long i = r.data()[e], j = c.data()[e];
    if (i < 0 || i >= mm.rows || j < 0 || j >= mm.cols)
      throw InputError(
          Cat(name, ": entry (", i, ", ", j, ") outside the ", mm.rows, " x ", mm.cols, " matrix"));
    mm.entries.emplace_back(static_cast<int>(i), static_cast<int>(j), d.data()[e]);
  }
  return mm;
}

}  // namespace

Eigen::VectorXd VectorArg(py::handle value, const std::string& name, Eigen::Index expected_size) {
  const py::array a = AsArray(value, name);
  CheckFloat64(a, name);
  if (a.ndim() != 1) throw InputError(Cat(name, ": expected a 1-D array (got ", a.ndim(), "-D)"));
  if (expected_size >= 0 && a.shape(0) != expected_size)
    throw InputError(Cat(name, ": expected ", expected_size, " entries (got ", a.shape(0), ")"));
  // Copied either way: a strided view (x[::2]) is read through its stride.
  const py::array_t<double> typed = py::reinterpret_borrow<py::array_t<double>>(a);
  const auto view = typed.unchecked<1>();
  Eigen::VectorXd out(a.shape(0));
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = view(i);
  return out;
}

MatrixMarket MatrixArg(py::handle value, const std::string& name) {
  if (IsSparse(value)) return FromSparse(value, name);
  return FromDense(AsArray(value, name), name);
}

MatrixMarket ColumnArg(py::handle value, const std::string& name) {
  const Eigen::VectorXd v = VectorArg(value, name);
  MatrixMarket mm;
  mm.rows = static_cast<int>(v.size());
  mm.cols = 1;
  for (int i = 0; i < mm.rows; ++i)
    if (v[i] != 0.0) mm.entries.emplace_back(i, 0, v[i]);
  return mm;
}

}  // namespace rdfl::python
