#pragma once
/// @file
/// Stereo triangulation (Sec. 4.3) with the 3x3 covariance of the point from
/// isotropic pixel noise, propagated through the Jacobian (first order):
/// Sigma_X = J Sigma_px J^T. The EKF initialises features with it.

#include <optional>

#include <Eigen/Core>

namespace horopter::stereo {

/// A triangulated point in the frame of the first camera matrix (for the
/// rectified P1/Q of cv::stereoRectify: the rectified left camera frame).
struct TriangulatedPoint {
  Eigen::Vector3d X;    ///< position
  Eigen::Matrix3d cov;  ///< covariance of X from the pixel noise
};

/// Linear triangulation (DLT, inhomogeneous least squares): with
/// A = [u1 p1_3 - p1_1; v1 p1_3 - p1_2; u2 p2_3 - p2_1; v2 p2_3 - p2_2]
/// (p_k the rows of P) split as A = [A3 | a], X = argmin |A3 X + a|.
/// Each of u1 v1 u2 v2 has independent noise of std sigma_px.
/// J_X_x (optional) receives dX/d(u1, v1, u2, v2).
/// Empty optional when the normal matrix is singular (parallel rays).
[[nodiscard]] std::optional<TriangulatedPoint> triangulate_dlt(
    const Eigen::Matrix<double, 3, 4>& P1, const Eigen::Matrix<double, 3, 4>& P2,
    const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, double sigma_px,
    Eigen::Matrix<double, 3, 4>* J_X_x = nullptr);

/// Triangulation from a rectified disparity with the Q matrix of
/// cv::stereoRectify: (X Y Z W)^T = Q (x y d 1)^T, point = (X Y Z)/W, where
/// d = x_left - x_right. The noise is on x_left, y_left and x_right (each
/// std sigma_px), so d carries the noise of both x coordinates.
/// J_X_x (optional) receives dX/d(x_left, y_left, x_right).
/// Empty optional when W is (numerically) zero, e.g. zero disparity.
[[nodiscard]] std::optional<TriangulatedPoint> triangulate_disparity(
    const Eigen::Matrix4d& Q, double x_left, double y_left, double disparity, double sigma_px,
    Eigen::Matrix3d* J_X_x = nullptr);

}  // namespace horopter::stereo
