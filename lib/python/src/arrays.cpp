#include "arrays.hpp"

#include <cmath>
#include <sstream>

namespace hriprox::python {

std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << '(';
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
  if (a.ndim() == 1) s << ',';
  s << ')';
  return s.str();
}

Doubles realArray(py::handle object, const char* name) {
  if (object.is_none()) throw py::value_error(std::string(name) + ": expected an array of real numbers, got None");
  py::array any;
  try {
    any = py::array::ensure(object);
  } catch (const py::error_already_set&) {
  }
  if (!any) throw py::value_error(std::string(name) + ": expected an array of real numbers, got " +
                                  std::string(py::str(py::type::of(object))));
  const char kind = any.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + ": expected real numbers (float64), got dtype " +
                          std::string(py::str(any.dtype())));
  return Doubles::ensure(any);  // no copy for C-contiguous float64
}

Rows rowsOf(py::handle object, const char* name, std::size_t cols, const char* cols_text) {
  Rows r;
  r.array = realArray(object, name);
  const py::array& a = r.array;
  const auto c = static_cast<py::ssize_t>(cols);
  if (a.ndim() == 2 && a.shape(1) == c) {
    r.rows = static_cast<std::size_t>(a.shape(0));
  } else if (a.ndim() == 1 && a.shape(0) == c) {
    r.rows = 1;
    r.single = true;
  } else {
    throw py::value_error(std::string(name) + ": expected shape (N, " + cols_text + ") or (" + cols_text +
                          ",), got " + shapeText(a));
  }
  return r;
}

Doubles vectorOf(py::handle object, const char* name, std::size_t n, bool allow_scalar) {
  Doubles a = realArray(object, name);
  if (allow_scalar && a.ndim() == 0) {
    Doubles out(static_cast<py::ssize_t>(n));
    for (std::size_t i = 0; i < n; ++i) out.mutable_data()[i] = *a.data();
    return out;
  }
  if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(n))
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n) + ",)" +
                          (allow_scalar ? " or a scalar" : "") + ", got " + shapeText(a));
  return a;
}

Eigen::Vector3d point(py::handle object, const char* name) {
  const Doubles a = realArray(object, name);
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw py::value_error(std::string(name) + ": expected 3 coordinates (shape (3,)), got " + shapeText(a));
  return {a.data()[0], a.data()[1], a.data()[2]};
}

Eigen::Isometry3d isometry(py::handle object, const char* name) {
  if (object.is_none()) return Eigen::Isometry3d::Identity();
  const Doubles a = realArray(object, name);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw py::value_error(std::string(name) + ": expected a 4x4 homogeneous matrix, got shape " + shapeText(a));
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(i, j) = a.data()[i * 4 + j];
  if (!m.allFinite() || m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    throw py::value_error(std::string(name) + ": expected finite values and a last row 0 0 0 1");
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9) || r.determinant() < 0)
    throw py::value_error(std::string(name) + ": expected a rotation (orthonormal, determinant +1) in the upper-left 3x3");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = m.topRightCorner<3, 1>();
  return pose;
}

py::array_t<double> matrixOf(const Eigen::Isometry3d& pose) {
  py::array_t<double> out({4, 4});
  double* d = out.mutable_data();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) d[i * 4 + j] = pose.matrix()(i, j);
  return out;
}

}  // namespace hriprox::python
