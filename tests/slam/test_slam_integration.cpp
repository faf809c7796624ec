// Integration tests (labels slam;integration): the image front end on rendered
// sim sequences, against the sim's exact ground truth.
//  - corridor loop (examples/sim/scenes/corridor_loop.json, 811 frames, 35.6 m):
//    ATE RMSE <= 1 % of the path for the error_state filter, the pose
//    covariance trace shrinks when the start's features are re-observed at
//    the end of the loop, the motor variant keeps |M M~ - 1| <= 1e-12 and its
//    ATE is within 10 % of the quaternion variant's;
//  - Fig. 9 head tilt with verging eyes: the estimated camera angles follow
//    the encoder angles within 1 deg RMS.
// Each sequence is rendered once in memory and every variant processes the
// same frames with the default options (SlamOptions{}, as slam_run); no
// alignment: the filters start at the first true pose.

#include "horopter/sim/simulator.hpp"
#include "horopter/slam.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim_slam.hpp"
#include "slam_point_sim.hpp"

namespace {

using namespace horopter::slam;

struct VariantRun {
  Variant variant;
  std::unique_ptr<StereoSlam> slam;
  RunLog log;
  [[nodiscard]] double trace(std::size_t i) const { return log.frames[i].pose_covariance.bottomRightCorner<3, 3>().trace(); }
  [[nodiscard]] std::size_t peak() const {
    std::size_t k = 0;
    for (std::size_t i = 0; i < log.frames.size(); ++i)
      if (trace(i) > trace(k)) k = i;
    return k;
  }
  [[nodiscard]] double max_motor_error() const {
    double m = 0;
    for (const FrameRecord& r : log.frames) m = std::max(m, r.motor_error);
    return m;
  }
};

struct Rendered {
  std::vector<TimedPose> truth;
  std::vector<JointSample> joints;
  std::vector<VariantRun> runs;
};

// Renders `scene` (its photo textures from the data cache, as sim_render
// does) and runs one StereoSlam per variant on it (the default options).
Rendered run_scene(const std::string& scene, const std::vector<Variant>& variants) {
  horopter::sim::SceneFileOptions so;
  so.data_cache = HOROPTER_DATA_CACHE;
  horopter::sim::SimulationSpec spec0 = horopter::sim::load_scene_file(scene, so);
  for (const std::string& w : spec0.warnings) {
    // A missing photo falls back to a procedural texture: another sequence.
    if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true")
      ADD_FAILURE() << "missing data (scripts/fetch-data.sh): " << w;
    else
      std::printf("[slam] note: %s\n", w.c_str());
  }
  horopter::sim::Simulator sim(std::move(spec0));
  const auto& spec = sim.spec();
  const int li = spec.stereo_pair[0], ri = spec.stereo_pair[1];
  const horopter::stereo::StereoCalibration cal =
      horopter::sim::stereo_calibration(spec, li, ri);
  Rendered s;
  double prev_t = 0;
  for (long i = 0; i < spec.frames; ++i) {
    const horopter::sim::Frame f = sim.render(i);
    const StereoFrame frame = sim_slam::stereo_frame_of(f, li, ri);
    s.truth.push_back(sim_slam::truth_of(f.truth));
    s.joints.push_back(sim_slam::joints_of(f.truth));
    if (i == 0)
      for (Variant v : variants) {
        SlamOptions o;
        o.filter.variant = v;
        s.runs.push_back({v, std::make_unique<StereoSlam>(cal, o, head_state_at(s.truth[0].world_T_head)), {}});
      }
    const double dt = i == 0 ? 0.0 : frame.time - prev_t;
    prev_t = frame.time;
    for (VariantRun& r : s.runs)
      r.log.add(*r.slam, frame.time, r.slam->process(frame.left, frame.right, dt, frame.head_T_left, frame.head_T_right));
  }
  return s;
}

}  // namespace

TEST(SlamIntegration, CorridorLoopAteAndLoopClosure) {
  const Rendered s = run_scene(HOROPTER_SIM_SCENES_DIR "/corridor_loop.json",
                               {Variant::ErrorState, Variant::Quaternion, Variant::Motor});
  ASSERT_GE(s.truth.size(), 600u);
  TrajectoryErrors e[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const VariantRun& r = s.runs[k];
    e[k] = evaluate_trajectory(r.log.trajectory, s.truth);
    std::printf("[slam] corridor %s: ATE RMSE %.4f m = %.3f %% of %.2f m (SE(3) %.4f m, Sim(3) %.4f m), final error "
                "%.4f m, RPE 1 m %.4f m / %.3f deg, position covariance trace max %.3g m^2 at frame %zu, final %.3g "
                "m^2, max |M M~ - 1| %.2g\n",
                to_string(r.variant), e[k].ate_rmse, 100 * e[k].ate_rmse / e[k].path_length, e[k].path_length,
                e[k].ate_se3_rmse, e[k].ate_sim3_rmse, e[k].final_position_error, e[k].rpe_1m.translation_rmse,
                e[k].rpe_1m.rotation_rmse_deg, r.trace(r.peak()), r.peak(), r.trace(r.log.frames.size() - 1),
                r.max_motor_error());
  }
  EXPECT_GT(e[0].path_length, 30.0);
  // Error-state filter: ATE <= 1 % of the path.
  EXPECT_LE(e[0].ate_rmse, 0.01 * e[0].path_length);
  // Loop closure: the trace peaks before the start's features come back into
  // view in the final turn and falls by more than 10x once they are matched.
  const VariantRun& es = s.runs[0];
  EXPECT_GT(es.peak(), s.truth.size() / 2);
  EXPECT_LT(es.trace(es.log.frames.size() - 1), 0.1 * es.trace(es.peak()));
  // The loop closure is right, not only confident (before the consensus on
  // wide search regions, a wrong first match there ended runs 0.26 m off).
  EXPECT_LT(e[0].final_position_error, 0.05);
  // Motor variant: constraint every frame, ATE within 10 % of the quaternion variant's or better.
  EXPECT_LE(s.runs[2].max_motor_error(), 1e-12);
  EXPECT_LE(e[2].ate_rmse, 1.10 * e[1].ate_rmse);
}

TEST(SlamIntegration, Fig9CameraAnglesFollowTheEncoders) {
  const Rendered s = run_scene(HOROPTER_SIM_SCENES_DIR "/fig9_tilt_vergence.json", {Variant::ErrorState});
  ASSERT_GE(s.truth.size(), 300u);
  // Head angles relative to the fixed base, base_R_head = Ry(pan) Rx(tilt)
  // (docs/sim.md), from the estimate against the encoder angles of the frame.
  double turn = 0;
  const auto a = compare_with_encoders(s.runs[0].log.trajectory, s.truth, s.joints, &turn);
  ASSERT_TRUE(a) << "the base turns by " << turn << " deg";
  std::printf("[slam] fig9: camera angle error RMS pan %.3f deg, tilt %.3f deg over %zu frames\n", a->pan_rms_deg,
              a->tilt_rms_deg, a->frames);
  EXPECT_LE(a->pan_rms_deg, 1.0);
  EXPECT_LE(a->tilt_rms_deg, 1.0);
}

// The frame-mean criterion (mean over 300 frames of the 50-run NEES average
// within [5.5, 6.5], docs/slam.md) for six blocks of 50 fixed seeds. The initial
// pose error is unobservable (gauge) and persists, so each block's frame mean
// inherits the average NEES of its 50 initial draws, whose spread is
// sqrt(2*6/50) = 0.49 around 6 for ANY filter: a consistent filter misses
// [5.5, 6.5] for about 30 % of seed blocks. What is asserted: in every block
// the filter stays within 0.5 of its initial draw (neither gains nor loses
// consistency), and over all 300 runs the frame mean is within [5.5, 6.5].
// (Simulated points, no images; here because it takes ~25 s in Release.)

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
