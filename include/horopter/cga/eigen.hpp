#pragma once
/// @file
/// Optional conversions between the algebra core and Eigen (include only
/// where Eigen is available; horopter::cga itself does not need it).
///
///   to_eigen(Vec3) / to_vec3(Eigen::Vector3)      vectors
///   to_eigen(Rotor) -> Eigen::Quaternion           rotor(Quaternion)
///   to_isometry(Motor) -> Eigen::Transform<T,3,Isometry>
///   motor(Isometry3 / Quaternion + Vector3)
///   to_eigen(Mat<T,R,C>) -> Eigen::Matrix<T,R,C>   Jacobians

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/cga/motor.hpp"
#include "horopter/cga/rotor.hpp"
#include "horopter/cga/vec3.hpp"

namespace horopter::cga {

template <class T>
Eigen::Matrix<T, 3, 1> to_eigen(const Vec3<T>& v) { return {v.x, v.y, v.z}; }
template <class Derived>
Vec3<typename Derived::Scalar> to_vec3(const Eigen::MatrixBase<Derived>& v) {
  return {v(0), v(1), v(2)};
}

template <class T, int R, int C>
Eigen::Matrix<T, R, C> to_eigen(const Mat<T, R, C>& m) {
  return Eigen::Map<const Eigen::Matrix<T, R, C, (C == 1 ? Eigen::ColMajor : Eigen::RowMajor)>>(m.data());
}
template <class T, int R, int C>
Mat<T, R, C> from_eigen(const Eigen::Matrix<T, R, C>& e) {
  Mat<T, R, C> m;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = e(i, j);
  return m;
}

template <class T>
Eigen::Quaternion<T> to_eigen(const Rotor<T>& r) {
  const auto q = r.quaternion();
  return Eigen::Quaternion<T>(q[0], q[1], q[2], q[3]);
}
template <class T>
Rotor<T> rotor(const Eigen::Quaternion<T>& q) { return Rotor<T>::from_quaternion(q.w(), q.x(), q.y(), q.z()); }

template <class T>
Motor<T> motor(const Eigen::Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& t) {
  return Motor<T>(rotor(q.normalized()), to_vec3(t));
}
template <class T>
Motor<T> motor(const Eigen::Transform<T, 3, Eigen::Isometry>& iso) {
  return motor(Eigen::Quaternion<T>(iso.linear()), Eigen::Matrix<T, 3, 1>(iso.translation()));
}
template <class T>
Eigen::Transform<T, 3, Eigen::Isometry> to_isometry(const Motor<T>& m) {
  Eigen::Transform<T, 3, Eigen::Isometry> iso = Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
  iso.linear() = to_eigen(m.rotor()).toRotationMatrix();
  iso.translation() = to_eigen(m.translation());
  return iso;
}

}  // namespace horopter::cga
