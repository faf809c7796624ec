// The real-time pipeline (apps/realtime) on the demo scene's extended tour:
// the predicted-region landmark pass against the full pass on the same
// rendered frames, the pipeline on 60 frames, the subcommand's files and its
// bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "horopter/recognition/landmark_sensor.hpp"
#include "horopter/sim/simulator.hpp"
#include "pipeline.hpp"
#include "sim_slam.hpp"

namespace {

using namespace horopter;
namespace fs = std::filesystem;

const std::string& scene_text() {
  static const std::string t = demo::embedded_scene_text();
  return t;
}

/// The pixel of a head-frame point in the left camera's matrix (no distortion).
Eigen::Vector2d pixel_of(const camera::Rigd& rig, const Eigen::Vector3d& head) {
  const Eigen::Vector3d c = slam::apply(rig.left().head_T_camera.inverse(), head);
  const auto& m = rig.left().model;
  return {m.fx() * c.x() / c.z() + m.cx(), m.fy() * c.y() / c.z() + m.cy()};
}

double nearest(const slam::LandmarkObservation& z, const std::vector<slam::LandmarkObservation>& in) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : in) d = std::min(d, (o.centre - z.centre).norm());
  return d;
}
bool near_any(const slam::LandmarkObservation& z, const std::vector<slam::LandmarkObservation>& in, double d) {
  return nearest(z, in) <= d;
}

// On the tour's first 120 frames, a StereoSlam with the full pass on every
// frame; on each frame, before it, the regions it predicts and the sensor's
// region pass there, against its full pass on the same pair. Not the same
// result: the cascade's window grid and image pyramid start at the region's
// corner, and the region searches only the predicted box sizes, so a
// detection's box (and with it the 3D landmark made from the Canny points
// inside it) differs, or a detection is missed, or one is found that the
// full pass missed. Counted as the same poster: centres within 0.2 m (the
// stage's confirm_distance). Measured (2026-12-25): 106 full-pass landmarks
// in predicted regions, 71 of them (67 %) found by the region pass.
TEST(RealtimeRegions, RegionPassAgainstFullPass) {
  const sim::SimulationSpec tour = realtime::extended_tour(scene_text(), "embedded demo scene", 31.5);
  ASSERT_EQ(tour.frames, 631);
  slam::SlamOptions so = realtime::slam_options({});
  so.front_end.landmarks.every = 1;
  so.front_end.landmarks.predicted = false;
  so.front_end.landmarks.concurrent = false;
  auto sensor = std::make_shared<recognition::CascadeLandmarkSensor>(so.front_end.landmarks);
  const stereo::StereoCalibration cal = sim::stereo_calibration(tour, tour.stereo_pair[0], tour.stereo_pair[1]);
  sim::Simulator sim(tour);
  std::unique_ptr<slam::StereoSlam> slam;
  constexpr double kSame = 0.2;  // m: one poster (the stage's confirm_distance)
  int full_total = 0, predicted_full = 0, matched = 0, region_total = 0, extra = 0, frames_with_regions = 0;
  long region_px = 0, image_px = 0;
  double prev_t = 0;
  for (long i = 0; i < 120; ++i) {
    const sim::Frame fr = sim.render(i);
    const slam::StereoFrame f = sim_slam::stereo_frame_of(fr, tour.stereo_pair[0], tour.stereo_pair[1]);
    if (!slam)
      slam = std::make_unique<slam::StereoSlam>(cal, so, slam::head_state_at(sim_slam::pose_of(fr.truth.world_T_head)),
                                                so.initial.covariance(), sensor);
    const double dt = i == 0 ? 0.0 : f.time - prev_t;
    prev_t = f.time;
    camera::Rigd rig = slam::filter_rig(cal);
    const std::vector<cga::Motord> poses{*f.head_T_left, *f.head_T_right};
    rig.set_head_T_cameras(poses);
    const std::vector<slam::LandmarkRegion> regions = slam->predicted_regions(rig, dt);
    if (!regions.empty()) {
      ++frames_with_regions;
      const slam::LandmarkSensing full = sensor->sense(f.left, f.right, rig);
      const slam::LandmarkSensing reg = sensor->sense_regions(f.left, f.right, rig, regions);
      for (const auto& r : regions) region_px += r.box.area();
      image_px += 640L * 480L;
      full_total += static_cast<int>(full.observations.size());
      region_total += static_cast<int>(reg.observations.size());
      for (const auto& z : full.observations) {
        const Eigen::Vector2d p = pixel_of(rig, z.centre);
        bool inside = false;
        for (const auto& r : regions) inside = inside || r.box.contains(cv::Point(int(p.x()), int(p.y())));
        if (!inside) continue;
        ++predicted_full;
        matched += near_any(z, reg.observations, kSame) ? 1 : 0;
      }
      for (const auto& z : reg.observations) extra += near_any(z, full.observations, kSame) ? 0 : 1;
    }
    (void)slam->process(f.left, f.right, dt, f.head_T_left, f.head_T_right);
  }
  std::printf("[realtime] frames with predicted regions %d of 120; full-pass landmarks %d, of them in a predicted region "
              "%d, found by the region pass %d; region-pass landmarks %d, not found by the full pass %d; regions cover "
              "%.1f %% of the image on those frames\n",
              frames_with_regions, full_total, predicted_full, matched, region_total, extra,
              100.0 * static_cast<double>(region_px) / static_cast<double>(std::max(1L, image_px)));
  EXPECT_GE(frames_with_regions, 110);
  EXPECT_GE(predicted_full, 100);
  EXPECT_GE(matched, 65);
  EXPECT_LE(matched, predicted_full);
  EXPECT_LE(extra, region_total);
}

// Regions are where the landmark is: a map with one landmark ahead of the
// head gives one region around its projection, with box sizes around
// f h / z; a landmark far outside the view or seen from its back gives none.
TEST(RealtimeRegions, RegionGeometry) {
  const sim::SimulationSpec tour = realtime::extended_tour(scene_text(), "embedded demo scene", 1.0);
  const stereo::StereoCalibration cal = sim::stereo_calibration(tour, tour.stereo_pair[0], tour.stereo_pair[1]);
  slam::SlamOptions so;
  so.front_end.landmarks.predicted = true;
  struct NoSensor final : slam::LandmarkSensor {
    slam::LandmarkSensing sense(const cv::Mat&, const cv::Mat&, const camera::Rigd&) override { return {}; }
  };
  slam::StereoSlam s(cal, so, {}, so.initial.covariance(), std::make_shared<NoSensor>());
  const camera::Rigd rig = slam::filter_rig(cal);
  // A landmark 5 m ahead of the left camera, facing it (normal toward the head).
  const Eigen::Vector3d c_left(0.2, -0.1, 5.0);
  const Eigen::Vector3d c_head = slam::apply(rig.left().head_T_camera, c_left);
  const Eigen::Vector3d n_head = slam::rotation_of(rig.left().head_T_camera) * Eigen::Vector3d(0, 0, -1);
  slam::LandmarkObservation z;
  z.label = "poster_long_tour";
  z.centre = c_head;
  z.normal = n_head;
  z.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-4;
  ASSERT_TRUE(s.filter().add_landmark(z).has_value());
  const auto regions = s.predicted_regions(rig, 0.0);
  ASSERT_EQ(regions.size(), 1u);
  const auto& m = rig.left().model;
  const double u = m.fx() * 0.2 / 5.0 + m.cx(), v = m.fy() * -0.1 / 5.0 + m.cy();
  const double size = m.fy() * so.front_end.landmarks.region_object_size / 5.0;  // 120 px
  const double half = 0.5 * size * so.front_end.landmarks.region_size_tolerance + so.front_end.landmarks.region_margin_px;
  EXPECT_NEAR(regions[0].box.x, std::floor(u - half), 1.0);
  EXPECT_NEAR(regions[0].box.y, std::floor(v - half), 1.0);
  EXPECT_NEAR(regions[0].box.width, 2 * half, 2.0);
  EXPECT_EQ(regions[0].min_size_px, int(std::floor(size / 2.0)));
  EXPECT_EQ(regions[0].max_size_px, int(std::ceil(size * 2.0)));
  // The same landmark seen from its back: no region.
  slam::StereoSlam back(cal, so, {}, so.initial.covariance(), std::make_shared<NoSensor>());
  z.normal = -n_head;
  ASSERT_TRUE(back.filter().add_landmark(z).has_value());
  EXPECT_TRUE(back.predicted_regions(rig, 0.0).empty());
  // Far outside the view (15 m to the side at 5 m depth): none.
  slam::StereoSlam aside(cal, so, {}, so.initial.covariance(), std::make_shared<NoSensor>());
  z.centre = slam::apply(rig.left().head_T_camera, Eigen::Vector3d(15.0, -0.1, 5.0));
  z.normal = n_head;
  ASSERT_TRUE(aside.filter().add_landmark(z).has_value());
  EXPECT_TRUE(aside.predicted_regions(rig, 0.0).empty());
}

// The pipeline on the tour's first 60 frames: the trajectory within 5 cm
// (ATE) of the truth, every stage timed on the frames it ran at its rate.
TEST(RealtimePipeline, SixtyFrames) {
  const demo::DemoScene scene = demo::load_demo_scene(scene_text(), "embedded demo scene");
  const sim::SimulationSpec tour = realtime::extended_tour(scene_text(), "embedded demo scene", 31.5);
  const realtime::Sequence seq = realtime::render_sequence(tour, scene, 60, {});
  ASSERT_EQ(seq.frames.size(), 60u);
  ASSERT_EQ(seq.frames.front().left.cols, 640);
  ASSERT_EQ(seq.frames.front().left.rows, 480);
  const realtime::Recognition rec = realtime::train_recognition(scene);
  realtime::Options o;  // k = 10, predicted regions, two threads, recognition every 5th
  const slam::SlamOptions so = realtime::slam_options(o);
  const realtime::Result r =
      realtime::run_pipeline(seq, rec, scene, o, std::make_shared<recognition::CascadeLandmarkSensor>(so.front_end.landmarks));
  ASSERT_EQ(r.frames.size(), 60u);
  std::printf("[realtime] 60 frames: ATE %.4f m, %.1f frames/s, landmarks %d, updates %ld, recognised %d (%d as %s)\n",
              r.errors.ate_rmse, r.fps(), r.landmarks_in_map, r.landmark_updates, r.recognised, r.correct, r.target.c_str());
  EXPECT_LT(r.errors.ate_rmse, 0.05);
  int full = 0, regions = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const auto& f = r.frames[i];
    EXPECT_GT(f.frame, 0) << i;
    EXPECT_GT(f.slam, 0) << i;
    EXPECT_GT(f.ekf, 0) << i;
    EXPECT_GT(f.gaze, 0) << i;  // every frame
    EXPECT_GE(f.frame, f.slam) << i;
    EXPECT_EQ(f.full, i % 10 == 0) << i;  // the full pass on every 10th frame, only there
    if (f.full || f.regions) {
      EXPECT_GT(f.landmarks, 0) << i;
    }
    if (i % 5 != 0) {
      EXPECT_EQ(f.recognition, 0) << i;
    }
    full += f.full ? 1 : 0;
    regions += f.regions ? 1 : 0;
  }
  EXPECT_EQ(full, 6);
  EXPECT_GT(regions, 30);
  EXPECT_GE(r.landmarks_in_map, 1);
  // Frames 0, 5, ..., 55: the ball's window on 10 of those 12 frames (no
  // window on the other two: the tracker's ellipse outside the narrow view),
  // 9 of them classified as the ball.
  EXPECT_GE(r.recognised, 10);
  EXPECT_LE(r.recognised, 12);
  EXPECT_GE(r.correct, 9);
  EXPECT_TRUE(std::isfinite(r.fps()) && r.fps() > 0);
}

#if defined(HOROPTER_PROGRAM)
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("horopter_realtime_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(HOROPTER_PROGRAM) + " realtime " + args + " > " + log.string() + " 2>&1";
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

TEST(RealtimeProgram, WritesItsFiles) {
  const fs::path d = scratch("run");
  ASSERT_EQ(run("--quiet --frames 20 --out " + (d / "out").string(), d / "log.txt"), 0) << slurp(d / "log.txt");
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "out" / "realtime.json"));
  EXPECT_EQ(j.at("frames").get<int>(), 20);
  EXPECT_EQ(j.at("width").get<int>(), 640);
  EXPECT_EQ(j.at("discovery_every").get<int>(), 10);
  EXPECT_EQ(j.at("full_passes").get<int>(), 2);
  EXPECT_GT(j.at("fps").get<double>(), 0);
  EXPECT_GT(j.at("stages").at("EKF (predict, search, update)").at("ms_per_frame").get<double>(), 0);
  std::istringstream csv(slurp(d / "out" / "frames.csv"));
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 21);
  EXPECT_NE(slurp(d / "log.txt").find("frames/s"), std::string::npos);
  fs::remove_all(d);
}

TEST(RealtimeProgram, BadInput) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "full" / ".." / "keep.txt") << "x";
  fs::create_directories(d / "busy");
  std::ofstream(d / "busy" / "old.txt") << "keep";
  EXPECT_EQ(run("--frames 5 --out " + (d / "busy").string(), d / "log1.txt"), 1);
  EXPECT_NE(slurp(d / "log1.txt").find("the output folder is not empty (give --overwrite"), std::string::npos)
      << slurp(d / "log1.txt");
  EXPECT_EQ(slurp(d / "busy" / "old.txt"), "keep");  // nothing lost
  EXPECT_EQ(run("--frames 5 --scene " + (d / "missing.json").string(), d / "log2.txt"), 1);
  EXPECT_NE(slurp(d / "log2.txt").find("missing.json"), std::string::npos) << slurp(d / "log2.txt");
  EXPECT_NE(run("--frames 1000", d / "log3.txt"), 0);
  EXPECT_NE(slurp(d / "log3.txt").find("--frames"), std::string::npos) << slurp(d / "log3.txt");
  std::ofstream(d / "bad.json") << "{ not json";
  EXPECT_EQ(run("--frames 5 --scene " + (d / "bad.json").string(), d / "log4.txt"), 1);
  EXPECT_NE(slurp(d / "log4.txt").find("error"), std::string::npos) << slurp(d / "log4.txt");
  fs::remove_all(d);
}
#endif

}  // namespace
