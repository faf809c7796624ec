#pragma once
/// @file
/// The slam module's cameras and poses are the camera module's: the camera
/// model is camera::PinholeCamerad (projection, distortion, Jacobians), the
/// stereo head a camera::Rigd (its primary pair is the left and right camera
/// of the filter; docs/frames.md's head frame) and every pose a cga::Motord
/// a_T_b. This header adds the few Eigen views of them the filter needs.

#include "horopter/camera/convert.hpp"
#include "horopter/camera/pinhole.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/slam/rotation.hpp"

#include <cmath>

namespace horopter::slam {

using Vec2 = Eigen::Vector2d;
using Mat23 = Eigen::Matrix<double, 2, 3>;

/// R of a_T_b (x_a = R x_b + t) as an Eigen matrix: the camera module's conversion.
[[nodiscard]] inline Mat3 rotation_of(const cga::Motord& a_T_b) { return camera::rotation_matrix(a_T_b); }
/// t of a_T_b as an Eigen vector.
[[nodiscard]] inline Vec3 translation_of(const cga::Motord& a_T_b) { return cga::to_eigen(a_T_b.translation()); }
/// x_a = a_T_b x_b.
[[nodiscard]] inline Vec3 apply(const cga::Motord& a_T_b, const Vec3& x_b) {
  return cga::to_eigen(a_T_b.transform(cga::to_vec3(x_b)));
}

/// True when every coefficient of the motor is finite (the core's check).
[[nodiscard]] inline bool is_finite(const cga::Motord& m) { return cga::is_finite(m); }

/// The primary pair of a rig as the measurement model uses it: the two camera
/// models and head_T_camera as (R, t), converted once per rig rather than per
/// feature. Index 0 is the left camera, 1 the right.
struct StereoView {
  camera::PinholeCamerad camera[2];
  Mat3 R[2];  ///< head_R_camera
  Vec3 t[2];  ///< camera centre in the head frame
  // NOLINTNEXTLINE(google-explicit-constructor): a rig is a view of its primary pair
  StereoView(const camera::Rigd& rig)
      : camera{rig.left().model, rig.right().model},
        R{rotation_of(rig.left().head_T_camera), rotation_of(rig.right().head_T_camera)},
        t{translation_of(rig.left().head_T_camera), translation_of(rig.right().head_T_camera)} {}
};

}  // namespace horopter::slam
