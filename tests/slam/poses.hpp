#pragma once
// Cameras and poses of the slam tests, in the camera module's types.
#include "horopter/slam/camera.hpp"
#include "horopter/slam/rotation.hpp"

namespace slamtest {

/// 640x480, f = 500 px, principal point (320, 240), no distortion.
inline horopter::camera::PinholeCamerad vga() { return {640, 480, {500, 500, 320, 240}}; }

/// a_T_b from R (a rotation) and t: x_a = R x_b + t.
inline horopter::cga::Motord pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  return horopter::camera::motor_from_rotation<double>(R, t);
}

/// a_T_b from a unit quaternion q = (w,x,y,z) and t: the core's Motor(rotor, t).
inline horopter::cga::Motord pose_q(const Eigen::Vector4d& q, const Eigen::Vector3d& t) {
  return horopter::cga::Motord(horopter::slam::rotor_of(q), horopter::cga::to_vec3(t));
}

}  // namespace slamtest
