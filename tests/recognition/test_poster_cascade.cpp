// The poster cascade (data/cascades/poster_long_tour.xml, trained from the
// long tour's poster textures alone by scripts/train-poster-cascade.sh) on
// held-out frames of the long tour rendered here from the scene file: frames
// 20, 60, 100, ... (the training's poster-free renders are frames 0, 40, 80,
// ... and 10, 30, 50, ...), (a) the cascade alone on both cameras' raw
// (distorted) images as the sim writes them, (b) the stereo detector
// (detect_stereo) on the undistorted pair, truth boxes then the posters'
// corners projected by the undistorted pinhole.
// Truth: the sim's landmark boxes. A poster counts for recall when it is seen
// within 45 degrees of its normal (the angle between the poster's normal and
// the ray from the camera centre to the poster centre), its box is larger
// than 40 px on its shorter side and at least 90 % of it is visible. A
// detection finds a poster when their boxes overlap with IoU >= 0.3; a
// detection that overlaps no poster box (any poster with any visible part) at
// IoU >= 0.3 is a false positive.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "horopter/recognition/detector.hpp"
#include "horopter/sim/scene_file.hpp"
#include "horopter/sim/simulator.hpp"

namespace {

using namespace horopter;

double iou(const cv::Rect2d& a, const cv::Rect2d& b) {
  const double i = (a & b).area();
  const double u = a.area() + b.area() - i;
  return u > 0 ? i / u : 0.0;
}

cv::Rect2d box_of(const sim::LandmarkBox& l) { return {l.x_min, l.y_min, l.x_max - l.x_min, l.y_max - l.y_min}; }

// Bounds (docs/results.md, "Poster cascade on the long tour"). The targets
// are recall >= 0.95 and <= 1 false positive per 20 frames; the committed
// cascade meets the recall of the cascade alone (0.971) but NOT the false
// positives (1.17 per image); the stereo detector pairs 0.889 of the posters
// with 0.225 false pairs per frame (neither target met). The bounds below are
// the measured figures with a small margin: they catch a regression, they
// do not claim the targets.
constexpr int kStereoMinNeighbors = 3;
constexpr double kMonoRecallBound = 0.95;
constexpr double kMonoFalsePositiveBound = 1.25;
constexpr double kStereoRecallBound = 0.85;
constexpr double kStereoFalsePositiveBound = 0.30;

const sim::Landmark& landmark(const sim::Scene& scene, const std::string& name) {
  for (const auto& l : scene.landmarks())
    if (l.name == name) return l;
  throw std::runtime_error("no landmark " + name);
}

// Angle (degrees) between the poster's normal and the ray from the camera centre to its centre.
double viewing_angle_deg(const sim::Landmark& l, const Eigen::Vector3d& camera_centre) {
  const Eigen::Vector3d c = (l.corners[0] + l.corners[1] + l.corners[2] + l.corners[3]) / 4.0;
  const Eigen::Vector3d n = (l.corners[1] - l.corners[0]).cross(l.corners[3] - l.corners[0]).normalized();
  const Eigen::Vector3d ray = (c - camera_centre).normalized();
  return std::acos(std::min(1.0, std::abs(n.dot(ray)))) * 180.0 / std::numbers::pi;
}

// Box of the poster's corners projected by the undistorted pinhole K of a
// camera at world_T_cam (edges are straight lines there), clipped to the image.
cv::Rect2d undistorted_box(const sim::Landmark& l, const Eigen::Isometry3d& world_T_cam, const Eigen::Matrix3d& K,
                           cv::Size size) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const auto& c : l.corners) {
    const Eigen::Vector3d p = K * (world_T_cam.inverse() * c);
    if (!(p.z() > 0)) return {};
    x0 = std::min(x0, p.x() / p.z());
    x1 = std::max(x1, p.x() / p.z());
    y0 = std::min(y0, p.y() / p.z());
    y1 = std::max(y1, p.y() / p.z());
  }
  const cv::Rect2d img(-0.5, -0.5, size.width, size.height);
  return cv::Rect2d(x0, y0, x1 - x0, y1 - y0) & img;
}

struct Tally {
  int images = 0, eligible = 0, found = 0, false_positives = 0;
  [[nodiscard]] double recall() const { return eligible > 0 ? double(found) / eligible : 0.0; }
  [[nodiscard]] double fp_rate() const { return images > 0 ? double(false_positives) / images : 1.0; }
  void print(const char* what) const {
    std::printf("%s: %d images, %d eligible posters, recall %.3f (%d), %d false positives (%.4f per image)\n", what,
                images, eligible, recall(), found, false_positives, fp_rate());
  }
};

TEST(RecognitionPosterCascade, LongTourHeldOutFramesRecallAndFalsePositives) {
  sim::SceneFileOptions so;
  so.data_cache = HOROPTER_DATA_CACHE;
  sim::SimulationSpec spec = sim::load_scene_file(HOROPTER_LONG_TOUR_SCENE, so);
  if (!spec.warnings.empty())
    GTEST_SKIP() << "the poster photos are missing (run scripts/fetch-data.sh): " << spec.warnings.front();
  sim::Simulator simulator(std::move(spec));
  const sim::Scene& scene = simulator.spec().scene;

  // (a) the cascade alone on each raw image; (b) the stereo detector on the
  // undistorted pair (left whole, right along the epipolar band), pairs kept
  // when the box height at the triangulated depth is 0.4-2 m (the posters are
  // 0.8-1 m high, their boxes 1.25x that, and the depth from a 4 px disparity
  // is uncertain by a quarter).
  recognition::DetectorOptions o;
  o.scale_factor = 1.1;
  o.min_neighbors = 3;
  o.min_size = {32, 32};
  o.level_weights = false;
  recognition::CascadeDetector detector(HOROPTER_POSTER_CASCADE, o);
  ASSERT_EQ(detector.window(), cv::Size(24, 24));
  recognition::DetectorOptions os = o;
  os.min_neighbors = kStereoMinNeighbors;
  os.min_object_size = 0.4;
  os.max_object_size = 2.0;
  recognition::CascadeDetector stereo_detector(HOROPTER_POSTER_CASCADE, os);

  Tally mono, stereo;
  for (long frame = 20; frame < simulator.spec().frames; frame += 40) {
    const sim::Frame f = simulator.render(frame);
    if (f.truth.black) continue;
    const camera::Rigd rig = sim::rig(simulator.spec(), f.truth.joints);
    // (a)
    for (int cam = 0; cam < 2; ++cam) {
      ++mono.images;
      const auto dets = detector.detect(f.views[static_cast<std::size_t>(cam)].image);
      const Eigen::Vector3d centre =
          (f.truth.world_T_head * f.truth.head_T_cam[static_cast<std::size_t>(cam)]).translation();
      for (const auto& lb : f.landmarks) {
        if (lb.camera != cam) continue;
        const cv::Rect2d b = box_of(lb);
        const double angle = viewing_angle_deg(landmark(scene, lb.name), centre);
        if (!(angle <= 45.0 && std::min(b.width, b.height) > 40.0 && lb.visible_fraction >= 0.9)) continue;
        ++mono.eligible;
        int best = -1;
        for (const auto& d : dets)
          if (iou(cv::Rect2d(d.box), b) >= 0.3) best = std::max(best, d.neighbors);
        mono.found += best >= 0 ? 1 : 0;
        std::printf("  %s: frame %ld camera %d poster %s box %.0fx%.0f at %.0f deg, visible %.2f, neighbours %d\n",
                    best >= 0 ? "found" : "missed", frame, cam, lb.name.c_str(), b.width, b.height, angle,
                    lb.visible_fraction, best);
      }
      for (const auto& d : dets) {
        const bool on_poster = std::any_of(f.landmarks.begin(), f.landmarks.end(), [&](const auto& lb) {
          return lb.camera == cam && iou(cv::Rect2d(d.box), box_of(lb)) >= 0.3;
        });
        mono.false_positives += on_poster ? 0 : 1;
        if (!on_poster)
          std::printf("  false positive: frame %ld camera %d box (%d, %d) %dx%d neighbours %d\n", frame, cam, d.box.x,
                      d.box.y, d.box.width, d.box.height, d.neighbors);
      }
    }
    // (b)
    ++stereo.images;
    cv::Mat left, right;
    recognition::undistort_pair(f.views[0].image, f.views[1].image, rig, left, right);
    const auto sd = stereo_detector.detect_stereo(left, right, rig);
    const Eigen::Isometry3d world_T_left = f.truth.world_T_head * f.truth.head_T_cam[0];
    const Eigen::Matrix3d K = rig.left().model.K();
    std::vector<cv::Rect2d> truth_boxes;
    for (const auto& lb : f.landmarks) {
      if (lb.camera != 0) continue;
      const cv::Rect2d b = undistorted_box(landmark(scene, lb.name), world_T_left, K, left.size());
      truth_boxes.push_back(b);
      const double angle = viewing_angle_deg(landmark(scene, lb.name), world_T_left.translation());
      if (!(angle <= 45.0 && std::min(b.width, b.height) > 40.0 && lb.visible_fraction >= 0.9)) continue;
      ++stereo.eligible;
      const bool hit = std::any_of(sd.pairs.begin(), sd.pairs.end(),
                                   [&](const auto& p) { return iou(cv::Rect2d(p.left.box), b) >= 0.3; });
      stereo.found += hit ? 1 : 0;
      for (const auto& p : sd.pairs)
        if (iou(cv::Rect2d(p.left.box), b) >= 0.3)
          std::printf("  stereo found: frame %ld poster %s box %.0fx%.0f, left box %d px, size %.2f m at %.2f m, disparity %.1f\n", frame,
                      lb.name.c_str(), b.width, b.height, p.left.box.height, p.object_size, p.depth, p.disparity);
      if (!hit) std::printf("  stereo missed: frame %ld poster %s box %.0fx%.0f at %.0f deg\n", frame, lb.name.c_str(), b.width, b.height, angle);
    }
    for (const auto& p : sd.pairs) {
      const bool on_poster = std::any_of(truth_boxes.begin(), truth_boxes.end(),
                                         [&](const auto& b) { return iou(cv::Rect2d(p.left.box), b) >= 0.3; });
      stereo.false_positives += on_poster ? 0 : 1;
      if (!on_poster)
        std::printf("  stereo false positive: frame %ld left box (%d, %d) %dx%d, size %.2f m at %.2f m\n", frame,
                    p.left.box.x, p.left.box.y, p.left.box.width, p.left.box.height, p.object_size, p.depth);
    }
  }
  mono.print("poster cascade alone, raw images (both cameras)");
  stereo.print("poster cascade by detect_stereo, undistorted pairs (posters of the left image)");
  RecordProperty("mono_recall", std::to_string(mono.recall()));
  RecordProperty("mono_false_positives_per_image", std::to_string(mono.fp_rate()));
  RecordProperty("stereo_recall", std::to_string(stereo.recall()));
  RecordProperty("stereo_false_positives_per_pair", std::to_string(stereo.fp_rate()));
  EXPECT_EQ(mono.images, 160);
  EXPECT_EQ(stereo.images, 80);
  EXPECT_GE(mono.eligible, 30);
  EXPECT_GE(stereo.eligible, 15);
  EXPECT_GE(mono.recall(), kMonoRecallBound);
  EXPECT_LE(mono.fp_rate(), kMonoFalsePositiveBound);
  EXPECT_GE(stereo.recall(), kStereoRecallBound);
  EXPECT_LE(stereo.fp_rate(), kStereoFalsePositiveBound);
}

}  // namespace
