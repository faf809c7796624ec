// The 3D landmark of a poster rendered by the sim 2 m in front of a verging
// head: centre and normal against the scene's exact geometry. Truth of the
// centre = the centroid of the same left pixels the estimate used, ray-cast
// onto the true poster plane (so the test measures the stereo, not which
// pixels Canny picked).
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "horopter/recognition/landmark3d.hpp"
#include "horopter/sim/simulator.hpp"
#include "recognition_data.hpp"

namespace {

using namespace horopter;

std::string poster_scene(double facing_deg) {
  const double a = facing_deg * std::numbers::pi / 180;
  // Poster centre 2 m ahead of the head (world +x), facing back toward it turned by a.
  return R"({
  "seed": 3,
  "render": {"supersampling": 2},
  "sensor": {"noise_sigma": 1.0, "blur_sigma": 0.4},
  "cameras": [
    {"name": "left", "eye": "left", "width": 640, "height": 480, "fx": 700, "fy": 700, "cx": 319.5, "cy": 239.5},
    {"name": "right", "eye": "right", "width": 640, "height": 480, "fx": 700, "fy": 700, "cx": 319.5, "cy": 239.5}
  ],
  "textures": {
    "wall": {"type": "noise"},
    "poster": {"type": "blocks", "cells": 6, "seed": 2}
  },
  "objects": [
    {"type": "room", "min": [-1, -3, 0], "max": [6, 3, 3], "walls": {"texture": "wall", "tile": 1.0},
     "floor": {"texture": "wall", "tile": 2.0}},
    {"type": "poster", "name": "P", "center": [2.0, 0.05, 1.45], "facing": [)" +
         std::to_string(-std::cos(a)) + ", " + std::to_string(std::sin(a)) + R"(, 0],
     "width": 0.7, "height": 0.5, "material": {"texture": "poster"}}
  ],
  "trajectory": {"fps": 10, "keyframes": [{"t": 0, "position": [0, 0, 1.5], "fixation_distance": 2.0}]}
}
)";
}

TEST(RecognitionLandmarkSim, PosterTwoMetresAwayCentreAndNormal) {
  const double facing_deg = 25;
  sim::Simulator simulator(sim::parse_scene(poster_scene(facing_deg), "poster", "."));
  const sim::Frame f = simulator.render(0);
  const camera::Rigd rig = sim::rig(simulator.spec(), f.truth.joints);
  EXPECT_GT(f.truth.joints.vergence_left, 0.01);  // the eyes verge (on 2 m)

  cv::Rect box[2];
  for (const auto& l : f.landmarks) {
    ASSERT_EQ(l.name, "P");
    box[l.camera] = cv::Rect(cv::Point(int(std::ceil(l.x_min)), int(std::ceil(l.y_min))),
                             cv::Point(int(std::floor(l.x_max)), int(std::floor(l.y_max))));
  }
  ASSERT_FALSE(box[0].empty());
  ASSERT_FALSE(box[1].empty());
  // The prior: disparity of the box centres (as the detector hands it over).
  const double d = recognition::box_centre(box[0]).x() - recognition::box_centre(box[1]).x();
  const int m = int(3 + 0.15 * box[0].width);
  recognition::LandmarkOptions o;
  const auto e = recognition::estimate_landmark(f.views[0].image, f.views[1].image, rig, box[0], int(std::floor(d)) - m,
                                                int(std::ceil(d)) + m, o);

  // The true poster plane in H.
  const Eigen::Isometry3d head_T_world = f.truth.world_T_head.inverse();
  const double a = facing_deg * std::numbers::pi / 180;
  const Eigen::Vector3d n_true = head_T_world.linear() * Eigen::Vector3d(-std::cos(a), std::sin(a), 0);
  const Eigen::Vector3d c_true = head_T_world * Eigen::Vector3d(2.0, 0.05, 1.45);
  ASSERT_LT(n_true.dot(c_true), 0);  // facing the head, as the estimate's normal
  // Ray-cast the estimate's left pixels onto it.
  const Eigen::Isometry3d head_T_left = f.truth.head_T_cam[0];
  const Eigen::Matrix3d Kinv = rig.left().model.K().inverse();
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (const auto& px : e.left_pixels) {
    const Eigen::Vector3d dir = head_T_left.linear() * (Kinv * Eigen::Vector3d(px.x, px.y, 1.0));
    const Eigen::Vector3d o0 = head_T_left.translation();
    truth += o0 + dir * (n_true.dot(c_true - o0) / n_true.dot(dir));
  }
  truth /= double(e.left_pixels.size());

  const double centre_err = (e.centre - truth).norm();
  const double angle = std::acos(std::clamp(e.normal.dot(n_true), -1.0, 1.0)) * 180 / std::numbers::pi;
  const double sigma_c = std::sqrt(e.centre_cov.trace());
  std::printf("Canny %zu, matched %zu, plane inliers %zu, depth %.3f m: |centre - truth| = %.2f mm (sqrt tr Sigma_c "
              "= %.2f mm), normal %.2f deg, plane rms %.2f mm\n",
              e.canny_points, e.points.size(), e.inliers.size(), e.centre.z(), 1e3 * centre_err, 1e3 * sigma_c, angle,
              1e3 * e.plane_rms);
  EXPECT_GT(e.points.size(), 300u);
  EXPECT_LT(centre_err, 0.02);
  EXPECT_LT(angle, 3.0);
  EXPECT_NEAR(e.centre.z(), truth.z(), 0.02);
}

// End to end on the example scene (examples/recognition/solvay_poster.json):
// the Solvay photograph as a 1.28 m poster 1.5 m ahead, turned 16 deg, the
// eyes verged on it. Faces found by the stock cascade in the left image,
// searched along their bands in the right one, then each face's landmark:
// its centre must lie on the true poster plane and its normal along the
// poster's. The faces of the photograph are repeated along the epipolar
// lines (rows of people): without a size prior, a left face whose partner
// the right search misses pairs with its neighbour in the row (depth 17 m,
// box ZNCC 0.68). The faces printed on the 1.28 m poster are 4 to 12 cm
// tall, which is the landmark class's size given to the detector.
TEST(RecognitionLandmarkSim, FacesOfAPhotoPosterEndToEnd) {
  RECOGNITION_REQUIRE(recognition_test::solvay_image());
  sim::SceneFileOptions so;
  so.data_cache = HOROPTER_DATA_CACHE;
  sim::Simulator simulator(sim::load_scene_file(HOROPTER_RECOGNITION_SCENE, so));
  const sim::Frame f = simulator.render(0);
  const camera::Rigd rig = sim::rig(simulator.spec(), f.truth.joints);
  recognition::DetectorOptions o;
  o.min_object_size = 0.04;
  o.max_object_size = 0.12;
  recognition::CascadeDetector det("haarcascade_frontalface_default", o);
  const auto found = det.detect_stereo(f.views[0].image, f.views[1].image, rig);

  const Eigen::Isometry3d head_T_world = f.truth.world_T_head.inverse();
  const Eigen::Vector3d n_true = head_T_world.linear() * Eigen::Vector3d(-0.96, 0.28, 0).normalized();
  const Eigen::Vector3d c_true = head_T_world * Eigen::Vector3d(1.5, 0.0, 1.5);
  int made = 0;
  double worst_dist = 0, worst_angle = 0, sum_angle = 0;
  for (const auto& p : found.pairs) {
    recognition::LandmarkEstimate e;
    try {
      e = recognition::estimate_landmark(f.views[0].image, f.views[1].image, rig, p);
    } catch (const InvalidArgument&) {
      continue;  // a face too small or too flat for 20 points or a normal
    }
    ++made;
    const double dist = std::abs(n_true.dot(e.centre - c_true));
    const double angle = std::acos(std::clamp(e.normal.dot(n_true), -1.0, 1.0)) * 180 / std::numbers::pi;
    worst_dist = std::max(worst_dist, dist);
    worst_angle = std::max(worst_angle, angle);
    sum_angle += angle;
  }
  std::printf("left %zu, pairs %zu, landmarks %d: worst |centre - poster plane| %.1f mm, normal error worst %.1f deg, "
              "mean %.1f deg\n",
              found.left.size(), found.pairs.size(), made, 1e3 * worst_dist, worst_angle, sum_angle / std::max(made, 1));
  EXPECT_GE(found.left.size(), 12u);
  EXPECT_GE(double(found.pairs.size()), 0.75 * double(found.left.size()));
  EXPECT_GE(made, 10);
  EXPECT_LT(worst_dist, 0.02);
  // Small faces (25-29 px boxes, 2.5 cm of poster) give coarse normals:
  // measured worst 15.8 deg, mean 6.0 deg.
  EXPECT_LT(worst_angle, 20.0);
  EXPECT_LT(sum_angle / made, 8.0);
}

}  // namespace
