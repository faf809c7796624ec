#include "horopter/sim/head.hpp"

#include <cmath>

#include "horopter/camera/convert.hpp"

namespace horopter::sim {

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

Eigen::Isometry3d world_T_base(const Eigen::Vector3d& position, double yaw, double pitch, double roll) {
  Eigen::Matrix3d R0;
  R0.col(0) = -Eigen::Vector3d::UnitY();
  R0.col(1) = -Eigen::Vector3d::UnitZ();
  R0.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rot_z(yaw) * R0 * rot_x(pitch) * rot_z(roll);
  T.translation() = position;
  return T;
}

Eigen::Isometry3d base_T_head(const HeadGeometry& g, const JointAngles& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rot_y(q.pan) * rot_x(q.tilt);
  T.translation() = T.linear() * g.neck_offset;
  return T;
}

Eigen::Isometry3d head_T_eye(const HeadGeometry& g, Eye e, const JointAngles& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (e == Eye::Left) {
    T.linear() = rot_y(q.vergence_left);
    T.translation() = Eigen::Vector3d(-g.baseline / 2, 0, 0);
  } else {
    T.linear() = rot_y(-q.vergence_right);
    T.translation() = Eigen::Vector3d(g.baseline / 2, 0, 0);
  }
  return T;
}

Eigen::Isometry3d head_T_camera(const HeadGeometry& g, const EyeCamera& c, const JointAngles& q) {
  return head_T_eye(g, c.eye, q) * c.eye_T_cam;
}

camera::Rigd head_rig(const HeadGeometry& g, const std::vector<EyeCamera>& cameras, const JointAngles& q,
                      std::optional<std::size_t> left, std::optional<std::size_t> right) {
  std::vector<camera::RigCamera<double>> rc;
  rc.reserve(cameras.size());
  for (const EyeCamera& c : cameras)
    rc.push_back({c.name, c.eye, c.camera, camera::motor_from_isometry(head_T_camera(g, c, q))});
  return camera::Rigd(std::move(rc), left, right);
}

double vergence_for_distance(const HeadGeometry& g, double distance) {
  return std::atan2(g.baseline / 2, distance);
}

}  // namespace horopter::sim
