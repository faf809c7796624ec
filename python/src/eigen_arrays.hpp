#pragma once
/// @file
/// NumPy arrays to and from Eigen's matrices, on the array policy of
/// arrays.hpp (float64 C-contiguous, a wrong shape is InvalidArgument).

#include <Eigen/Core>

#include "arrays.hpp"

namespace horopter::python {

/// `obj` as an R×C Eigen matrix (shape (R,) when C == 1, else (R, C)).
/// @throws horopter::InvalidArgument naming `func` and `arg` on a wrong shape or dtype.
template <int R, int C>
Eigen::Matrix<double, R, C> eigen_of(py::handle obj, const char* func, const char* arg) {
  const Array a = C == 1 ? exact(obj, func, arg, R) : exact(obj, func, arg, R, C);
  Eigen::Matrix<double, R, C> m;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = a.data()[i * C + j];
  return m;
}

/// A (rows, cols) float64 copy of any Eigen matrix expression, fixed or dynamic size.
template <class M>
Array eigen_array(const M& m) {
  Array r({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r.mutable_data()[i * m.cols() + j] = m(i, j);
  return r;
}

/// A (n,) float64 copy of a column vector expression, fixed or dynamic size.
template <class V>
Array vector_array(const V& v) {
  static_assert(V::ColsAtCompileTime == 1, "vector_array: a column vector");
  Array r(static_cast<py::ssize_t>(v.rows()));
  for (Eigen::Index i = 0; i < v.rows(); ++i) r.mutable_data()[i] = v(i);
  return r;
}

}  // namespace horopter::python
