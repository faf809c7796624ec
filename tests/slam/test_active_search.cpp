// Active search inside the innovation ellipse by ZNCC against the stored patch; frame checks.
#include <horopter/slam.hpp>
#include <horopter/slam/active_search.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

using namespace horopter::slam;

namespace {
cv::Mat texture(int w, int h, unsigned seed) {
  cv::Mat img(h, w, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 1.5);
  cv::normalize(img, img, 0, 255, cv::NORM_MINMAX);
  return img;
}
}  // namespace

TEST(SlamActiveSearch, FindsThePatchInsideTheEllipseOnly) {
  const cv::Mat img = texture(320, 240, 3);
  const auto patch = extract_patch(img, Vec2(200, 150), 5);
  ASSERT_TRUE(patch);
  Eigen::Matrix2d S = Eigen::Matrix2d::Identity() * 4.0;  // 3 sigma = 6 px
  const auto r = active_search(img, *patch, Vec2(203.5, 147.8), S);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->uv.x(), 200.0, 0.05);
  EXPECT_NEAR(r->uv.y(), 150.0, 0.05);
  EXPECT_GT(r->score, 0.999);
  // the true position outside the 3-sigma ellipse: not found (best elsewhere is poor)
  S = Eigen::Matrix2d::Identity() * 0.25;  // 3 sigma = 1.5 px, offset 4 px
  const auto none = active_search(img, *patch, Vec2(204, 150), S, 3.0, 0.9);
  EXPECT_FALSE(none);
  // an elongated ellipse along x reaches it
  S << 9.0, 0, 0, 0.1;  // 3 sigma: 9 px in x, ~1 px in y
  const auto along = active_search(img, *patch, Vec2(207, 150.2), S, 3.0, 0.9);
  ASSERT_TRUE(along);
  EXPECT_NEAR(along->uv.x(), 200.0, 0.05);
}

TEST(SlamActiveSearch, SubPixelPeak) {
  const cv::Mat img = texture(320, 240, 4);
  const auto patch = extract_patch(img, Vec2(160, 120), 6);
  ASSERT_TRUE(patch);
  cv::Mat shifted;
  const cv::Mat A = (cv::Mat_<double>(2, 3) << 1, 0, 0.4, 0, 1, -0.3);  // content moves by (+0.4, -0.3)
  cv::warpAffine(img, shifted, A, img.size(), cv::INTER_CUBIC);
  const auto r = active_search(shifted, *patch, Vec2(161, 119), Eigen::Matrix2d::Identity() * 4.0, 3.0, 0.8);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->uv.x(), 160.4, 0.15);
  EXPECT_NEAR(r->uv.y(), 119.7, 0.15);
}

TEST(SlamActiveSearch, BadFramesAndInputs) {
  const StereoRig rig = StereoRig::from_calibration(CameraModel{}, CameraModel{}, Mat3::Identity(), Vec3(-0.1, 0, 0));
  const cv::Mat good(480, 640, CV_8UC1, cv::Scalar(0));
  EXPECT_NO_THROW(check_stereo_frame(rig, good, good));
  EXPECT_THROW(check_stereo_frame(rig, good, cv::Mat(240, 320, CV_8UC1)), horopter::InvalidArgument);
  EXPECT_THROW(check_stereo_frame(rig, cv::Mat(480, 640, CV_8UC3), good), horopter::InvalidArgument);
  EXPECT_THROW(check_stereo_frame(rig, cv::Mat(), good), horopter::InvalidArgument);
  const cv::Mat img = texture(100, 100, 5);
  const auto patch = extract_patch(img, Vec2(50, 50), 4);
  ASSERT_TRUE(patch);
  EXPECT_FALSE(extract_patch(img, Vec2(2, 50), 4));
  EXPECT_THROW(active_search(img, *patch, Vec2(50, 50), -Eigen::Matrix2d::Identity()), horopter::InvalidArgument);
  EXPECT_THROW(active_search(img, *patch, Vec2(std::nan(""), 50), Eigen::Matrix2d::Identity()), horopter::InvalidArgument);
  Patch bad = *patch;
  bad.pixels.pop_back();
  EXPECT_THROW(active_search(img, bad, Vec2(50, 50), Eigen::Matrix2d::Identity()), horopter::InvalidArgument);
}
