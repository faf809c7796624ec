#include "horopter/sim/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "horopter/error.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {

JointCommand JointCommand::position(const JointAngles& q) {
  JointCommand c;
  c.value = joint_array(q);
  return c;
}

JointCommand JointCommand::velocity(const JointAngles& qdot) {
  JointCommand c;
  c.value = joint_array(qdot);
  c.mode.fill(CommandMode::Velocity);
  return c;
}

DrivenHead::DrivenHead(ActuatorModel model, double fps, JointAngles initial, std::uint64_t seed)
    : model_(model), dt_(0), q_(initial), v_{}, hold_(joint_array(initial)), seed_(seed) {
  if (!(fps > 0)) throw InvalidArgument("DrivenHead: fps must be > 0", {}, std::to_string(fps));
  dt_ = 1.0 / fps;
  const std::array<double, kJoints> q = joint_array(initial);
  for (std::size_t j = 0; j < kJoints; ++j) {
    const JointActuator& a = model_.joints[j];
    const std::string which = "joint " + std::to_string(j);
    if (!(a.max_velocity > 0) || !(a.max_acceleration > 0))
      throw InvalidArgument("DrivenHead: velocity and acceleration limits must be > 0", {}, which);
    if (a.delay_frames < 0 || !(a.encoder_noise >= 0) || !(a.encoder_resolution >= 0) || !std::isfinite(a.gain_error))
      throw InvalidArgument("DrivenHead: delay, encoder noise and resolution must be >= 0", {}, which);
    if (!(a.min < a.max) || !(q[j] >= a.min && q[j] <= a.max))
      throw InvalidArgument("DrivenHead: the initial joint angle is outside the joint limits", {}, which);
  }
}

HeadStep DrivenHead::step(const JointCommand& command) {
  for (std::size_t j = 0; j < kJoints; ++j)
    if (!std::isfinite(command.value[j]))
      throw InvalidArgument("DrivenHead::step: the command is not finite", {}, "joint " + std::to_string(j));
  HeadStep out;
  out.index = n_;
  out.command = command;
  queue_.push_back(command);
  std::array<double, kJoints> q = joint_array(q_), v = joint_array(v_), enc{};
  SplitMix64 g(mix_seed(mix_seed(seed_, hash_name("encoders")), static_cast<std::uint64_t>(n_)));
  for (std::size_t j = 0; j < kJoints; ++j) {
    const JointActuator& a = model_.joints[j];
    const auto k = static_cast<std::size_t>(a.delay_frames);
    // The command of step n - k is in effect (the queue holds steps n - K .. n, K the largest delay).
    const bool active = queue_.size() > k;
    const JointCommand& c = active ? queue_[queue_.size() - 1 - k] : command;
    const CommandMode mode = active ? c.mode[j] : CommandMode::Position;
    const double value = active ? (1 + a.gain_error) * c.value[j] : hold_[j];
    out.applied.mode[j] = mode;
    out.applied.value[j] = value;
    double v_des;
    if (mode == CommandMode::Position) {
      const double e = std::clamp(value, a.min, a.max) - q[j];
      v_des = std::copysign(std::min({std::abs(e) / dt_, a.max_velocity, std::sqrt(2 * a.max_acceleration * std::abs(e))}), e);
    } else {
      v_des = std::clamp(value, -a.max_velocity, a.max_velocity);
    }
    const double dv = std::clamp(v_des - v[j], -a.max_acceleration * dt_, a.max_acceleration * dt_);
    v[j] = std::clamp(v[j] + dv, -a.max_velocity, a.max_velocity);
    q[j] += v[j] * dt_;
    if (q[j] <= a.min || q[j] >= a.max) {
      q[j] = std::clamp(q[j], a.min, a.max);
      v[j] = 0;
    }
    double r = q[j] + a.encoder_noise * g.normal();
    if (a.encoder_resolution > 0) r = std::round(r / a.encoder_resolution) * a.encoder_resolution;
    enc[j] = r;
  }
  std::size_t keep = 1;
  for (const auto& a : model_.joints) keep = std::max(keep, static_cast<std::size_t>(a.delay_frames) + 1);
  while (queue_.size() > keep) queue_.pop_front();
  q_ = joint_angles(q);
  v_ = joint_angles(v);
  out.joints = q_;
  out.velocity = v_;
  out.encoders = joint_angles(enc);
  ++n_;
  return out;
}

}  // namespace horopter::sim
