#pragma once
/// @file
/// Pinhole camera with OpenCV's distortion model (k1 k2 p1 p2 k3) and the
/// analytic Jacobian of the projection (the measurement model of Sec. 4.1).

#include "horopter/slam/rotation.hpp"

#include <optional>

namespace horopter::slam {

using Vec2 = Eigen::Vector2d;
using Mat23 = Eigen::Matrix<double, 2, 3>;

/// Intrinsics of one camera in OpenCV's convention (x right, y down, z forward).
struct CameraModel {
  double fx = 500, fy = 500, cx = 320, cy = 240;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  int width = 640, height = 480;

  /// Pixel of the camera-frame point X (any positive multiple of X gives the same
  /// pixel) and, optionally, d(u,v)/dX (2x3). X.z() must be > 0.
  [[nodiscard]] Vec2 project(const Vec3& X, Mat23* J_out_X = nullptr) const {
    const double iz = 1.0 / X.z();
    const double x = X.x() * iz, y = X.y() * iz;
    const double r2 = x * x + y * y;
    const double rad = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * rad + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * rad + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    if (J_out_X) {
      const double drad_dr2 = k1 + r2 * (2 * k2 + 3 * r2 * k3);
      // d(xd, yd)/d(x, y)
      const double dxd_dx = rad + x * drad_dr2 * 2 * x + 2 * p1 * y + p2 * 6 * x;
      const double dxd_dy = x * drad_dr2 * 2 * y + 2 * p1 * x + p2 * 2 * y;
      const double dyd_dx = y * drad_dr2 * 2 * x + p1 * 2 * x + 2 * p2 * y;
      const double dyd_dy = rad + y * drad_dr2 * 2 * y + p1 * 6 * y + 2 * p2 * x;
      Eigen::Matrix2d A;
      A << fx * dxd_dx, fx * dxd_dy, fy * dyd_dx, fy * dyd_dy;
      Mat23 B;  // d(x, y)/dX
      B << iz, 0, -x * iz, 0, iz, -y * iz;
      *J_out_X = A * B;
    }
    return {fx * xd + cx, fy * yd + cy};
  }

  /// True when the pixel lies inside the image with the given border.
  [[nodiscard]] bool in_image(const Vec2& uv, double border = 0.0) const {
    return uv.x() >= border && uv.y() >= border && uv.x() <= width - 1 - border && uv.y() <= height - 1 - border;
  }
};

/// Rigid transform as rotation + translation (a_T_b maps b coordinates to a).
struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  [[nodiscard]] Vec3 apply(const Vec3& x) const { return R * x + t; }
  [[nodiscard]] Pose inverse() const {
    Pose p;
    p.R = R.transpose();
    p.t = -(p.R * t);
    return p;
  }
  [[nodiscard]] Pose operator*(const Pose& o) const {
    Pose p;
    p.R = R * o.R;
    p.t = R * o.t + t;
    return p;
  }
};

/// The stereo head: two cameras and their poses in the head frame.
/// For a fixed rig build it with from_calibration(); when the eyes verge, set
/// head_T_left / head_T_right per frame from the joint angles.
struct StereoRig {
  CameraModel left, right;
  Pose head_T_left, head_T_right;

  /// Rig from cv::stereoCalibrate's R, T (X_r = R X_l + T). The head frame is
  /// the one of docs/frames.md: origin at the midpoint of the optical centres, x from
  /// the left toward the right centre, z the part of the summed optical axes
  /// orthogonal to x, y = z x x.
  static StereoRig from_calibration(const CameraModel& left, const CameraModel& right, const Mat3& R_rl,
                                    const Vec3& T_rl) {
    const Vec3 c_r = -(R_rl.transpose() * T_rl);  // right centre in the left frame
    const Vec3 x = c_r.normalized();
    const Vec3 zsum = Vec3::UnitZ() + R_rl.transpose() * Vec3::UnitZ();
    const Vec3 z = (zsum - zsum.dot(x) * x).normalized();
    const Vec3 y = z.cross(x);
    Pose left_T_head;
    left_T_head.R.col(0) = x;
    left_T_head.R.col(1) = y;
    left_T_head.R.col(2) = z;
    left_T_head.t = 0.5 * c_r;
    StereoRig rig;
    rig.left = left;
    rig.right = right;
    rig.head_T_left = left_T_head.inverse();
    Pose right_T_left;
    right_T_left.R = R_rl;
    right_T_left.t = T_rl;
    rig.head_T_right = rig.head_T_left * right_T_left.inverse();
    return rig;
  }
};

}  // namespace horopter::slam
