#pragma once
/// @file
/// Rigid motions of scene objects: world_T_object(t) for an object that is
/// fixed, keyframed (position + roll/pitch/yaw, linear or cubic like the
/// head's trajectory), or moved by a "teacher": a seeded random walk of
/// rotation about all axes and of translation inside a box, as a person
/// turning an object in front of the robot (docs/sim.md, "Moving objects").

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/sim/detail/interpolate.hpp"

namespace horopter::sim {

/// One keyframe of an object's pose: R = Rz(yaw) Ry(pitch) Rx(roll) (radians), position in metres (world).
struct PoseKey {
  double t = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw
};

/// The teacher's random walk. Knots every knot_interval seconds from t_start;
/// knot k adds a rotation increment Ω_k (rotation vector, each component
/// normal with standard deviation angular_step radians, about the object's
/// own axes) and moves a translation control point by a normal step of
/// standard deviation `step` metres per axis, reflected into the box
/// center ± half_extent. The pose between knots is a cumulative cubic
/// B-spline on SO(3) (R = R_i exp(B1 Ω_{i+1}) exp(B2 Ω_{i+2}) exp(B3 Ω_{i+3}))
/// and a uniform cubic B-spline of the control points (inside the box by
/// convexity): C2-smooth, exact at every t, the same for the same seed.
struct TeacherMotion {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extent{0.05, 0.05, 0.05};
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< initial orientation (roll, pitch, yaw; radians)
  double angular_step = 0.35;                     ///< radians per knot (per axis, standard deviation)
  double step = 0.03;                             ///< metres per knot (per axis, standard deviation)
  double knot_interval = 0.5;                     ///< seconds
  double t_start = 0;
  double duration = 60;  ///< seconds covered by knots; the pose is held after t_start + duration
  std::uint64_t seed = 0;
};

class ObjectMotion {
 public:
  /// Fixed at the identity.
  ObjectMotion() = default;
  [[nodiscard]] static ObjectMotion fixed(const Eigen::Isometry3d& world_T_object);
  /// Keyframes with strictly increasing t (throws InvalidArgument otherwise);
  /// per channel (position, roll, pitch, yaw) as the head's trajectory.
  [[nodiscard]] static ObjectMotion keyframed(std::vector<PoseKey> keys, Interpolation interp);
  /// Throws InvalidArgument for a non-positive knot interval, negative steps or extents.
  [[nodiscard]] static ObjectMotion teacher(const TeacherMotion& m);

  /// The same motion followed by a fixed placement P: world_T_object(t) = M(t) P
  /// (the scene file's center/base/position + rpy_deg of a moving object).
  [[nodiscard]] ObjectMotion placed(const Eigen::Isometry3d& placement) const;

  [[nodiscard]] Eigen::Isometry3d world_T_object(double t) const;
  [[nodiscard]] bool moves() const noexcept { return kind_ != Kind::Fixed; }

 private:
  enum class Kind { Fixed, Keyframed, Teacher };
  Kind kind_ = Kind::Fixed;
  Eigen::Isometry3d fixed_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d placement_ = Eigen::Isometry3d::Identity();
  [[nodiscard]] Eigen::Isometry3d unplaced(double t) const;
  std::vector<PoseKey> keys_;
  Interpolation interp_ = Interpolation::Cubic;
  TeacherMotion teacher_;
  std::vector<Eigen::Vector3d> omega_;    // Ω_k, k = 0..n-1 (Ω_0 = 0)
  std::vector<Eigen::Matrix3d> rot_;      // R_k = R_0 exp(Ω_1) ... exp(Ω_k)
  std::vector<Eigen::Vector3d> points_;   // translation control points p_k
};

}  // namespace horopter::sim
