#include "horopter/foveation/gaze.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "horopter/error.hpp"

namespace horopter::foveation {

AngularError angular_error(const camera::PinholeCamerad& wide, const Eigen::Vector2d& object_px,
                           const Eigen::Vector2d& target_px) {
  const auto ro = wide.ray(object_px), rt = wide.ray(target_px);
  if (!ro || !rt)
    throw InvalidArgument("foveation::angular_error: a pixel has no ray in the wide camera (not finite or beyond its "
                          "distortion's fold)");
  const auto yaw = [](const Eigen::Vector3d& r) { return std::atan2(r.x(), r.z()); };
  const auto pitch = [](const Eigen::Vector3d& r) { return -std::atan2(r.y(), std::hypot(r.x(), r.z())); };
  return {yaw(*ro) - yaw(*rt), pitch(*ro) - pitch(*rt)};
}

void GazeOptions::validate() const {
  const auto fail = [](const std::string& what, double v) {
    throw InvalidArgument("foveation::GazeOptions: " + what, {}, std::to_string(v));
  };
  if (!(dt > 0 && std::isfinite(dt))) fail("dt must be finite and > 0", dt);
  if (!(smoothing > 0 && smoothing <= 1)) fail("smoothing must be in (0, 1]", smoothing);
  if (!(kp >= 0 && std::isfinite(kp))) fail("kp must be finite and >= 0", kp);
  if (!(kd >= 0 && std::isfinite(kd))) fail("kd must be finite and >= 0", kd);
  if (!(lambda >= 0 && std::isfinite(lambda))) fail("lambda must be finite and >= 0", lambda);
  if (!(k_switch >= 0 && std::isfinite(k_switch))) fail("k_switch must be finite and >= 0", k_switch);
  if (!(boundary > 0 && std::isfinite(boundary))) fail("boundary must be finite and > 0", boundary);
  if (!(max_rate > 0 && std::isfinite(max_rate))) fail("max_rate must be finite and > 0", max_rate);
  if (delay_frames < 0 || delay_frames > 100) fail("delay_frames must be in [0, 100]", delay_frames);
}

GazeController::GazeController(const GazeOptions& options) : opt_(options) { opt_.validate(); }

void GazeController::reset() { yaw_l_ = yaw_r_ = pitch_ = Axis{}; }

double GazeController::Axis::update(const GazeOptions& o, std::optional<double> e, double measured_rate) {
  const double w = o.smoothing;
  // The error change since the last frame was made by the command sent
  // delay_frames + 1 steps ago (the actuator applies the command of
  // delay_frames steps before, during the step that ended with this frame);
  // 0 before there was one.
  const std::size_t depth = std::size_t(o.delay_frames) + 1;
  const double acting = sent.size() == depth ? sent.front() : 0.0;
  double u = 0;
  if (!e) {
    has_prev = false;
    omega *= 1 - w;  // no measurement: the feed-forward decays
    u = o.feed_forward == FeedForward::None ? 0.0 : omega;
  } else {
    if (has_prev) {
      const double de_now = (*e - prev_e) / o.dt;
      de = (1 - w) * de + w * de_now;
      // object rate = error rate + eye rate (commanded or measured)
      const double eye_rate = o.feed_forward == FeedForward::Encoders ? measured_rate : acting;
      omega = (1 - w) * omega + w * (de_now + eye_rate);
    }
    has_prev = true;
    prev_e = *e;
    const double ff = o.feed_forward == FeedForward::None ? 0.0 : omega;
    if (o.law == GazeLaw::PD) {
      u = ff + o.kp * *e + o.kd * de;
    } else {
      const double sat = std::clamp(*e / o.boundary, -1.0, 1.0);
      u = ff + o.lambda * *e + o.k_switch * sat;
    }
  }
  u = std::clamp(u, -o.max_rate, o.max_rate);
  sent.push_back(u);
  while (sent.size() > depth) sent.pop_front();
  return u;
}

GazeCommand GazeController::step(const GazeErrors& errors, const std::array<double, 4>& v) {
  for (const double x : v)
    if (!std::isfinite(x)) throw InvalidArgument("foveation::GazeController::step: a measured velocity is not finite");
  const auto finite = [](const std::optional<AngularError>& a) {
    return !a || (std::isfinite(a->yaw) && std::isfinite(a->pitch));
  };
  if (!finite(errors.left) || !finite(errors.right))
    throw InvalidArgument("foveation::GazeController::step: an angular error is not finite");
  // measured eye rates: ψ̇_L = pan + vergence_left, ψ̇_R = pan − vergence_right, pitch = tilt
  const double rate_l = v[0] + v[2], rate_r = v[0] - v[3];
  const auto yaw_of = [](const std::optional<AngularError>& a) { return a ? std::optional<double>(a->yaw) : std::nullopt; };
  const double ul = yaw_l_.update(opt_, yaw_of(errors.left), rate_l);
  const double ur = yaw_r_.update(opt_, yaw_of(errors.right), rate_r);
  const auto& dom = opt_.dominant == DominantEye::Left ? errors.left : errors.right;
  const auto& other = opt_.dominant == DominantEye::Left ? errors.right : errors.left;
  // the dominant eye sets the tilt; when it is unseen, the other eye does
  const auto& pitch_src = dom ? dom : other;
  const double up = pitch_.update(opt_, pitch_src ? std::optional<double>(pitch_src->pitch) : std::nullopt, v[1]);
  GazeCommand c;
  const auto clamp = [&](double x) { return std::clamp(x, -opt_.max_rate, opt_.max_rate); };
  c.velocity = {clamp(0.5 * (ul + ur)), clamp(up), clamp(0.5 * (ul - ur)), clamp(0.5 * (ul - ur))};
  if (dom && other) c.tilt_residual = other->pitch;
  return c;
}

}  // namespace horopter::foveation
