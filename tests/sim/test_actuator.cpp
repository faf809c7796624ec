// The driven head: velocity and acceleration limits and the delay hold
// exactly, the gain error scales the command, encoder noise and quantisation
// are seeded and reproducible byte for byte, the simulator renders the true
// joint state, and malformed actuator entries name the key.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "horopter/sim.hpp"
#include "error_of.hpp"

using namespace horopter::sim;

namespace {

ActuatorModel model(int delay) {
  ActuatorModel m;
  for (auto& j : m.joints) {
    j.max_velocity = 2.0;
    j.max_acceleration = 10.0;
    j.delay_frames = delay;
  }
  m.joints[1].gain_error = 0.1;
  return m;
}

struct HeadRun {
  std::vector<JointAngles> q, v, enc;
};

HeadRun run(const ActuatorModel& m, int steps, std::uint64_t seed, const JointCommand& cmd) {
  DrivenHead h(m, 50.0, {0.1, -0.2, 0.05, 0.05}, seed);
  HeadRun r;
  for (int n = 0; n < steps; ++n) {
    const HeadStep s = h.step(cmd);
    r.q.push_back(s.joints);
    r.v.push_back(s.velocity);
    r.enc.push_back(s.encoders);
  }
  return r;
}

}  // namespace

TEST(SimDrivenHead, LimitsAndDelayHoldExactly) {
  const double dt = 1.0 / 50, vmax = 2.0, amax = 10.0;
  JointCommand cmd = JointCommand::position({0.9, 0.5, 0.05, -0.3});
  cmd.mode[2] = CommandMode::Velocity;  // left vergence: 0.5 rad/s (stays inside the joint limits)
  cmd.value[2] = 0.5;
  const HeadRun d3 = run(model(3), 200, 1, cmd), d0 = run(model(0), 200, 1, cmd);
  const JointAngles q0{0.1, -0.2, 0.05, 0.05};
  for (int n = 0; n < 3; ++n) EXPECT_EQ(std::memcmp(&d3.q[static_cast<std::size_t>(n)], &q0, sizeof q0), 0) << n;
  EXPECT_NE(d3.q[3].pan, q0.pan);
  // The delayed run is the undelayed one shifted by 3 frames, bit for bit.
  for (std::size_t n = 0; n + 3 < 200; ++n) EXPECT_EQ(std::memcmp(&d3.q[n + 3], &d0.q[n], sizeof q0), 0) << n;
  double vpeak = 0;
  for (std::size_t n = 0; n < 200; ++n) {
    const auto v = joint_array(d0.v[n]), vp = joint_array(n ? d0.v[n - 1] : JointAngles{});
    const auto q = joint_array(d0.q[n]), qp = joint_array(n ? d0.q[n - 1] : q0);
    for (std::size_t j = 0; j < kJoints; ++j) {
      EXPECT_LE(std::abs(v[j]), vmax) << n << " " << j;
      EXPECT_LE(std::abs(v[j] - vp[j]), amax * dt * (1 + 1e-12)) << n << " " << j;
      EXPECT_EQ(q[j], qp[j] + v[j] * dt);  // q integrates v
      vpeak = std::max(vpeak, std::abs(v[j]));
    }
  }
  EXPECT_EQ(vpeak, vmax) << "the velocity limit is reached";
  // Accelerating from rest at the limit: v = m amax dt on the first steps.
  for (int k = 1; k <= 4; ++k) EXPECT_NEAR(d0.v[static_cast<std::size_t>(k - 1)].pan, k * amax * dt, 1e-12) << k;
  // Targets: pan 0.9; tilt 0.5 with a 10 % gain error -> 0.55; left vergence at its
  // commanded velocity 0.5 rad/s.
  EXPECT_NEAR(d0.q.back().pan, 0.9, 1e-12);
  EXPECT_NEAR(d0.q.back().tilt, 0.55, 1e-12);
  EXPECT_NEAR(d0.v.back().vergence_left, 0.5, 1e-12);
  EXPECT_NEAR(d0.q.back().vergence_right, -0.3, 1e-12);
}

TEST(SimDrivenHead, EncoderNoiseIsSeededAndQuantised) {
  ActuatorModel m = model(1);
  const double sigma = 0.002, res = 0.0005;
  for (auto& j : m.joints) {
    j.encoder_noise = sigma;
    j.encoder_resolution = res;
  }
  const JointCommand cmd = JointCommand::velocity({0.3, -0.2, 0.1, 0.1});
  const HeadRun a = run(m, 2000, 42, cmd), b = run(m, 2000, 42, cmd), c = run(m, 2000, 43, cmd);
  EXPECT_EQ(std::memcmp(a.enc.data(), b.enc.data(), a.enc.size() * sizeof(JointAngles)), 0);
  EXPECT_EQ(std::memcmp(a.q.data(), c.q.data(), a.q.size() * sizeof(JointAngles)), 0) << "noise does not touch the truth";
  int differ = 0;
  double sum2 = 0;
  for (std::size_t n = 0; n < a.enc.size(); ++n) {
    differ += a.enc[n].pan != c.enc[n].pan ? 1 : 0;
    const auto e = joint_array(a.enc[n]), q = joint_array(a.q[n]);
    for (std::size_t j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(e[j] / res, std::round(e[j] / res), 1e-6);
      EXPECT_LE(std::abs(e[j] - q[j]), 5 * sigma + res / 2);
      sum2 += (e[j] - q[j]) * (e[j] - q[j]);
    }
  }
  EXPECT_GT(differ, 1500);
  // Noise plus uniform quantisation error: sigma^2 + res^2 / 12.
  const double rms = std::sqrt(sum2 / (4.0 * static_cast<double>(a.enc.size())));
  EXPECT_NEAR(rms, std::sqrt(sigma * sigma + res * res / 12), 0.05 * sigma);
}

TEST(SimDrivenHead, BadModelsAndCommandsAreRejected) {
  ActuatorModel m = model(0);
  m.joints[0].max_velocity = 0;
  EXPECT_THROW(DrivenHead(m, 50, {}, 0), horopter::InvalidArgument);
  m = model(0);
  m.joints[1].min = 0.5;
  EXPECT_THROW(DrivenHead(m, 50, {}, 0), horopter::InvalidArgument);
  DrivenHead h(model(0), 50, {}, 0);
  JointCommand c;
  c.value[3] = std::nan("");
  EXPECT_THROW((void)h.step(c), horopter::InvalidArgument);
}

namespace {

std::string driven_scene(const std::string& actuators) {
  return R"({
  "seed": 9,
  "cameras": [
    {"name": "left", "eye": "left", "width": 160, "height": 120, "fx": 130},
    {"name": "right", "eye": "right", "width": 160, "height": 120, "fx": 130}
  ],
  "textures": {"n": {"type": "noise"}},
  "objects": [{"type": "room", "min": [-1, -3, 0], "max": [8, 3, 3], "walls": {"texture": "n"}}],
  "actuators": )" + actuators + R"(,
  "trajectory": {"fps": 20, "keyframes": [{"t": 0, "position": [0, 0, 1.2], "pan_deg": 2}, {"t": 1, "position": [0.5, 0, 1.2]}]}
})";
}

const std::string kActuators =
    R"({"pan": {"max_velocity_deg": 90, "max_acceleration_deg": 900, "delay_frames": 2, "gain_error": 0.03,
        "encoder_noise_deg": 0.02, "encoder_resolution_deg": 0.01},
        "tilt": {"max_velocity_deg": 60}, "vergence": {"max_velocity_deg": 120, "min_deg": -5, "max_deg": 30}})";

}  // namespace

TEST(SimDrivenHead, SimulatorRendersTheTrueJointState) {
  const SimulationSpec spec = parse_scene(driven_scene(kActuators), "t.json", ".");
  EXPECT_EQ(spec.actuators.joints[0].delay_frames, 2);
  EXPECT_NEAR(spec.actuators.joints[2].max, 30 * std::numbers::pi / 180, 1e-15);
  EXPECT_EQ(spec.actuators.joints[3].min, spec.actuators.joints[2].min);
  Simulator a(spec), b(parse_scene(driven_scene(kActuators), "t.json", "."));
  const JointCommand cmd = JointCommand::position({0.3, 0.1, 0.05, 0.05});
  for (int n = 0; n < 6; ++n) {
    const Frame fa = a.step(cmd), fb = b.step(cmd);
    ASSERT_TRUE(fa.drive.has_value());
    EXPECT_EQ(fa.truth.index, n);
    EXPECT_EQ(std::memcmp(&fa.truth.joints, &fa.drive->joints, sizeof(JointAngles)), 0);
    EXPECT_EQ(std::memcmp(&fa.drive->encoders, &fb.drive->encoders, sizeof(JointAngles)), 0);
    EXPECT_EQ(cv::norm(fa.views[0].image, fb.views[0].image, cv::NORM_INF), 0);
    // The cameras sit where the kinematics put them at the true joint state.
    const Eigen::Isometry3d expect = head_T_camera(spec.head, spec.cameras[0], fa.drive->joints);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k) EXPECT_EQ(fa.truth.head_T_cam[0].matrix()(i, k), expect.matrix()(i, k));
    if (n < 2) {
      EXPECT_EQ(fa.drive->joints.pan, 2 * std::numbers::pi / 180) << "delay 2: pan still at its start";
    } else if (n == 2) {
      EXPECT_GT(fa.drive->joints.pan, 2 * std::numbers::pi / 180);
    }
  }
}

TEST(SimDrivenHead, MalformedActuatorEntriesNameTheKey) {
  struct Case {
    std::string actuators, key;
  };
  const Case cases[] = {
      {R"({"neck": {}})", "actuators.neck"},
      {R"({"pan": {"max_velocity_deg": 0}})", "actuators.pan.max_velocity_deg"},
      {R"({"pan": {"max_acceleration_deg": -1}})", "actuators.pan.max_acceleration_deg"},
      {R"({"tilt": {"delay_frames": 1.5}})", "actuators.tilt.delay_frames"},
      {R"({"tilt": {"delay_frames": -1}})", "actuators.tilt.delay_frames"},
      {R"({"tilt": {"gain_error": 2}})", "actuators.tilt.gain_error"},
      {R"({"vergence": {"encoder_noise_deg": -0.1}})", "actuators.vergence.encoder_noise_deg"},
      {R"({"vergence_left": {"encoder_resolution_deg": "fine"}})", "actuators.vergence_left.encoder_resolution_deg"},
      {R"({"pan": {"min_deg": 10, "max_deg": 5}})", "actuators.pan.max_deg"},
      {R"({"pan": {"velocity": 3}})", "actuators.pan.velocity"},
      {R"({"vergence": {}, "vergence_left": {}})", "actuators.vergence"},
      {R"({"pan": {"min_deg": 5, "max_deg": 10}})", "actuators"},  // the first keyframe's pan (2 deg) is outside
  };
  for (const auto& c : cases) {
    const test_util::Thrown t = test_util::error_of<horopter::InvalidArgument>(
        [&] { (void)parse_scene(driven_scene(c.actuators), "t.json", "."); });
    EXPECT_EQ(t.value, c.key) << t.what;
    EXPECT_NE(t.what.find("'" + c.key + "'"), std::string::npos) << t.what;
  }
}
