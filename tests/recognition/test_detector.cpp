// Cascade detection: the stock cascades on the Solvay 1927 photograph
// (visp-images-data; its boxes are the stock frontal-face cascade's output,
// not human annotation), the error paths, and the stereo search along the
// epipolar band on a synthetic verging pair of the photograph with exact
// truth (the right image is the left one warped by the homography of a
// known plane).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "error_of.hpp"
#include "horopter/camera/convert.hpp"
#include "horopter/camera/epipolar.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/recognition/detector.hpp"
#include "recognition_data.hpp"

namespace {

using horopter::InvalidArgument;
using horopter::IoError;
using horopter::recognition::CascadeDetector;
using horopter::recognition::CascadeKind;
using horopter::recognition::iou;
using test_util::error_of;
namespace rt = recognition_test;

/// Share of the reference boxes matched (one-to-one, greedy by IoU) by a detection with IoU > t.
double recall(const std::vector<cv::Rect>& truth, const std::vector<horopter::recognition::Detection>& det, double t) {
  std::vector<char> used(det.size(), 0);
  int hit = 0;
  for (const cv::Rect& g : truth) {
    int best = -1;
    double bi = t;
    for (std::size_t k = 0; k < det.size(); ++k)
      if (!used[k] && iou(g, det[k].box) > bi) {
        bi = iou(g, det[k].box);
        best = int(k);
      }
    if (best >= 0) {
      used[std::size_t(best)] = 1;
      ++hit;
    }
  }
  return truth.empty() ? 0.0 : double(hit) / double(truth.size());
}

TEST(RecognitionCascade, ResolvesStockNamesAndKinds) {
  const auto p = horopter::recognition::resolve_cascade("haarcascade_frontalface_default");
  EXPECT_EQ(p, std::filesystem::path("/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml"));
  EXPECT_EQ(horopter::recognition::resolve_cascade("lbpcascade_frontalface_improved.xml"),
            std::filesystem::path("/usr/share/opencv4/lbpcascades/lbpcascade_frontalface_improved.xml"));
  CascadeDetector haar("haarcascade_frontalface_default");
  EXPECT_EQ(haar.kind(), CascadeKind::Haar);
  EXPECT_EQ(haar.window(), cv::Size(24, 24));
  CascadeDetector lbp(p.parent_path().parent_path() / "lbpcascades" / "lbpcascade_frontalface_improved.xml");
  EXPECT_EQ(lbp.kind(), CascadeKind::Lbp);
  EXPECT_EQ(lbp.window(), cv::Size(45, 45));
}

// Horopter's own cascades (data/cascades) are found by name after the stock folders.
TEST(RecognitionCascade, ResolvesHoroptersPosterCascadeByName) {
  const auto p = horopter::recognition::resolve_cascade("poster_long_tour");
  EXPECT_EQ(p.filename(), std::filesystem::path("poster_long_tour.xml"));
  EXPECT_EQ(p.parent_path().filename(), std::filesystem::path("cascades"));
  CascadeDetector poster("poster_long_tour");
  EXPECT_EQ(poster.kind(), CascadeKind::Haar);
  EXPECT_EQ(poster.window(), cv::Size(24, 24));
}

TEST(RecognitionCascade, ClearErrors) {
  auto e = error_of<IoError>([] { CascadeDetector d("no_such_cascade_xyz"); });
  EXPECT_NE(e.what.find("no cascade file"), std::string::npos) << e.what;
  EXPECT_NE(e.what.find("/usr/share/opencv4/haarcascades/no_such_cascade_xyz.xml"), std::string::npos) << e.what;
  EXPECT_EQ(e.value, "no_such_cascade_xyz");
  error_of<IoError>([] { CascadeDetector d(""); });
  error_of<IoError>([] { CascadeDetector d("/nonexistent/dir/cascade.xml"); });

  const auto tmp = std::filesystem::temp_directory_path() / "horopter_recognition_bad_cascade.xml";
  for (const char* text : {"<?xml version=\"1.0\"?>\n<opencv_storage>\n<cascade><stageType>BOOST</stageType>",
                           "<?xml version=\"1.0\"?>\n<opencv_storage>\n<x>1</x>\n</opencv_storage>\n", "not xml at all"}) {
    std::ofstream(tmp) << text;
    e = error_of<IoError>([&] { CascadeDetector d(tmp.string()); });
    EXPECT_NE(e.what.find(tmp.string()), std::string::npos) << e.what;
  }
  std::filesystem::remove(tmp);

  horopter::recognition::DetectorOptions o;
  o.scale_factor = 1.0;
  e = error_of<InvalidArgument>([&] { CascadeDetector d("haarcascade_frontalface_default", o); });
  EXPECT_NE(e.what.find("scale_factor"), std::string::npos) << e.what;
  o = {};
  o.max_depth = 0.1;
  error_of<InvalidArgument>([&] { CascadeDetector d("haarcascade_frontalface_default", o); });

  CascadeDetector d("haarcascade_frontalface_default");
  e = error_of<InvalidArgument>([&] { (void)d.detect(cv::Mat()); });
  EXPECT_NE(e.what.find("empty"), std::string::npos) << e.what;
  const cv::Mat img(100, 120, CV_8UC1, cv::Scalar(128));
  error_of<InvalidArgument>([&] { (void)d.detect(img, cv::Rect(100, 0, 40, 40)); });
  error_of<InvalidArgument>([&] { (void)d.detect(cv::Mat(10, 10, CV_32F, cv::Scalar(0))); });

  const auto rig = rt::verging_rig(0.02);
  const cv::Mat good(480, 640, CV_8UC1, cv::Scalar(128)), small(240, 320, CV_8UC1, cv::Scalar(128));
  e = error_of<InvalidArgument>([&] { (void)d.detect_stereo(good, small, rig); });
  EXPECT_NE(e.what.find("right image's size"), std::string::npos) << e.what;
  EXPECT_EQ(e.value, "320x240 vs 640x480");
  e = error_of<InvalidArgument>([&] { (void)d.detect_stereo(cv::Mat(), good, rig); });
  EXPECT_NE(e.what.find("left image is empty"), std::string::npos) << e.what;
  EXPECT_TRUE(d.detect_stereo(good, good, rig).left.empty());  // flat images: nothing, no error
}

// The photograph's 30 reference boxes are what the stock frontal-face
// cascade found (ViSP made them with haarcascade_frontalface_alt), so the
// recall below measures agreement with that detector, not face-finding
// accuracy against people. Figures (docs/recognition.md):
// frontalface_default 0.967 (36 boxes), frontalface_alt 1.000 (31), lbpcascade_frontalface
// 0.900 (28); lbpcascade_frontalface_improved finds none of these small faces.
TEST(RecognitionCascade, SolvayRecallAgainstTheStockCascadeBoxes) {
  RECOGNITION_REQUIRE(rt::solvay_image());
  const cv::Mat img = cv::imread(rt::solvay_image().string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.size(), cv::Size(1280, 926));
  const auto truth = rt::read_solvay_boxes(rt::solvay_boxes());
  ASSERT_EQ(truth.size(), 30u);
  struct Case {
    const char* name;
    double min_recall;
  };
  for (const Case c : {Case{"haarcascade_frontalface_default", 0.9}, Case{"haarcascade_frontalface_alt", 0.95},
                       Case{"lbpcascade_frontalface", 0.85}}) {
    horopter::recognition::DetectorOptions o;
    o.level_weights = false;  // the boxes only (the weights' second search doubles the time)
    CascadeDetector d(c.name, o);
    const auto det = d.detect(img);
    const double r = recall(truth, det, 0.3);
    std::printf("%s: %zu detections, recall at IoU > 0.3 = %.3f\n", c.name, det.size(), r);
    EXPECT_GE(r, c.min_recall) << c.name;
    EXPECT_LE(det.size(), 40u) << c.name;  // no flood of false positives (30 faces)
    for (const auto& x : det) {
      EXPECT_TRUE(std::isfinite(x.weight));
      EXPECT_GE(x.neighbors, 3);
    }
  }
}

/// The synthetic pair: the photograph (resized to 640 wide, centred on a
/// 640 x 480 grey canvas) on a plane n . X = depth of the left camera,
/// turned by `tilt` about the vertical; the right image is the left one
/// warped by the plane's homography H = K_r (R + t n^T / depth) K_l^-1.
struct SyntheticPair {
  cv::Mat left, right;
  Eigen::Matrix3d H;
};

SyntheticPair make_pair(const cv::Mat& photo, const horopter::camera::Rigd& rig, double depth, double tilt) {
  SyntheticPair p;
  cv::Mat grey, small;
  cv::cvtColor(photo, grey, cv::COLOR_BGR2GRAY);
  cv::resize(grey, small, cv::Size(640, int(std::lround(926.0 * 640 / 1280))), 0, 0, cv::INTER_AREA);
  p.left = cv::Mat(480, 640, CV_8UC1, cv::Scalar(110));
  small.copyTo(p.left(cv::Rect(0, (480 - small.rows) / 2, 640, small.rows)));
  const horopter::cga::Motord right_T_left = rig.right_T_left();
  const Eigen::Matrix3d R = horopter::camera::rotation_matrix(right_T_left);
  const Eigen::Vector3d t = horopter::cga::to_eigen(right_T_left.translation());
  const Eigen::Vector3d n = rt::rot_y(tilt) * Eigen::Vector3d::UnitZ();
  p.H = rig.right().model.K() * (R + t * n.transpose() / depth) * rig.left().model.K().inverse();
  cv::Matx33d Hcv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Hcv(i, j) = p.H(i, j);
  cv::warpPerspective(p.left, p.right, Hcv, p.left.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(110));
  return p;
}

TEST(RecognitionStereo, PairsAlongTheSlantedEpipolarBandOfAVergingRig) {
  RECOGNITION_REQUIRE(rt::solvay_image());
  const cv::Mat photo = cv::imread(rt::solvay_image().string(), cv::IMREAD_COLOR);
  // Eyes verged on 1.5 m (3.2 deg each), the photograph on a plane 2 m away
  // turned by 20 deg: the pair's centre disparities are negative (beyond
  // the fixation point) and vary across the image.
  const double vergence = std::atan(0.06 / 1.5);
  const auto rig = rt::verging_rig(vergence);
  const SyntheticPair sp = make_pair(photo, rig, 2.0, 20.0 * std::numbers::pi / 180);

  // The band is slanted: the epipolar lines of the top and bottom rows have
  // opposite slopes of at least 0.01 (a rectified pair's are 0).
  const Eigen::Matrix3d F = horopter::camera::fundamental_matrix(rig.left().model, rig.right().model, rig.right_T_left());
  const Eigen::Vector3d top = F * Eigen::Vector3d(320, 20, 1), bottom = F * Eigen::Vector3d(320, 460, 1);
  EXPECT_GT(-top(0) / top(1) * (-bottom(0) / bottom(1)), -1.0);  // finite slopes
  EXPECT_LT((-top(0) / top(1)) * (-bottom(0) / bottom(1)), 0.0);
  EXPECT_GT(std::abs(top(0) / top(1)), 0.01);

  CascadeDetector d("haarcascade_frontalface_default");
  const auto sd = d.detect_stereo(sp.left, sp.right, rig);
  ASSERT_GE(sd.left.size(), 15u);
  std::printf("left %zu, right in the bands %zu, pairs %zu\n", sd.left.size(), sd.right.size(), sd.pairs.size());
  int slanted_bands = 0;
  double max_err = 0, max_epi = 0, min_z = 1;
  for (const auto& p : sd.pairs) {
    // Truth: the left box centre mapped by the plane's homography.
    const Eigen::Vector2d cl = horopter::recognition::box_centre(p.left.box);
    const Eigen::Vector2d cr_true = (sp.H * cl.homogeneous()).hnormalized();
    const Eigen::Vector2d cr = horopter::recognition::box_centre(p.right.box);
    const double err = (cr - cr_true).norm();
    max_err = std::max(max_err, err / p.left.box.width);
    max_epi = std::max(max_epi, p.epipolar_error);
    EXPECT_LT(err, 2.0 + 0.1 * p.left.box.width) << "pair of left box " << p.left.box;
    const double d_true = cl.x() - cr_true.x();
    EXPECT_LT(d_true, 0.0);
    EXPECT_GE(d_true, p.d_min);
    EXPECT_LE(d_true, p.d_max);
    // Depth of the centre: the ray through the left centre meets the plane
    // n . X = 2 at z = 2 / (n . r), r = K^-1 (u, v, 1).
    const Eigen::Vector3d ray = rig.left().model.K().inverse() * cl.homogeneous();
    const double z_true = 2.0 / (rt::rot_y(20.0 * std::numbers::pi / 180) * Eigen::Vector3d::UnitZ()).dot(ray);
    EXPECT_NEAR(p.depth, z_true, 0.15 * z_true);
    min_z = std::min(min_z, p.zncc);
    const cv::Rect band = sd.bands[p.left_index];
    EXPECT_EQ(band & p.right.box, p.right.box);
    if (band.height > p.left.box.height * 1.3 + 10) ++slanted_bands;
  }
  std::printf("max |right centre - truth| / box width = %.3f, max epipolar error = %.2f px, slanted bands %d, "
              "smallest box ZNCC %.3f\n",
              max_err, max_epi, slanted_bands, min_z);
  EXPECT_GT(slanted_bands, 0);

  // The band search loses nothing a search of the whole right image finds:
  // every left box whose true partner (its centre mapped by H) is found by
  // the full-image search is paired (correctly, checked above).
  const auto full = d.detect(sp.right);
  std::size_t pairable = 0;
  for (const auto& l : sd.left) {
    const Eigen::Vector2d cr_true = (sp.H * horopter::recognition::box_centre(l.box).homogeneous()).hnormalized();
    for (const auto& f : full)
      if ((horopter::recognition::box_centre(f.box) - cr_true).norm() < 0.15 * l.box.width &&
          std::abs(f.box.height - l.box.height) < 0.3 * l.box.height) {
        ++pairable;
        break;
      }
  }
  std::printf("left boxes whose partner the full right search finds: %zu, paired: %zu\n", pairable, sd.pairs.size());
  EXPECT_GE(sd.pairs.size() + 1, pairable);
  EXPECT_GE(double(sd.pairs.size()), 0.75 * double(sd.left.size()));
}

}  // namespace
