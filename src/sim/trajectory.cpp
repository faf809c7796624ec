#include "horopter/sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "horopter/error.hpp"
#include "horopter/sim/detail/interpolate.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {
namespace {

constexpr std::size_t kChannels = 10;

std::array<double, kChannels> channels(const Keyframe& k) {
  return {k.position.x(), k.position.y(), k.position.z(), k.yaw, k.pitch, k.roll,
          k.joints.pan,   k.joints.tilt,  k.joints.vergence_left, k.joints.vergence_right};
}

}  // namespace

Trajectory::Trajectory(std::vector<Keyframe> keys, Interpolation interp, Shake shake, std::uint64_t seed)
    : keys_(std::move(keys)), interp_(interp), shake_(shake) {
  if (keys_.empty()) throw InvalidArgument("trajectory: at least one keyframe is needed");
  for (std::size_t i = 1; i < keys_.size(); ++i)
    if (!(keys_[i].t > keys_[i - 1].t))
      throw InvalidArgument("trajectory: keyframe times must increase strictly", {},
                            "keyframes[" + std::to_string(i) + "].t");
  SplitMix64 g(mix_seed(seed, hash_name("shake")));
  for (auto& ch : freq_)
    for (double& f : ch) f = 0.6 + g.uniform();
  for (auto& ch : phase_)
    for (double& p : ch) p = 6.283185307179586 * g.uniform();
}

TrajectorySample Trajectory::at(double t) const {
  std::array<double, kChannels> v = interpolate_keys<kChannels>(
      keys_.size(), [&](std::size_t i) { return keys_[i].t; }, [&](std::size_t i) { return channels(keys_[i]); }, t,
      interp_);
  if (shake_.enabled && t > shake_.t_start && t < shake_.t_end) {
    double env = 1;
    if (shake_.ramp > 0) {
      const double e = std::min({1.0, (t - shake_.t_start) / shake_.ramp, (shake_.t_end - t) / shake_.ramp});
      env = 0.5 - 0.5 * std::cos(std::numbers::pi * e);
    }
    for (int c = 0; c < 6; ++c) {
      const double amp = (c < 3 ? shake_.amplitude_position : shake_.amplitude_angle) / 3.0;
      double d = 0;
      for (int k = 0; k < 3; ++k)
        d += amp * std::sin(6.283185307179586 * shake_.frequency * freq_[c][k] * t + phase_[c][k]);
      v[c] += env * d;
    }
  }
  TrajectorySample st;
  st.t = t;
  st.world_T_base = world_T_base({v[0], v[1], v[2]}, v[3], v[4], v[5]);
  st.joints = {v[6], v[7], v[8], v[9]};
  return st;
}

}  // namespace horopter::sim
