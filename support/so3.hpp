#pragma once
// The algebra core's SO(3) exponential and logarithm on Eigen matrices, for
// the slam tests and benchmarks (the library calls the core directly).
#include <Eigen/Core>

#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"

namespace slamtest {

/// The rotation matrix of the rotation vector phi: cga::exp_rotor.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& phi) {
  return horopter::cga::to_eigen(horopter::cga::exp_rotor(horopter::cga::to_vec3(phi)).matrix());
}

/// The rotation vector (|phi| in [0, pi]) of a rotation matrix: cga::log of its rotor.
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& r) {
  return horopter::cga::to_eigen(
      horopter::cga::log(horopter::cga::Motord::from_matrix(horopter::cga::from_eigen(r), {}).rotor()));
}

/// The SO(3) Jacobians: cga::so3_left_jacobian, cga::so3_right_jacobian.
inline Eigen::Matrix3d so3_left_jacobian(const Eigen::Vector3d& phi) {
  return horopter::cga::to_eigen(horopter::cga::so3_left_jacobian(horopter::cga::to_vec3(phi)));
}
inline Eigen::Matrix3d so3_right_jacobian(const Eigen::Vector3d& phi) {
  return horopter::cga::to_eigen(horopter::cga::so3_right_jacobian(horopter::cga::to_vec3(phi)));
}

}  // namespace slamtest
