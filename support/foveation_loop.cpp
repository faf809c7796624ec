// The gaze loop of horopter::foveation on the sim's driven head (foveation_loop.hpp).
#include "foveation_loop.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/imgproc.hpp>

#include "horopter/cga/eigen.hpp"
#include "horopter/foveation.hpp"
#include "horopter/sim/actuator.hpp"
#include "horopter/sim/head.hpp"
#include "horopter/sim/simulator.hpp"

namespace fov_loop {




std::vector<horopter::sim::EyeCamera> cameras() {
  using horopter::camera::Distortion;
  using horopter::camera::Intrinsics;
  using horopter::sim::EyeCamera;
  using horopter::sim::Eye;
  const horopter::camera::PinholeCamerad wide(640, 480, Intrinsics<double>{400, 400, 319.5, 239.5, 0},
                                              Distortion<double>{-0.1, 0.02, 0, 0, 0});
  const horopter::camera::PinholeCamerad narrow(640, 480, Intrinsics<double>{1600, 1600, 319.5, 239.5, 0});
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
  above.translation() = Eigen::Vector3d(0, -0.03, 0);
  return {EyeCamera{"left_wide", Eye::Left, wide, Eigen::Isometry3d::Identity()},
          EyeCamera{"right_wide", Eye::Right, wide, Eigen::Isometry3d::Identity()},
          EyeCamera{"left_narrow", Eye::Left, narrow, above}, EyeCamera{"right_narrow", Eye::Right, narrow, above}};
}

horopter::sim::HeadGeometry geometry() {
  horopter::sim::HeadGeometry g;
  g.baseline = 0.14;
  return g;
}

Eigen::Vector3d object_in_base(const Scenario& s, double t) {
  double x = s.x0 + s.speed * t;
  if (t > s.accelerate_at) x += 0.5 * s.acceleration * (t - s.accelerate_at) * (t - s.accelerate_at);
  return {x, s.y, s.depth};
}

Eigen::Vector3d in_camera(const horopter::camera::Rigd& rig, std::size_t i, const Eigen::Vector3d& head_point) {
  return horopter::cga::to_eigen(rig.camera(i).head_T_camera.inverse().transform(horopter::cga::to_vec3(head_point)));
}

horopter::foveation::GazeCommand control_step(horopter::foveation::GazeController& ctl,
                                                     const horopter::camera::Rigd& rig_enc,
                                                     const std::optional<Eigen::Vector2d>& uv_l,
                                                     const std::optional<Eigen::Vector2d>& uv_r,
                                                     const std::array<double, 4>& measured_velocity) {
  horopter::foveation::GazeErrors err;
  if (uv_l && uv_r) {
    for (const std::size_t eye : {std::size_t(0), std::size_t(1)}) {
      const std::size_t narrow = eye + 2;
      const double Z = horopter::foveation::narrow_depth_from_stereo(rig_enc, 0, 1, *uv_l, *uv_r, eye, narrow);
      const auto pair = horopter::foveation::WideNarrowPair<double>::from_rig(rig_enc, eye, narrow);
      const Eigen::Vector2d target = pair.wide_target(Z);
      (eye == 0 ? err.left : err.right) =
          horopter::foveation::angular_error(rig_enc.camera(eye).model, eye == 0 ? *uv_l : *uv_r, target);
    }
  }
  return ctl.step(err, measured_velocity);
}

/// The frame's record: the true distance of the object (head point X) from
/// the narrow principal points (cameras 2, 3) at the true joint angles.
static Record record(double t, bool seen, const horopter::camera::Rigd& rig_true, const Eigen::Vector3d& X,
                     const horopter::foveation::GazeCommand& cmd, const std::array<double, 4>& encoder,
                     const std::array<double, 4>& joint) {
  Record r;
  r.t = t;
  r.seen = seen;
  for (std::size_t i : {std::size_t(2), std::size_t(3)}) {
    const auto& model = rig_true.camera(i).model;
    const Eigen::Vector3d Xn = in_camera(rig_true, i, X);
    const Eigen::Vector2d d = model.project(Xn) - Eigen::Vector2d(model.cx(), model.cy());
    (i == 2 ? r.narrow_left_px : r.narrow_right_px) = Xn.z() > 0 ? d.norm() : 1e9;
    if (i == 2) r.signed_left_u = d.x();
  }
  r.tilt_residual = cmd.tilt_residual;
  r.command = cmd.velocity;
  r.encoder = encoder;
  r.joint = joint;
  return r;
}

std::vector<Record> run(const GazeOptions& options, const Scenario& s) {
  using namespace horopter;
  const auto cams = cameras();
  const auto g = geometry();
  sim::ActuatorModel model;
  for (auto& j : model.joints) {
    j.max_velocity = 3.5;        // 200°/s
    j.max_acceleration = 35.0;   // 2000°/s²
    j.delay_frames = s.delay_frames;
    j.gain_error = s.gain_error;
    j.encoder_resolution = 0.01 * std::numbers::pi / 180;
  }
  sim::JointAngles q0;
  q0.vergence_left = q0.vergence_right = sim::vergence_for_distance(g, s.depth);
  sim::DrivenHead head(model, s.fps, q0, s.seed);
  GazeOptions o = options;
  o.dt = 1.0 / s.fps;
  foveation::GazeController ctl(o);
  std::mt19937 rng(s.seed);
  std::normal_distribution<double> noise(0.0, s.noise_px);
  std::array<double, 4> enc = sim::joint_array(q0), prev_enc = enc;
  sim::JointAngles q = q0;
  std::vector<Record> out;
  const long frames = std::lround(s.seconds * s.fps);
  for (long n = 0; n < frames; ++n) {
    const double t = n / s.fps;
    const camera::Rigd rig_true = sim::head_rig(g, cams, q);
    const Eigen::Isometry3d head_T_base = sim::base_T_head(g, q).inverse();
    const Eigen::Vector3d X = head_T_base * object_in_base(s, t);
    std::optional<Eigen::Vector2d> uv[2];
    for (std::size_t i = 0; i < 2; ++i) {
      const Eigen::Vector3d Xc = in_camera(rig_true, i, X);
      if (rig_true.camera(i).model.visible(Xc))
        uv[i] = rig_true.camera(i).model.project(Xc) + Eigen::Vector2d(noise(rng), noise(rng));
    }
    const camera::Rigd rig_enc = sim::head_rig(g, cams, sim::joint_angles(enc));
    std::array<double, 4> vel{};
    for (int k = 0; k < 4; ++k) vel[k] = n == 0 ? 0.0 : (enc[k] - prev_enc[k]) * s.fps;
    const auto cmd = control_step(ctl, rig_enc, uv[0], uv[1], vel);
    out.push_back(record(t, uv[0] && uv[1], rig_true, X, cmd, enc, sim::joint_array(q)));
    const sim::HeadStep st = head.step(sim::JointCommand::velocity(sim::joint_angles(cmd.velocity)));
    prev_enc = enc;
    enc = sim::joint_array(st.encoders);
    q = st.joints;
  }
  return out;
}


Figures figures(const std::vector<Record>& r, double from, double to, double band) {
  Figures f;
  double sl = 0, sr = 0;
  int n = 0;
  for (const auto& x : r)
    if (x.t >= from && x.t < to) {
      sl += x.narrow_left_px * x.narrow_left_px;
      sr += x.narrow_right_px * x.narrow_right_px;
      f.max_left = std::max(f.max_left, x.narrow_left_px);
      ++n;
    }
  f.rms_left = n > 0 ? std::sqrt(sl / n) : std::nan("");
  f.rms_right = n > 0 ? std::sqrt(sr / n) : std::nan("");
  // settling: the first time from which the error stays inside the band up to `to` (-1: never)
  f.settling = -1;
  for (const auto& x : r) {
    if (x.t >= to) break;
    if (x.narrow_left_px > band) {
      f.settling = -1;
    } else if (f.settling < 0) {
      f.settling = x.t;
    }
  }
  const double sign0 = r.empty() ? 0 : (r.front().signed_left_u < 0 ? -1.0 : 1.0);
  for (const auto& x : r)
    if (x.t < from) f.overshoot = std::max(f.overshoot, -sign0 * x.signed_left_u);
  return f;
}

}  // namespace fov_loop

// --- the same loop on rendered frames: Simulator::step and the ColourTracker ---

namespace fov_loop {


int object_index(const horopter::sim::SimulationSpec& spec, const std::string& name) {
  const auto& objs = spec.scene.objects();
  for (std::size_t k = 0; k < objs.size(); ++k)
    if (objs[k].name == name) return static_cast<int>(k);
  throw horopter::InvalidArgument("fov_loop: the scene has no object of that name", {}, name);
}

std::vector<Record> run_rendered(const GazeOptions& options, horopter::sim::SimulationSpec spec,
                                 const std::string& object, const std::function<void(const RenderedFrame&)>& on_frame) {
  using namespace horopter;
  const int target = object_index(spec, object);
  const double fps = spec.fps;
  GazeOptions o = options;
  o.dt = 1.0 / fps;
  foveation::GazeController ctl(o);
  sim::Simulator simulator(std::move(spec));
  const auto& sp = simulator.spec();
  std::optional<foveation::ColourTracker> trackers[2];
  sim::JointCommand cmd = sim::JointCommand::velocity({});
  std::array<double, 4> prev_enc{};
  std::vector<Record> out;
  for (long n = 0; n < sp.frames; ++n) {
    const sim::Frame f = simulator.step(cmd);
    const std::array<double, 4> enc = sim::joint_array(f.drive->encoders);
    std::optional<Eigen::Vector2d> uv[2];
    std::optional<foveation::Ellipse> ell[2];
    for (int i = 0; i < 2; ++i) {
      const cv::Mat& img = f.views[static_cast<std::size_t>(i)].image;
      if (!trackers[i]) {
        const cv::Moments m = cv::moments(sim::object_mask(f.views[static_cast<std::size_t>(i)], target), true);
        if (m.m00 > 0) trackers[i].emplace(img, foveation::Ellipse::from_moments(m));
        continue;
      }
      const auto r = trackers[i]->track(img);
      if (r.found) {
        uv[i] = r.ellipse.centre;
        ell[i] = r.ellipse;
      }
    }
    std::array<double, 4> vel{};
    for (int k = 0; k < 4; ++k) vel[k] = n == 0 ? 0.0 : (enc[k] - prev_enc[k]) * fps;
    prev_enc = enc;
    const camera::Rigd rig_enc = sim::rig(sp, sim::joint_angles(enc));
    const auto c = control_step(ctl, rig_enc, uv[0], uv[1], vel);
    cmd = sim::JointCommand::velocity(sim::joint_angles(c.velocity));
    // truth: the object's centre in the narrow cameras at the true joint angles
    const camera::Rigd rig_true = sim::rig(sp, f.truth.joints);
    const Eigen::Vector3d X_world = cga::to_eigen(f.objects[static_cast<std::size_t>(target)].world_T_object.translation());
    const Eigen::Vector3d X = f.truth.world_T_head.inverse() * X_world;
    const Record r = record(f.truth.t, uv[0] && uv[1], rig_true, X, c, enc, sim::joint_array(f.truth.joints));
    out.push_back(r);
    if (on_frame) {
      RenderedFrame rf;
      rf.frame = &f;
      rf.wide_left = ell[0];
      rf.record = r;
      if (uv[0] && uv[1]) {
        // the narrow-view ellipse: the triangulated centre projected into the
        // narrow camera, the axes scaled by the focal lengths' ratio (the
        // cameras are near-parallel), the same angle
        const auto p = foveation::triangulate_wide(rig_enc, 0, 1, *uv[0], *uv[1]);
        const Eigen::Vector3d Xn = in_camera(rig_enc, 2, p.head_point);
        foveation::Ellipse e = *ell[0];
        const double s = rig_enc.camera(2).model.fx() / rig_enc.camera(0).model.fx();
        e.centre = rig_enc.camera(2).model.project(Xn);
        e.a *= s;
        e.b *= s;
        rf.narrow_left = e;
      }
      on_frame(rf);
    }
  }
  return out;
}

}  // namespace fov_loop
