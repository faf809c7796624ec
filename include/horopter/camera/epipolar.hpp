#pragma once
/// @file
/// Essential and fundamental matrices of two cameras (cv::stereoCalibrate's
/// convention): with right_T_left = (R, t), i.e. X_r = R X_l + t,
///
///   E = [t]× R,              x_rᵀ E x_l = 0 for undistorted normalised points (x, y, 1),
///   F = A_r⁻ᵀ E A_l⁻¹,       m_rᵀ F m_l = 0 for undistorted pixels (u, v, 1)
///
/// (A the intrinsic matrix of Eq. 1, skew included). F is not normalised
/// (OpenCV writes it scaled to F(2,2) = 1; scale it where a file wants that).
/// Distorted pixels must be undistorted first (PinholeCamera::undistort_pixel).

#include <Eigen/Core>
#include <Eigen/LU>

#include "horopter/camera/pinhole.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"

namespace horopter::camera {

template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 3> essential_matrix(const cga::Motor<T>& right_T_left) {
  const Eigen::Matrix<T, 3, 1> t = cga::to_eigen(right_T_left.translation());
  Eigen::Matrix<T, 3, 3> tx;
  tx << T(0), -t.z(), t.y(), t.z(), T(0), -t.x(), -t.y(), t.x(), T(0);
  return tx * cga::to_eigen(right_T_left.rotation_matrix());
}

template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 3> fundamental_matrix(const PinholeCamera<T>& left, const PinholeCamera<T>& right,
                                                        const cga::Motor<T>& right_T_left) {
  return right.K().inverse().transpose() * essential_matrix(right_T_left) * left.K().inverse();
}

}  // namespace horopter::camera
