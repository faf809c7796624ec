// Integration tests (labels slam;integration): the image front end on rendered
// sim sequences, against the sim's exact ground truth.
//  - corridor loop (examples/sim/scenes/corridor_loop.json, 811 frames, 35.6 m):
//    ATE RMSE <= 1 % of the path for the error-state filter, the pose
//    covariance trace shrinks when the start's features are re-observed at
//    the end of the loop, the motor variant keeps |M M~ - 1| <= 1e-12 and its
//    ATE is within 10 % of the quaternion variant's (issue 6);
//  - Fig. 9 head tilt with verging eyes: the estimated camera angles follow
//    the encoder angles within 1 deg RMS.
// Each sequence is rendered once in memory and every variant processes the
// same frames. No alignment: the filters start at the first true pose.

#include <horopter/sim/simulator.hpp>
#include <horopter/sim/writer.hpp>
#include <horopter/slam.hpp>
#include <horopter/stereo/calibration.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace horopter::slam;
namespace fs = std::filesystem;

Pose pose_of(const Eigen::Isometry3d& T) {
  Pose p;
  p.R = T.rotation();
  p.t = T.translation();
  return p;
}

struct VariantRun {
  Variant variant;
  std::unique_ptr<StereoSlam> slam;
  std::vector<Pose> estimate;
  std::vector<double> pos_cov_trace;
  double max_motor_error = 0;
};

struct Sequence {
  std::vector<horopter::sim::FrameTruth> truth;
  std::vector<VariantRun> runs;
};

// Renders `scene` and runs one StereoSlam per variant on it (slam_run's settings).
Sequence run_scene(const std::string& scene, const std::vector<Variant>& variants) {
  horopter::sim::Simulator sim(horopter::sim::load_scene_file(scene));
  const auto& spec = sim.spec();
  const int li = spec.stereo_pair[0], ri = spec.stereo_pair[1];
  const fs::path cal_path = fs::path(testing::TempDir()) / "horopter_slam_integration_calib.yml";
  horopter::sim::write_stereo_calibration(cal_path.string(), horopter::sim::stereo_calibration(spec, li, ri));
  horopter::stereo::StereoCalibration cal = horopter::stereo::read_calibration(cal_path.string());
  fs::remove(cal_path);

  Sequence s;
  double prev_t = 0;
  for (long i = 0; i < spec.frames; ++i) {
    const horopter::sim::Frame f = sim.render(i);
    s.truth.push_back(f.truth);
    const Pose head_T_left = pose_of(f.truth.head_T_cam[static_cast<std::size_t>(li)]);
    const Pose head_T_right = pose_of(f.truth.head_T_cam[static_cast<std::size_t>(ri)]);
    if (i == 0) {
      horopter::stereo::resolve_image_size(cal, f.views[static_cast<std::size_t>(li)].image.size());
      HeadState h0;
      h0.t = f.truth.world_T_head.translation();
      const Eigen::Quaterniond q(f.truth.world_T_head.rotation());
      h0.q = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
      Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Zero();
      P0.diagonal() << Vec3::Constant(1e-8), Vec3::Constant(1e-8), Vec3::Constant(0.05 * 0.05),
          Vec3::Constant(0.05 * 0.05);
      for (Variant v : variants) {
        FilterOptions fo;
        fo.variant = v;
        fo.max_failures = 1000000;  // the front end's policy decides
        fo.image_border = 6;
        VariantRun r;
        r.variant = v;
        r.slam = std::make_unique<StereoSlam>(cal, fo, FrontEndOptions{}, h0, P0);
        s.runs.push_back(std::move(r));
      }
    }
    const double dt = i == 0 ? 0.0 : f.truth.t - prev_t;
    prev_t = f.truth.t;
    for (VariantRun& r : s.runs) {
      r.slam->process(f.views[static_cast<std::size_t>(li)].image, f.views[static_cast<std::size_t>(ri)].image, dt,
                      head_T_left, head_T_right);
      r.estimate.push_back(r.slam->filter().world_T_head());
      r.pos_cov_trace.push_back(r.slam->filter().pose_covariance().bottomRightCorner<3, 3>().trace());
      r.max_motor_error = std::max(r.max_motor_error, r.slam->filter().motor_constraint_error());
    }
  }
  return s;
}

double ate_rmse(const Sequence& s, const VariantRun& r) {
  double sum = 0;
  for (std::size_t i = 0; i < s.truth.size(); ++i)
    sum += (r.estimate[i].t - s.truth[i].world_T_head.translation()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(s.truth.size()));
}

double path_length(const Sequence& s) {
  double len = 0;
  for (std::size_t i = 1; i < s.truth.size(); ++i)
    len += (s.truth[i].world_T_head.translation() - s.truth[i - 1].world_T_head.translation()).norm();
  return len;
}

const char* name_of(Variant v) {
  return v == Variant::ErrorState ? "error_state" : v == Variant::Quaternion ? "quaternion" : "motor";
}

}  // namespace

TEST(SlamIntegration, CorridorLoopAteAndLoopClosure) {
  const Sequence s = run_scene(HOROPTER_SCENE_DIR "/corridor_loop.json",
                               {Variant::ErrorState, Variant::Quaternion, Variant::Motor});
  ASSERT_GE(s.truth.size(), 600u);
  const double len = path_length(s);
  EXPECT_GT(len, 30.0);
  double ate[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const VariantRun& r = s.runs[k];
    ate[k] = ate_rmse(s, r);
    const auto imax = static_cast<std::size_t>(
        std::max_element(r.pos_cov_trace.begin(), r.pos_cov_trace.end()) - r.pos_cov_trace.begin());
    std::printf("[slam] corridor %s: ATE RMSE %.4f m = %.3f %% of %.2f m, final error %.4f m, position covariance "
                "trace max %.3g m^2 at frame %zu, final %.3g m^2, max |M M~ - 1| %.2g\n",
                name_of(r.variant), ate[k], 100 * ate[k] / len, len,
                (r.estimate.back().t - s.truth.back().world_T_head.translation()).norm(), r.pos_cov_trace[imax], imax,
                r.pos_cov_trace.back(), r.max_motor_error);
  }
  // Error-state filter: ATE <= 1 % of the path.
  EXPECT_LE(ate[0], 0.01 * len);
  // Loop closure: the trace peaks before the start's features come back into
  // view in the final turn and falls by more than 10x once they are matched.
  const VariantRun& es = s.runs[0];
  const auto imax = static_cast<std::size_t>(
      std::max_element(es.pos_cov_trace.begin(), es.pos_cov_trace.end()) - es.pos_cov_trace.begin());
  EXPECT_GT(imax, s.truth.size() / 2);
  EXPECT_LT(es.pos_cov_trace.back(), 0.1 * es.pos_cov_trace[imax]);
  // The loop closure is right, not only confident (before the consensus on
  // wide search regions, a wrong first match there ended runs 0.26 m off).
  EXPECT_LT((es.estimate.back().t - s.truth.back().world_T_head.translation()).norm(), 0.05);
  // Motor variant: constraint every frame, ATE within 10 % of the quaternion variant's or better.
  EXPECT_LE(s.runs[2].max_motor_error, 1e-12);
  EXPECT_LE(ate[2], 1.10 * ate[1]);
}

TEST(SlamIntegration, Fig9CameraAnglesFollowTheEncoders) {
  const Sequence s = run_scene(HOROPTER_SCENE_DIR "/fig9_tilt_vergence.json", {Variant::ErrorState});
  ASSERT_GE(s.truth.size(), 300u);
  // Head angles relative to the fixed base, base_R_head = Ry(pan) Rx(tilt)
  // (docs/sim.md), from the estimate against the encoder angles of the frame.
  const VariantRun& r = s.runs[0];
  const Eigen::Matrix3d world_R_base = s.truth[0].world_T_base.rotation();
  double e_pan = 0, e_tilt = 0;
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    ASSERT_LT(Eigen::AngleAxisd(world_R_base.transpose() * s.truth[i].world_T_base.rotation()).angle(), 1e-9);
    const Eigen::Matrix3d B = world_R_base.transpose() * r.estimate[i].R;
    const double tilt = std::atan2(-B(1, 2), B(1, 1)), pan = std::atan2(-B(2, 0), B(0, 0));
    e_pan += std::pow(pan - s.truth[i].joints.pan, 2);
    e_tilt += std::pow(tilt - s.truth[i].joints.tilt, 2);
  }
  const double n = static_cast<double>(s.truth.size());
  const double pan_rms = std::sqrt(e_pan / n) * 180 / M_PI, tilt_rms = std::sqrt(e_tilt / n) * 180 / M_PI;
  std::printf("[slam] fig9: camera angle error RMS pan %.3f deg, tilt %.3f deg over %zu frames\n", pan_rms, tilt_rms,
              s.truth.size());
  EXPECT_LE(pan_rms, 1.0);
  EXPECT_LE(tilt_rms, 1.0);
}

// The frame-mean criterion (mean over 300 frames of the 50-run NEES
// average within [5.5, 6.5]) for six blocks of 50 fixed seeds. The initial
// pose error is unobservable (gauge) and persists, so each block's frame mean
// inherits the average NEES of its 50 initial draws, whose spread is
// sqrt(2*6/50) = 0.49 around 6 for ANY filter: a consistent filter misses
// [5.5, 6.5] for about 30 % of seed blocks. What is asserted: in every block
// the filter stays within 0.5 of its initial draw (neither gains nor loses
// consistency), and over all 300 runs the frame mean is within [5.5, 6.5].
// (Simulated points, no images; here because it takes ~25 s in Release.)
#include "point_sim.hpp"

TEST(SlamIntegration, ErrorStateNeesOverSixSeedBlocks) {
  slamtest::SimConfig cfg;
  slamtest::SimConfig c0 = cfg;
  c0.frames = 1;
  c0.blackout_begin = 0;
  c0.blackout_end = 1;
  double pooled = 0, pooled_prior = 0;
  const unsigned blocks[] = {1000u, 2000u, 3000u, 4000u, 5000u, 6000u};
  for (unsigned s0 : blocks) {
    const slamtest::McSummary m = slamtest::monte_carlo(Variant::ErrorState, cfg, 50, s0);
    const double prior = slamtest::monte_carlo(Variant::ErrorState, c0, 50, s0).mean_nees[0];
    std::printf("[slam] NEES seeds %u-%u: frame mean %.3f, initial draw %.3f (%+.3f), frames in [%.2f, %.2f] %.1f %%\n",
                s0, s0 + 49, m.mean_of_mean_nees, prior, m.mean_of_mean_nees - prior, m.nees_lo, m.nees_hi,
                100 * m.frac_nees_in);
    EXPECT_NEAR(m.mean_of_mean_nees, prior, 0.5);
    EXPECT_GE(m.frac_nees_in, 0.80);
    pooled += m.mean_of_mean_nees / 6;
    pooled_prior += prior / 6;
  }
  std::printf("[slam] NEES over 300 runs: frame mean %.3f (initial draw %.3f)\n", pooled, pooled_prior);
  EXPECT_GE(pooled, 5.5);
  EXPECT_LE(pooled, 6.5);
}
