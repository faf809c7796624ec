#pragma once
/// @file
/// A driven head: joint commands (pan, tilt, per-eye vergence; position or
/// velocity) go through an actuator model per joint (a delay of k frames, a
/// gain error, velocity and acceleration limits, joint limits) to the true
/// joint state; the encoders report it with seeded noise and quantisation
/// (docs/sim.md, "Driven head"). Joint order everywhere: pan, tilt,
/// vergence_left, vergence_right.

#include <array>
#include <cstdint>
#include <deque>

#include "horopter/camera/sequence_files.hpp"
#include "horopter/sim/head.hpp"

namespace horopter::sim {

inline constexpr int kJoints = 4;
static_assert(camera::kSequenceJointNames.size() == kJoints);

[[nodiscard]] inline std::array<double, kJoints> joint_array(const JointAngles& q) {
  return {q.pan, q.tilt, q.vergence_left, q.vergence_right};
}
[[nodiscard]] inline JointAngles joint_angles(const std::array<double, kJoints>& a) { return {a[0], a[1], a[2], a[3]}; }

/// One joint's actuator (radians, seconds). Per step of dt = 1/fps:
///  1. the command given `delay_frames` steps earlier takes effect (until
///     then the joint holds its initial position);
///  2. the effective command is (1 + gain_error) x the command (a position
///     command: the angle; a velocity command: the velocity);
///  3. position mode: the desired velocity is e/dt (e = target - q), capped by
///     max_velocity and by the braking speed sqrt(2 max_acceleration |e|);
///     velocity mode: the desired velocity is the command;
///  4. the velocity moves toward the desired one by at most
///     max_acceleration dt and is capped at max_velocity;
///  5. q += v dt, clamped to [min, max] (v = 0 at a stop).
/// So |v| <= max_velocity and |Δv| <= max_acceleration dt hold exactly at every step.
/// Encoder = q + encoder_noise n (n standard normal, seeded per step and
/// joint), rounded to a multiple of encoder_resolution when it is > 0.
struct JointActuator {
  double max_velocity = 6.0;        ///< rad/s
  double max_acceleration = 60.0;   ///< rad/s^2
  int delay_frames = 0;
  double gain_error = 0;            ///< relative
  double encoder_noise = 0;         ///< rad (standard deviation)
  double encoder_resolution = 0;    ///< rad per count, 0 = continuous
  double min = -3.2, max = 3.2;     ///< joint limits, rad
};

struct ActuatorModel {
  std::array<JointActuator, kJoints> joints{};
};

/// Position or velocity command (the type of commands.csv's mode column).
using CommandMode = camera::CommandMode;

/// A command for every joint (radians or rad/s).
struct JointCommand {
  std::array<double, kJoints> value{};
  std::array<CommandMode, kJoints> mode{CommandMode::Position, CommandMode::Position, CommandMode::Position,
                                        CommandMode::Position};
  [[nodiscard]] static JointCommand position(const JointAngles& q);
  [[nodiscard]] static JointCommand velocity(const JointAngles& qdot);
};

/// What one step of the driven head did.
struct HeadStep {
  long index = 0;         ///< step number (0 = the first step)
  JointCommand command;   ///< as given at this step
  JointCommand applied;   ///< the command in effect (delayed, with the gain error)
  JointAngles joints;     ///< true joint state after the step
  JointAngles velocity;   ///< rad/s after the step
  JointAngles encoders;   ///< what the encoders report
};

class DrivenHead {
 public:
  /// Throws InvalidArgument for non-positive limits or fps, a negative delay
  /// or noise, or an initial state outside the joint limits.
  DrivenHead(ActuatorModel model, double fps, JointAngles initial, std::uint64_t seed);
  /// Applies the command, advances one frame, returns the new state.
  HeadStep step(const JointCommand& command);
  [[nodiscard]] const JointAngles& joints() const noexcept { return q_; }
  [[nodiscard]] long steps() const noexcept { return n_; }
  [[nodiscard]] const ActuatorModel& model() const noexcept { return model_; }

 private:
  ActuatorModel model_;
  double dt_;
  JointAngles q_, v_;
  std::array<double, kJoints> hold_;
  std::deque<JointCommand> queue_;
  std::uint64_t seed_;
  long n_ = 0;
};

}  // namespace horopter::sim
