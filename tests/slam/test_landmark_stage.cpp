// The front end's landmark stage (StereoSlam with a LandmarkSensor;
// recognition/landmark_sensor.hpp): bad input (a missing or malformed
// cascade, options out of range, a landmark behind the head) and the stage's
// wiring on a synthetic sequence with exact truth — the textured
// fronto-parallel plane of test_stereo_slam.cpp seen by a translating
// parallel rig, and a sensor that returns noise-free observations of two
// world landmarks from the true pose: first sightings added once confirmed
// (the third sighting), re-sightings accepted; black frames with a jump of the head make it lost, the two
// landmarks relocalise it at the true pose and the features initialised while
// lost are removed.
#include "horopter/recognition/landmark_sensor.hpp"
#include "horopter/slam.hpp"
#include "slam/plane_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

using namespace horopter::slam;
namespace recognition = horopter::recognition;

namespace {

using namespace horopter::test_support::plane_scene;

/// Noise-free observations of world landmarks (centre, normal) from the true
/// head position (identity rotation: head frame = world axes), plus optional
/// extra observations returned as they are (e.g. one behind the head).
struct TruthSensor final : LandmarkSensor {
  std::vector<std::pair<Vec3, Vec3>> world;  // centre, normal
  std::vector<LandmarkObservation> extra;
  Vec3 head = Vec3::Zero();
  int calls = 0;
  LandmarkSensing sense(const cv::Mat&, const cv::Mat&, const horopter::camera::Rigd&) override {
    ++calls;
    LandmarkSensing s;
    for (const auto& [c, n] : world) {
      LandmarkObservation z;
      z.label = "poster";
      z.centre = c - head;
      z.normal = n;
      z.covariance = Mat6::Identity() * 1e-4;
      s.observations.push_back(z);
    }
    for (const auto& z : extra) s.observations.push_back(z);
    s.detections = s.pairs = static_cast<int>(s.observations.size());
    return s;
  }
};

LandmarkObservation behind_the_head() {
  LandmarkObservation z;
  z.label = "poster";
  z.centre = Vec3(0.2, 0, -1.5);
  z.normal = Vec3::UnitZ();
  z.covariance = Mat6::Identity() * 1e-4;
  return z;
}

SlamOptions options() {
  SlamOptions o;
  o.filter.sigma_accel = 0.5;
  o.filter.sigma_alpha = 0.5;
  return o;
}

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("horopter_lmk_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(SlamLandmarkStage, MissingOrMalformedCascadeIsAnErrorAtConstruction) {
  SlamOptions o = options();
  o.front_end.landmarks.cascade = "/nonexistent/horopter_no_such_cascade.xml";
  EXPECT_THROW((void)recognition::make_stereo_slam(parallel_calibration(), o), horopter::IoError);
  o.front_end.landmarks.cascade = "horopter_no_such_cascade_name";
  EXPECT_THROW((void)recognition::make_stereo_slam(parallel_calibration(), o), horopter::IoError);
  const auto bad = temp_file("malformed.xml", "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>BOOST");
  o.front_end.landmarks.cascade = bad.string();
  EXPECT_THROW((void)recognition::make_stereo_slam(parallel_calibration(), o), horopter::IoError);
  const auto empty = temp_file("empty.xml", "");
  o.front_end.landmarks.cascade = empty.string();
  EXPECT_THROW((void)recognition::make_stereo_slam(parallel_calibration(), o), horopter::IoError);
  std::filesystem::remove(bad);
  std::filesystem::remove(empty);
  // The slam module alone loads no cascade: a cascade without a sensor is refused.
  o.front_end.landmarks.cascade = "poster_long_tour";
  try {
    StereoSlam s(parallel_calibration(), o);
    ADD_FAILURE() << "no error";
  } catch (const horopter::InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("make_stereo_slam"), std::string::npos) << e.what();
  }
  EXPECT_THROW(StereoSlam(parallel_calibration(), o, {}, o.initial.covariance(), nullptr), horopter::InvalidArgument);
  // The committed cascade loads by name; the label defaults to its name.
  const auto slam = recognition::make_stereo_slam(parallel_calibration(), o);
  EXPECT_TRUE(slam->has_landmark_stage());
  recognition::CascadeLandmarkSensor sensor(o.front_end.landmarks);
  EXPECT_EQ(sensor.label(), "poster_long_tour");
  // No cascade: a plain front end.
  EXPECT_FALSE(recognition::make_stereo_slam(parallel_calibration(), options())->has_landmark_stage());
}

TEST(SlamLandmarkStage, OptionsOutOfRangeAreNamedAndTheFileRoundTrips) {
  const auto refused = [](auto edit, const std::string& key) {
    SlamOptions o;
    edit(o.front_end.landmarks);
    try {
      validate(o);
      ADD_FAILURE() << key << ": no error";
    } catch (const horopter::InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("landmarks: LandmarkStageOptions: " + key), std::string::npos) << e.what();
    }
  };
  refused([](LandmarkStageOptions& l) { l.every = 0; }, "every");
  refused([](LandmarkStageOptions& l) { l.scale_factor = 1.0; }, "scale_factor");
  refused([](LandmarkStageOptions& l) { l.min_size_px = -1; }, "min_size_px");
  refused([](LandmarkStageOptions& l) { l.max_object_size = 0.1; }, "max_object_size");
  refused([](LandmarkStageOptions& l) { l.box_inset = 0.5; }, "box_inset");
  refused([](LandmarkStageOptions& l) { l.min_points = 2; }, "min_points");
  refused([](LandmarkStageOptions& l) { l.lost_after = 0; }, "lost_after");
  refused([](LandmarkStageOptions& l) { l.confirm_sightings = 0; }, "confirm_sightings");
  refused([](LandmarkStageOptions& l) { l.centre_sigma_fraction = -0.1; }, "centre_sigma_fraction");
  refused([](LandmarkStageOptions& l) { l.relocalise_min_landmarks = 1; }, "relocalise_min_landmarks");
  refused([](LandmarkStageOptions& l) { l.fix_sigma_position = std::nan(""); }, "fix_sigma_position");
  refused([](LandmarkStageOptions& l) { l.label = "a\nb"; }, "label");
  SlamOptions o;
  o.front_end.landmarks.cascade = "poster_long_tour";
  o.front_end.landmarks.every = 3;
  o.front_end.landmarks.min_object_size = 0.5;
  const SlamOptions back = slam_options_from_json(to_json(o));
  EXPECT_EQ(back.front_end.landmarks.cascade, "poster_long_tour");
  EXPECT_EQ(back.front_end.landmarks.every, 3);
  EXPECT_EQ(back.front_end.landmarks.min_object_size, 0.5);
  EXPECT_EQ(to_json(back), to_json(o));
  EXPECT_THROW((void)slam_options_from_json(R"({"front_end": {"landmarks": {"evry": 2}}})"), horopter::InvalidArgument);
  EXPECT_THROW((void)slam_options_from_json(R"({"front_end": {"landmarks": {"every": 0}}})"), horopter::InvalidArgument);
}

TEST(SlamLandmarkStage, LandmarkBehindTheHeadIsRejectedAndTheFilterUnchanged) {
  const cv::Mat tex = texture();
  auto sensor = std::make_shared<TruthSensor>();
  sensor->extra.push_back(behind_the_head());
  const SlamOptions o = options();
  HeadState h0;
  h0.v = Vec3(0.3, 0, 0);
  StereoSlam with(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
  StereoSlam without(parallel_calibration(), o, h0);
  for (int k = 0; k < 5; ++k) {
    const double tx = 0.3 * 0.05 * k;
    const FrontEndReport a = with.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), 0.05);
    (void)without.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), 0.05);
    EXPECT_TRUE(a.landmarks.ran);
    EXPECT_EQ(a.landmarks.invalid, 1);
    EXPECT_TRUE(a.landmarks.observations.empty());
    EXPECT_FALSE(a.landmarks.updated);
    // The filter is exactly the one without a landmark stage.
    EXPECT_EQ(with.filter().landmark_count(), 0);
    ASSERT_EQ(with.filter().state_dim(), without.filter().state_dim());
    EXPECT_EQ((with.filter().covariance() - without.filter().covariance()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((with.filter().head_parameters() - without.filter().head_parameters()).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_EQ(sensor->calls, 5);
}

TEST(SlamLandmarkStage, SightingsUpdateAndAKidnappedHeadIsRelocalised) {
  const cv::Mat tex = texture();
  auto sensor = std::make_shared<TruthSensor>();
  // Two posters 1 m apart, facing the head, behind the textured plane's edge.
  sensor->world = {{Vec3(-0.5, -0.3, 2.4), -Vec3::UnitZ()}, {Vec3(0.6, 0.2, 2.3), Vec3(0.3, 0, -1).normalized()}};
  SlamOptions o = options();
  o.front_end.landmarks.every = 2;
  HeadState h0;
  h0.v = Vec3(0.3, 0, 0);
  StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
  const double dt = 0.05;
  int accepted = 0;
  for (int k = 0; k < 20; ++k) {
    const double tx = 0.3 * dt * k;
    sensor->head = Vec3(tx, 0, 0);
    const FrontEndReport r = slam.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), dt);
    EXPECT_EQ(r.landmarks.ran, k % 2 == 0) << "frame " << k;
    EXPECT_FALSE(r.landmarks.lost);
    // First sightings wait for confirm_sightings (3) sightings: frames 0, 2 and 4.
    if (r.landmarks.ran) {
      EXPECT_EQ(r.landmarks.update.added, k == 4 ? 2 : 0) << "frame " << k;
      EXPECT_EQ(r.landmarks.tentative, k < 4 ? 2 : 0) << "frame " << k;
      accepted += r.landmarks.update.accepted;
    }
  }
  EXPECT_EQ(slam.filter().landmark_count(), 2);
  EXPECT_EQ(accepted, 14);  // frames 6, 8, ..., 18
  const int features = slam.filter().feature_count();
  // Kidnap: black frames, the head carried 0.4 m on and 0.1 m up.
  const Vec3 jumped(0.3 * dt * 20 + 0.4, -0.1, 0);
  sensor->head = jumped;
  const cv::Mat black = cv::Mat::zeros(480, 640, CV_8U);
  int lost_at = -1, fixed_at = -1;
  for (int k = 0; k < 6; ++k) {
    const FrontEndReport r = slam.process(black, black, dt);
    EXPECT_EQ(r.landmarks.update.added, 0) << "no first sighting while starved";
    if (r.landmarks.lost && lost_at < 0) lost_at = k;
    if (r.landmarks.relocalised) {
      fixed_at = k;
      ASSERT_TRUE(r.landmarks.fix);
      EXPECT_EQ(r.landmarks.fix->matched, 2);
      // The map's landmarks carry the filter's error when they were first seen (about a millimetre here).
      EXPECT_NEAR((translation_of(r.landmarks.fix->world_T_head) - jumped).norm(), 0.0, 0.005);
      EXPECT_EQ(r.landmarks.update.accepted, 2);
      break;
    }
  }
  EXPECT_EQ(lost_at, o.front_end.landmarks.lost_after - 1);
  EXPECT_EQ(fixed_at, lost_at);
  EXPECT_FALSE(slam.lost());
  EXPECT_LE(slam.filter().feature_count(), features);  // nothing initialised in the dark stayed
  EXPECT_NEAR((translation_of(slam.filter().world_T_head()) - jumped).norm(), 0.0, 0.01);
  EXPECT_EQ(slam.filter().landmark_count(), 2);
}

TEST(SlamLandmarkStage, BlackFramesWithoutAJumpRegainTrackingOnTheMapsFeatures) {
  const cv::Mat tex = texture();
  auto sensor = std::make_shared<TruthSensor>();  // sees no landmark: no fix is possible
  const SlamOptions o = options();
  HeadState h0;
  h0.v = Vec3(0.3, 0, 0);
  StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
  const double dt = 0.05;
  const cv::Mat black = cv::Mat::zeros(480, 640, CV_8U);
  int lost_frames = 0, regained_at = -1;
  for (int k = 0; k < 30; ++k) {
    const double tx = 0.3 * dt * k;
    const bool dark = k >= 10 && k < 14;
    const FrontEndReport r =
        dark ? slam.process(black, black, dt) : slam.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), dt);
    lost_frames += r.landmarks.lost ? 1 : 0;
    if (r.landmarks.regained) {
      EXPECT_GE(k, 14);
      if (regained_at < 0) regained_at = k;
    }
  }
  EXPECT_EQ(lost_frames, 2);  // frames 12 and 13 (lost_after = 3 starved frames)
  EXPECT_EQ(regained_at, 14);
  EXPECT_FALSE(slam.lost());
  EXPECT_NEAR((translation_of(slam.filter().world_T_head()) - Vec3(0.3 * dt * 29, 0, 0)).norm(), 0.0, 0.03);
}

namespace {

/// `frames` frames of the synthetic sequence (the head translating along x
/// at 0.3 m/s from x0), the sensor on every frame; returns the landmarks added.
int run_frames(StereoSlam& slam, TruthSensor& sensor, const cv::Mat& tex, int first, int frames,
               const std::vector<std::pair<Vec3, Vec3>>& world) {
  const double dt = 0.05;
  int added = 0;
  sensor.world = world;
  for (int k = first; k < first + frames; ++k) {
    const double tx = 0.3 * dt * k;
    sensor.head = Vec3(tx, 0, 0);
    const FrontEndReport r = slam.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), dt);
    added += r.landmarks.update.added;
  }
  return added;
}

}  // namespace

// A poster seen obliquely is boxed on part of it: the observed centre jumps
// by a quarter of its height between two places (0.34 m apart here, each
// sighting with a 1 cm covariance), each far beyond the other's gate. The
// sightings of the second place are confirmed like a new poster's; they must
// not become a second landmark on top of the first (min_landmark_separation).
TEST(SlamLandmarkStage, ShiftedBoxesOfOneMappedPosterAddNoSecondLandmark) {
  const cv::Mat tex = texture();
  const Vec3 centre(0.1, 0.0, 2.4), n = -Vec3::UnitZ();
  const Vec3 up(0, -0.17, 0);  // the head frame's y points down: -y is up
  for (const double separation : {0.5, 0.0}) {
    auto sensor = std::make_shared<TruthSensor>();
    SlamOptions o = options();
    o.front_end.landmarks.min_landmark_separation = separation;
    HeadState h0;
    h0.v = Vec3(0.3, 0, 0);
    StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
    // the upper part boxed on frames 0-5, the lower part on frames 6-11
    EXPECT_EQ(run_frames(slam, *sensor, tex, 0, 6, {{centre + up, n}}), 1);
    const int second = run_frames(slam, *sensor, tex, 6, 6, {{centre - up, n}});
    if (separation > 0) {
      EXPECT_EQ(second, 0);
      ASSERT_EQ(slam.filter().landmark_count(), 1);
      EXPECT_NEAR((slam.filter().landmarks()[0].centre - (centre + up)).norm(), 0.0, 0.01);
    } else {  // the check off: what the stage did before it (the demo mapped one poster twice)
      EXPECT_EQ(second, 1);
      EXPECT_EQ(slam.filter().landmark_count(), 2);
    }
  }
  // Two posters 0.6 m apart on one wall stay two landmarks.
  auto sensor = std::make_shared<TruthSensor>();
  const SlamOptions o = options();
  HeadState h0;
  h0.v = Vec3(0.3, 0, 0);
  StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
  EXPECT_EQ(run_frames(slam, *sensor, tex, 0, 6, {{centre, n}, {centre + Vec3(0.6, 0, 0), n}}), 2);
  EXPECT_EQ(slam.filter().landmark_count(), 2);
}

// Two posters on one wall (parallel normals) fit both assignments exactly:
// the second is the head turned 180 degrees about the normal (upside down).
// With the upright prior (relocalise_max_tilt_deg, the head's up at the start)
// the kidnapped head is relocalised at its true pose; without it the fix is
// ambiguous and refused, and the head stays lost.
TEST(SlamLandmarkStage, TwoPostersOnOneWallRelocaliseAnUprightHead) {
  const cv::Mat tex = texture();
  const Vec3 n = -Vec3::UnitZ();
  const std::vector<std::pair<Vec3, Vec3>> wall = {{Vec3(-0.5, -0.3, 2.4), n}, {Vec3(0.6, 0.1, 2.4), n}};
  for (const double tilt_deg : {30.0, 0.0}) {
    auto sensor = std::make_shared<TruthSensor>();
    SlamOptions o = options();
    o.front_end.landmarks.relocalise_max_tilt_deg = tilt_deg;
    HeadState h0;
    h0.v = Vec3(0.3, 0, 0);
    StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
    EXPECT_EQ(run_frames(slam, *sensor, tex, 0, 20, wall), 2);
    const Vec3 jumped(0.3 * 0.05 * 20 + 0.4, -0.1, 0);
    sensor->head = jumped;
    const cv::Mat black = cv::Mat::zeros(480, 640, CV_8U);
    int fixed_at = -1;
    bool ambiguous = false;
    for (int k = 0; k < 6 && fixed_at < 0; ++k) {
      const FrontEndReport r = slam.process(black, black, 0.05);
      if (r.landmarks.fix) ambiguous = ambiguous || r.landmarks.fix->ambiguous;
      if (r.landmarks.relocalised) fixed_at = k;
    }
    if (tilt_deg > 0) {
      EXPECT_EQ(fixed_at, o.front_end.landmarks.lost_after - 1);
      EXPECT_FALSE(ambiguous);
      EXPECT_FALSE(slam.lost());
      EXPECT_NEAR((translation_of(slam.filter().world_T_head()) - jumped).norm(), 0.0, 0.01);
    } else {
      EXPECT_EQ(fixed_at, -1);
      EXPECT_TRUE(ambiguous);
      EXPECT_TRUE(slam.lost());
    }
  }
}

// A false detection on a corner (floor and wall) repeats in place with a
// normal that wanders from sighting to sighting (8 degrees each here, less
// than confirm_angle_deg = 15 between neighbours, 16 over three). Every
// sighting is compared with the tentative landmark's first: no landmark.
// Comparing each with the one before (the stage before) confirmed it on the third.
TEST(SlamLandmarkStage, AWanderingFalseDetectionIsNotConfirmed) {
  const cv::Mat tex = texture();
  auto sensor = std::make_shared<TruthSensor>();
  const SlamOptions o = options();
  HeadState h0;
  h0.v = Vec3(0.3, 0, 0);
  StereoSlam slam(parallel_calibration(), o, h0, o.initial.covariance(), sensor);
  const Vec3 centre(0.1, 0.3, 2.4);
  constexpr double kStep = 8.0 * 3.14159265358979323846 / 180.0;
  int added = 0;
  for (int k = 0; k < 6; ++k) {
    const Vec3 n(std::sin(k * kStep), 0, -std::cos(k * kStep));
    added += run_frames(slam, *sensor, tex, k, 1, {{centre, n}});
  }
  EXPECT_EQ(added, 0);
  EXPECT_EQ(slam.filter().landmark_count(), 0);
  // The same place with a steady normal is confirmed on the third sighting.
  int steady = 0;
  for (int k = 6; k < 9; ++k) steady += run_frames(slam, *sensor, tex, k, 1, {{centre + Vec3(1.0, 0, 0), -Vec3::UnitZ()}});
  EXPECT_EQ(steady, 1);
}
