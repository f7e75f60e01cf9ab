// numpy ↔ C++ at the module's boundary: inputs are viewed in place when they are float64 and
// C-contiguous (else converted once), shapes are checked with a ValueError naming the
// argument, and results are written into new arrays that Python owns.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // in every file: type casters must agree across translation units

#include <Eigen/Geometry>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace hriprox::python {

namespace py = pybind11;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The shape of an array as "(3, 7)".
std::string shapeText(const py::array& a);

// `object` as a C-contiguous float64 array: the same memory when it already is one, else a
// converted copy. Refuses (ValueError naming `name`) anything that is not real numbers:
// complex, bool, strings, objects.
Doubles realArray(py::handle object, const char* name);

// A float64 array of shape (rows, cols) for cols fixed; a 1-D array of cols values counts as
// one row (single = true). ValueError naming `name` and the expected shape otherwise.
struct Rows {
  Doubles array;
  std::size_t rows = 0;
  bool single = false;
  const double* data() const { return array.data(); }
  std::span<const double> all() const { return {array.data(), static_cast<std::size_t>(array.size())}; }
  std::span<const double> row(std::size_t i, std::size_t cols) const { return {array.data() + i * cols, cols}; }
};
Rows rowsOf(py::handle object, const char* name, std::size_t cols, const char* cols_text);

// A 1-D float64 array of exactly n values; a scalar is repeated n times when allow_scalar.
Doubles vectorOf(py::handle object, const char* name, std::size_t n, bool allow_scalar = false);

// Exactly three coordinates.
Eigen::Vector3d point(py::handle object, const char* name);

// A rigid placement: None (identity) or a 4×4 homogeneous matrix whose last row is 0 0 0 1
// and whose rotation block is orthonormal (to 1e-9).
Eigen::Isometry3d isometry(py::handle object, const char* name);
py::array_t<double> matrixOf(const Eigen::Isometry3d& pose);  // 4×4

// A new C-contiguous array of the given shape (uninitialised; the caller fills it).
template <class T>
py::array_t<T> newArray(std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape);
}
// The leading shape of a batch result: (n) for a batch, () for a single row.
inline std::vector<py::ssize_t> lead(std::size_t n, bool single, std::initializer_list<py::ssize_t> rest = {}) {
  std::vector<py::ssize_t> s;
  if (!single) s.push_back(static_cast<py::ssize_t>(n));
  s.insert(s.end(), rest.begin(), rest.end());
  return s;
}

}  // namespace hriprox::python
