#include "horopter/sim/motion.hpp"

#include <array>
#include <cmath>
#include <string>

#include "horopter/error.hpp"
#include "horopter/sim/head.hpp"
#include "horopter/sim/random.hpp"

namespace horopter::sim {
namespace {

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) { return rot_z(rpy.z()) * rot_y(rpy.y()) * rot_x(rpy.x()); }

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Reflects x into [lo, hi] (the walk bounces off the box walls).
double reflect(double x, double lo, double hi) {
  const double w = hi - lo;
  if (!(w > 0)) return lo;
  double y = std::fmod(x - lo, 2 * w);
  if (y < 0) y += 2 * w;
  return lo + (y <= w ? y : 2 * w - y);
}

}  // namespace

ObjectMotion ObjectMotion::fixed(const Eigen::Isometry3d& world_T_object) {
  ObjectMotion m;
  m.fixed_ = world_T_object;
  return m;
}

ObjectMotion ObjectMotion::keyframed(std::vector<PoseKey> keys, Interpolation interp) {
  if (keys.empty()) throw InvalidArgument("ObjectMotion::keyframed: at least one keyframe is needed");
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (!(keys[i].t > keys[i - 1].t))
      throw InvalidArgument("ObjectMotion::keyframed: keyframe times must increase strictly", {},
                            "keyframes[" + std::to_string(i) + "].t");
  ObjectMotion m;
  m.kind_ = Kind::Keyframed;
  m.keys_ = std::move(keys);
  m.interp_ = interp;
  return m;
}

ObjectMotion ObjectMotion::teacher(const TeacherMotion& tm) {
  if (!(tm.knot_interval > 0)) throw InvalidArgument("ObjectMotion::teacher: knot_interval must be > 0");
  if (!(tm.angular_step >= 0) || !(tm.step >= 0)) throw InvalidArgument("ObjectMotion::teacher: steps must be >= 0");
  if (!(tm.half_extent.minCoeff() >= 0)) throw InvalidArgument("ObjectMotion::teacher: half_extent must be >= 0");
  if (!(tm.duration > 0)) throw InvalidArgument("ObjectMotion::teacher: duration must be > 0");
  ObjectMotion m;
  m.kind_ = Kind::Teacher;
  m.teacher_ = tm;
  // Knots 0 .. n-1; segment i (u in [0,1)) uses knots i..i+3, so n = segments + 3.
  const auto segments = static_cast<std::size_t>(std::ceil(tm.duration / tm.knot_interval)) + 1;
  const std::size_t n = segments + 3;
  SplitMix64 g(mix_seed(tm.seed, hash_name("teacher")));
  const Eigen::Vector3d lo = tm.center - tm.half_extent, hi = tm.center + tm.half_extent;
  m.omega_.assign(n, Eigen::Vector3d::Zero());
  m.rot_.assign(n, rpy_matrix(tm.rpy));
  m.points_.assign(n, tm.center);
  for (std::size_t k = 1; k < n; ++k) {
    Eigen::Vector3d w, d;
    for (int a = 0; a < 3; ++a) w(a) = tm.angular_step * g.normal();
    for (int a = 0; a < 3; ++a) d(a) = tm.step * g.normal();
    m.omega_[k] = w;
    m.rot_[k] = m.rot_[k - 1] * exp_so3(w);
    const Eigen::Vector3d p = m.points_[k - 1] + d;
    for (int a = 0; a < 3; ++a) m.points_[k](a) = reflect(p(a), lo(a), hi(a));
  }
  return m;
}

ObjectMotion ObjectMotion::placed(const Eigen::Isometry3d& placement) const {
  ObjectMotion m = *this;
  m.placement_ = placement_ * placement;
  return m;
}

Eigen::Isometry3d ObjectMotion::world_T_object(double t) const { return unplaced(t) * placement_; }

Eigen::Isometry3d ObjectMotion::unplaced(double t) const {
  if (kind_ == Kind::Fixed) return fixed_;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (kind_ == Kind::Keyframed) {
    const std::array<double, 6> v = interpolate_keys<6>(
        keys_.size(), [&](std::size_t i) { return keys_[i].t; },
        [&](std::size_t i) {
          const PoseKey& k = keys_[i];
          return std::array<double, 6>{k.position.x(), k.position.y(), k.position.z(), k.rpy.x(), k.rpy.y(), k.rpy.z()};
        },
        t, interp_);
    T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    T.linear() = rpy_matrix({v[3], v[4], v[5]});
    return T;
  }
  // Teacher: cumulative cubic B-spline (uniform knots).
  const TeacherMotion& tm = teacher_;
  const std::size_t segments = omega_.size() - 3;
  double x = (t - tm.t_start) / tm.knot_interval;
  if (x < 0) x = 0;
  auto i = static_cast<std::size_t>(std::floor(x));
  double u = x - static_cast<double>(i);
  if (i >= segments) {
    i = segments - 1;
    u = 1;
  }
  const double u2 = u * u, u3 = u2 * u;
  // Cumulative basis B~_j(u) of the uniform cubic B-spline.
  const double b1 = (5 + 3 * u - 3 * u2 + u3) / 6, b2 = (1 + 3 * u + 3 * u2 - 2 * u3) / 6, b3 = u3 / 6;
  T.linear() = rot_[i] * exp_so3(b1 * omega_[i + 1]) * exp_so3(b2 * omega_[i + 2]) * exp_so3(b3 * omega_[i + 3]);
  // Uniform cubic B-spline of the points: p = p_i + B~1 (p_{i+1} - p_i) + B~2 (..) + B~3 (..).
  T.translation() = points_[i] + b1 * (points_[i + 1] - points_[i]) + b2 * (points_[i + 2] - points_[i + 1]) +
                    b3 * (points_[i + 3] - points_[i + 2]);
  return T;
}

}  // namespace horopter::sim
