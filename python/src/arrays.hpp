#pragma once
/// @file
/// The array policy and the error types of the Python package
/// (docs/python.md, "Arrays" and "Errors").
///
/// float64 C-contiguous is the native form: such an array is read in place.
/// Other real dtypes (float32, float16, longdouble, integers) and
/// non-contiguous arrays (slices, transposes) are converted to a float64
/// C-contiguous copy; lists and tuples go through numpy.asarray. A wrong
/// shape, or an object, complex, bool or string array, is
/// horopter.InvalidArgument (a ValueError) naming the function, the argument
/// and the expected shape.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <string>

#include "horopter/cga/vec3.hpp"

namespace horopter::python {

namespace py = pybind11;

/// Runs f() with the GIL released and returns its result: the long calls
/// (file I/O, matching, rendering, filtering) let other Python threads run.
/// f must not touch Python objects.
template <class F>
auto without_gil(F&& f) {
  py::gil_scoped_release nogil;
  return f();
}

/// A float64 C-contiguous NumPy array.
using Array = py::array_t<double, py::array::c_style>;

/// `obj` as a float64 C-contiguous array of shape (N, cols) (N >= 0).
/// @throws horopter::InvalidArgument "func: argument 'arg' must be ... of shape (N, cols)".
Array rows(py::handle obj, const char* func, const char* arg, py::ssize_t cols);

/// `obj` as a float64 C-contiguous array of exactly shape (d0) or (d0, d1).
Array exact(py::handle obj, const char* func, const char* arg, py::ssize_t d0, py::ssize_t d1 = -1);

/// A Euclidean 3-vector from any array-like of shape (3,).
cga::Vec3d vec3(py::handle obj, const char* func, const char* arg);

/// A new, uninitialised float64 array of shape (n, cols).
Array new_rows(py::ssize_t n, py::ssize_t cols);

/// NumPy copies of the core's small types.
Array to_array(const cga::Vec3d& v);
template <std::size_t N>
Array to_array(const std::array<double, N>& a) {
  Array r(static_cast<py::ssize_t>(N));
  for (std::size_t i = 0; i < N; ++i) r.mutable_data()[i] = a[i];
  return r;
}
template <int R, int C>
Array to_array(const cga::Mat<double, R, C>& m) {
  Array r({static_cast<py::ssize_t>(R), static_cast<py::ssize_t>(C)});
  for (int i = 0; i < R * C; ++i) r.mutable_data()[i] = m.a[static_cast<std::size_t>(i)];
  return r;
}

/// Creates horopter.Error, horopter.InvalidArgument (also a ValueError) and
/// horopter.IoError (also an OSError) in `m` and translates the C++
/// exceptions into them (message, value and file as attributes).
void register_errors(py::module_& m);

/// Shortest text of a double that reads back to the same value ("1.0",
/// "0.1", "float('nan')"), for __repr__.
std::string float_repr(double x);

}  // namespace horopter::python
