#pragma once
/// @file
/// Conversions between the shared vocabulary (PinholeCamera, cga::Motor,
/// Rig) and OpenCV and Eigen, in one place. The OpenCV ones are compiled in
/// src/camera/convert.cpp (double only: OpenCV's calibration works in double).
///
/// Eigen, for poses: include/horopter/cga/eigen.hpp already converts
///   cga::to_isometry(Motor) → Eigen::Isometry3,  cga::motor(Isometry3),
///   cga::motor(Quaternion, Vector3),  cga::to_eigen(Rotor) → Quaternion,
///   cga::to_eigen(Vec3 / Mat3) and cga::to_vec3(Vector3);
/// this header adds only the checked forms from rotation matrices (an
/// Isometry3's linear() or a Matrix3 need not be a rotation).
///
/// OpenCV: K (cv::Mat or cv::Matx33d, 3×3), D (k1 k2 p1 p2 k3; 4, 5, 8, 12 or
/// 14 coefficients on input, the ones beyond k3 must be 0), R (3×3 or a
/// Rodrigues 3-vector), t / T (3 elements), any floating depth on input,
/// CV_64F on output. A pose (R, t) of OpenCV maps b- to a-coordinates,
/// x_a = R x_b + t: it is a_T_b (cv::stereoCalibrate's R, T are right_T_left;
/// cv::solvePnP's rvec, tvec are camera_T_object).
///
/// A camera with skew γ ≠ 0 has no OpenCV form (OpenCV's model has none):
/// converting it throws InvalidArgument. Every bad input throws
/// InvalidArgument naming the function and the matrix.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "horopter/camera/head_frame.hpp"
#include "horopter/camera/pinhole.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"

namespace horopter::camera {

// --- Eigen (poses) -----------------------------------------------------------

/// x ↦ R x + t as a Motor; throws InvalidArgument unless R is a rotation
/// (|R Rᵀ − I| ≤ RigidTolerance::unit, det R > 0) and both are finite.
template <class T>
[[nodiscard]] cga::Motor<T> motor_from_rotation(const Eigen::Matrix<T, 3, 3>& R, const Eigen::Matrix<T, 3, 1>& t) {
  return detail::checked_motor(R, t, "camera::motor_from_rotation");
}
/// The same from an Eigen isometry (its linear() checked to be a rotation).
template <class T>
[[nodiscard]] cga::Motor<T> motor_from_isometry(const Eigen::Transform<T, 3, Eigen::Isometry>& iso) {
  return motor_from_rotation<T>(iso.linear(), iso.translation());
}
/// The rotation matrix of a motor as Eigen (its translation: cga::to_eigen(m.translation())).
template <class T>
[[nodiscard]] Eigen::Matrix<T, 3, 3> rotation_matrix(const cga::Motor<T>& m) {
  return cga::to_eigen(m.rotation_matrix());
}

// --- OpenCV: intrinsics --------------------------------------------------------

/// K = [fx 0 cx; 0 fy cy; 0 0 1]; throws InvalidArgument when γ ≠ 0.
[[nodiscard]] cv::Matx33d camera_matrix(const PinholeCamerad& camera);
/// D = (k1, k2, p1, p2, k3).
[[nodiscard]] cv::Vec<double, 5> distortion_coefficients(const PinholeCamerad& camera);
/// K (3×3 CV_64F) and D (1×5 CV_64F) as cv::stereoCalibrate writes them; throws when γ ≠ 0.
void to_opencv(const PinholeCamerad& camera, cv::Mat& K, cv::Mat& D);

/// A camera from OpenCV's K, D and the image size. K must be upper
/// triangular with K(2,2) = 1 (a non-zero K(0,1) is read as γ); D may be
/// empty (no distortion) or hold 4, 5, 8, 12 or 14 coefficients of which
/// only k1 k2 p1 p2 k3 may be non-zero. Throws InvalidArgument otherwise, or
/// when the camera is not valid (PinholeCamera's checks).
[[nodiscard]] PinholeCamerad camera_from_opencv(const cv::Mat& K, const cv::Mat& D, cv::Size size);
[[nodiscard]] PinholeCamerad camera_from_opencv(const cv::Matx33d& K, const cv::Vec<double, 5>& D, cv::Size size);

// --- OpenCV: poses ---------------------------------------------------------------

/// The pose (R, t) of OpenCV, x_a = R x_b + t, as the Motor a_T_b. R: 3×3
/// rotation matrix (checked as in motor_from_rotation) or a 3-element
/// Rodrigues vector; t: 3 elements.
[[nodiscard]] cga::Motord motor_from_opencv(const cv::Mat& R, const cv::Mat& t);
[[nodiscard]] cga::Motord motor_from_opencv(const cv::Matx33d& R, const cv::Vec3d& t);

/// A pose as OpenCV's (R, t), x_a = R x_b + t.
struct OpenCvPose {
  cv::Matx33d R;
  cv::Vec3d t;
};
[[nodiscard]] OpenCvPose to_opencv(const cga::Motord& a_T_b);
/// The same as cv::Mat: R 3×3, t 3×1, CV_64F.
void to_opencv(const cga::Motord& a_T_b, cv::Mat& R, cv::Mat& t);

// --- OpenCV: stereo calibration ---------------------------------------------------

/// The head frame from cv::stereoCalibrate's R, T as cv::Mat (see motor_from_opencv).
[[nodiscard]] HeadFramed head_frame_from_opencv(const cv::Mat& R, const cv::Mat& T);
/// The primary pair of a rig from cv::stereoCalibrate's K1 D1 K2 D2 R T and
/// the image sizes (size2 defaults to size1).
[[nodiscard]] Rigd rig_from_opencv(const cv::Mat& K1, const cv::Mat& D1, const cv::Mat& K2, const cv::Mat& D2,
                                   const cv::Mat& R, const cv::Mat& T, cv::Size size1, cv::Size size2 = {});

}  // namespace horopter::camera
