#pragma once
// Test helpers of horopter::recognition: the fetched Solvay photograph and its
// boxes, the skip-or-fail rule for missing data, and a verging test rig.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/camera/rig.hpp"

namespace recognition_test {

namespace fs = std::filesystem;

inline fs::path cache(const std::string& rel) { return fs::path(HOROPTER_DATA_CACHE) / "recognition" / rel; }
inline fs::path solvay_image() { return cache("solvay/1280px-Solvay_conference_1927.png"); }
inline fs::path solvay_boxes() { return cache("solvay/ground_truth_detection.txt"); }

inline bool ci() {
  const char* c = std::getenv("CI");
  return c && std::string(c) == "true";
}

/// Missing real data: FAIL under CI=true, otherwise SKIP (never pass).
#define RECOGNITION_REQUIRE(path)                                                           \
  do {                                                                                      \
    if (!std::filesystem::exists(path)) {                                                   \
      if (::recognition_test::ci()) FAIL() << "missing test data " << (path)                \
                                           << " (run scripts/fetch-data.sh)";               \
      GTEST_SKIP() << "missing test data " << (path) << " (run scripts/fetch-data.sh)";     \
    }                                                                                       \
  } while (0)

/// ViSP's ground_truth_detection.txt: blocks "detection_k" followed by the
/// four corners of the box, one "row col" per line.
inline std::vector<cv::Rect> read_solvay_boxes(const fs::path& p) {
  std::ifstream in(p);
  std::vector<cv::Rect> out;
  std::string tag;
  while (in >> tag) {
    int rmin = 1 << 30, rmax = -1, cmin = 1 << 30, cmax = -1;
    for (int k = 0; k < 4; ++k) {
      int r = 0, c = 0;
      in >> r >> c;
      rmin = std::min(rmin, r);
      rmax = std::max(rmax, r);
      cmin = std::min(cmin, c);
      cmax = std::max(cmax, c);
    }
    if (!in) break;
    out.emplace_back(cmin, rmin, cmax - cmin, rmax - rmin);
  }
  return out;
}

/// Rotation about the camera y axis (x right, y down, z forward): a positive
/// angle turns the optical axis toward +x.
inline Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

/// A verging head: baseline b, eyes at (∓b/2, 0, 0) of H turned inward by
/// `vergence` each (head_R_lefteye = Ry(+v), head_R_righteye = Ry(−v)),
/// cameras w x h with focal length f and the principal point at the centre.
inline horopter::camera::Rigd verging_rig(double vergence, double f = 800, int w = 640, int h = 480, double b = 0.12) {
  using namespace horopter::camera;
  const PinholeCamerad cam(w, h, Intrinsics<double>{f, f, 0.5 * (w - 1), 0.5 * (h - 1), 0.0});
  const auto pose = [](const Eigen::Matrix3d& R, const Eigen::Vector3d& t) { return motor_from_rotation(R, t); };
  return Rigd(RigCamera<double>{"left", Eye::Left, cam, pose(rot_y(vergence), {-0.5 * b, 0, 0})},
              RigCamera<double>{"right", Eye::Right, cam, pose(rot_y(-vergence), {0.5 * b, 0, 0})});
}

}  // namespace recognition_test
