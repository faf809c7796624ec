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

}  // namespace
