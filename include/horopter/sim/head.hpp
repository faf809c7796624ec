#pragma once
/// @file
/// Kinematics of the simulated binocular head: base (body) -> pan -> tilt ->
/// head frame H -> per-eye vergence -> cameras rigidly mounted on each eye,
/// and the cameras at given joint angles as the shared camera::Rig.
///
/// Frames (docs/frames.md, docs/sim.md):
///  - world W: z up, floor at z = 0 (scene files are written in it).
///  - base B: the body carrying the neck, OpenCV-like axes (x right, y down,
///    z forward); at yaw = pitch = roll = 0 it looks along world +x.
///    world_R_base = Rz_W(yaw) * R0 * Rx(pitch) * Rz(roll), R0 = [x_B y_B z_B]
///    = [-e_y, -e_z, e_x] of the world.
///  - head H = base_T_head(pan, tilt): base_R_head = Ry(pan) * Rx(tilt), origin
///    = R * neck_offset (the egocentre relative to the pan/tilt axes, default 0).
///    pan > 0 turns right (Ry about y down), tilt > 0 looks up (Rx about x).
///    H is the head frame of camera::HeadFrame (docs/frames.md): origin the egocentre,
///    x from LC to RC, y down, z forward; with vergence about each eye's own y axis,
///    z is independent of the vergence angles, so H is the frame after pan and tilt.
///  - eyes: LC = (-B/2, 0, 0), RC = (+B/2, 0, 0) in H; head_R_lefteye =
///    Ry(+vergence_left), head_R_righteye = Ry(-vergence_right): vergence > 0
///    turns each eye inward (toward the nose); symmetric vergence v fixates the
///    point at distance (B/2)/tan(v) on the z axis.
///  - camera c on eye e: head_T_cam = head_T_eye * eye_T_cam (rigid mount; the
///    identity for the primary camera; offsets for wide/narrow pairs).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/camera/rig.hpp"
#include "horopter/sim/camera.hpp"

namespace horopter::sim {

/// What the head's encoders report (radians).
struct JointAngles {
  double pan = 0;
  double tilt = 0;
  double vergence_left = 0;
  double vergence_right = 0;
};

using camera::Eye;

struct HeadGeometry {
  double baseline = 0.12;                               ///< B = |RC - LC| in metres
  Eigen::Vector3d neck_offset = Eigen::Vector3d::Zero();  ///< egocentre relative to the pan/tilt axes, in H
};

/// One camera rigidly mounted on an eye.
struct EyeCamera {
  std::string name;  ///< output folder name ("left", "right", "left_wide", ...)
  Eye eye = Eye::Left;
  PinholeCamera camera = default_camera();
  Eigen::Isometry3d eye_T_cam = Eigen::Isometry3d::Identity();
};

/// Rotation about the x, y, z axis by angle a (right-handed).
[[nodiscard]] Eigen::Matrix3d rot_x(double a);
[[nodiscard]] Eigen::Matrix3d rot_y(double a);
[[nodiscard]] Eigen::Matrix3d rot_z(double a);

/// world_T_base from a position (world) and yaw, pitch, roll (radians), see the file comment.
[[nodiscard]] Eigen::Isometry3d world_T_base(const Eigen::Vector3d& position, double yaw, double pitch,
                                             double roll);
[[nodiscard]] Eigen::Isometry3d base_T_head(const HeadGeometry& g, const JointAngles& q);
[[nodiscard]] Eigen::Isometry3d head_T_eye(const HeadGeometry& g, Eye e, const JointAngles& q);
[[nodiscard]] Eigen::Isometry3d head_T_camera(const HeadGeometry& g, const EyeCamera& c, const JointAngles& q);

/// The cameras at joint angles q as the shared rig: index i is cameras[i]
/// (name, eye, model) at head_T_camera(g, cameras[i], q), in the kinematic head
/// frame H; the primary pair is `left`, `right` (default: the first camera of
/// each eye). Throws InvalidArgument when the cameras do not make a rig
/// (camera::Rig's checks).
[[nodiscard]] camera::Rigd head_rig(const HeadGeometry& g, const std::vector<EyeCamera>& cameras, const JointAngles& q,
                                    std::optional<std::size_t> left = std::nullopt,
                                    std::optional<std::size_t> right = std::nullopt);

/// Symmetric vergence angle that fixates a point at distance d on the head's z axis.
[[nodiscard]] double vergence_for_distance(const HeadGeometry& g, double distance);

}  // namespace horopter::sim
