#pragma once
/// @file
/// Scripted head trajectories: keyframes of the base pose and the joint
/// angles, interpolated per channel, plus an optional seeded shaking motion
/// (the paper's Fig. 5b: non-zero acceleration). docs/sim.md lists the
/// scene-file form and the four ready trajectories (corridor loop, Fig. 9
/// tilt + vergence, Fig. 5b shaking, Fig. 8 staircase approach).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/sim/detail/interpolate.hpp"
#include "horopter/sim/head.hpp"

namespace horopter::sim {

/// Base pose and joints at time t (angles in radians, position in metres, world frame).
struct Keyframe {
  double t = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0, pitch = 0, roll = 0;
  JointAngles joints;
};

/// Additive shaking of the base pose inside [t_start, t_end] with a smooth
/// (raised-cosine) envelope of ramp seconds: each of the 6 pose channels gets
/// sum_k a_k sin(2 pi f_k t + phi_k) with 3 partials per channel whose
/// frequencies (0.6..1.6 x frequency) and phases come from the seed.
struct Shake {
  bool enabled = false;
  double t_start = 0, t_end = 0, ramp = 0.25;
  double amplitude_position = 0.01;  ///< metres (peak of each partial / 3)
  double amplitude_angle = 0.02;     ///< radians
  double frequency = 3.0;            ///< Hz
};


/// What the trajectory gives at one instant: the base pose and the joint angles
/// (the head pose is world_T_base * base_T_head(joints)).
struct TrajectorySample {
  double t = 0;
  Eigen::Isometry3d world_T_base = Eigen::Isometry3d::Identity();
  JointAngles joints;
};

class Trajectory {
 public:
  Trajectory() = default;
  /// Keyframes must have strictly increasing t (throws horopter::InvalidArgument otherwise).
  Trajectory(std::vector<Keyframe> keys, Interpolation interp, Shake shake, std::uint64_t seed);

  /// Cubic = piecewise cubic Hermite with Catmull–Rom tangents (non-uniform
  /// times), zero tangent at the first and last keyframe; outside the key
  /// range the end keyframes are held.
  [[nodiscard]] TrajectorySample at(double t) const;
  [[nodiscard]] const std::vector<Keyframe>& keys() const noexcept { return keys_; }
  [[nodiscard]] double duration() const noexcept { return keys_.empty() ? 0 : keys_.back().t - keys_.front().t; }

 private:
  std::vector<Keyframe> keys_;
  Interpolation interp_ = Interpolation::Cubic;
  Shake shake_;
  double phase_[6][3]{};
  double freq_[6][3]{};
};

}  // namespace horopter::sim
