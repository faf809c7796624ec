// Image front end (StereoSlam): a synthetic stereo sequence with exact truth
// (a textured fronto-parallel plane seen by a translating parallel rig: every
// image is an exact sub-pixel shift of one texture) and bad input.
#include "horopter/slam.hpp"
#include "slam/plane_scene.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace horopter::slam;

namespace {

using namespace horopter::test_support::plane_scene;

}  // namespace

TEST(SlamStereoFrontEnd, TracksATranslatingHeadOverATexturedPlane) {
  const cv::Mat tex = texture();
  for (Variant var : {Variant::ErrorState, Variant::Quaternion, Variant::Motor}) {
    SlamOptions o;
    o.filter.variant = var;
    o.filter.sigma_accel = 0.5;
    o.filter.sigma_alpha = 0.5;
    HeadState h0;
    h0.v = Vec3(0.3, 0, 0);  // true velocity 0.3 m/s along x
    StereoSlam slam(parallel_calibration(), o, h0);
    const double dt = 0.05;
    int initialised_later = 0, accepted = 0;
    double max_err = 0;
    const int frames = 60;  // 0.9 m: the image moves 2.5 px per frame, 150 px in all
    for (int k = 0; k < frames; ++k) {
      const double tx = 0.3 * dt * k;
      const FrontEndReport r = slam.process(view(tex, tx - kB / 2), view(tex, tx + kB / 2), dt);
      if (k == 0) {
        EXPECT_GE(r.initialised, 10);
      }
      if (k > 0) initialised_later += r.initialised;
      accepted += r.update.accepted;
      if (k > 0) {
        EXPECT_FALSE(r.update.too_few_features) << "frame " << k;
      }
      const Vec3 p = translation_of(slam.filter().world_T_head());
      max_err = std::max(max_err, (p - Vec3(tx, 0, 0)).norm());
      EXPECT_GT(r.total_us, 0.0);
    }
    const horopter::cga::Motord p = slam.filter().world_T_head();
    const Eigen::AngleAxisd rot(rotation_of(p));
    std::printf("variant %d: final position error %.4f m (max %.4f), rotation %.4f deg, accepted %d, new later %d\n",
                static_cast<int>(var), (translation_of(p) - Vec3(0.3 * dt * (frames - 1), 0, 0)).norm(), max_err,
                rot.angle() * 180 / std::numbers::pi, accepted, initialised_later);
    // 0.885 m travelled; the scale comes from the 20 px disparity (0.5 px noise).
    EXPECT_LT(max_err, 0.03);
    EXPECT_LT(rot.angle(), 0.5 * std::numbers::pi / 180);
    EXPECT_GT(accepted, 15 * frames);
    EXPECT_GT(initialised_later, 0);  // features leaving the view were replaced from stereo
  }
}

TEST(SlamStereoFrontEnd, BadInputThrowsAndLeavesTheFilterUnchanged) {
  const cv::Mat tex = texture();
  StereoSlam slam(parallel_calibration());
  slam.process(view(tex, -kB / 2), view(tex, kB / 2), 0.05);
  ASSERT_GT(slam.filter().feature_count(), 0);
  const MatX P = slam.filter().covariance();
  const VecX h = slam.filter().head_parameters();
  const long frame = slam.filter().frame();
  auto unchanged = [&] {
    EXPECT_EQ(slam.filter().frame(), frame);
    EXPECT_EQ((slam.filter().covariance() - P).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((slam.filter().head_parameters() - h).cwiseAbs().maxCoeff(), 0.0);
  };
  cv::Mat small;
  cv::resize(view(tex, -kB / 2), small, cv::Size(320, 240));
  EXPECT_THROW(slam.process(small, view(tex, kB / 2), 0.05), horopter::InvalidArgument);
  unchanged();
  EXPECT_THROW(slam.process(view(tex, -kB / 2), cv::Mat(), 0.05), horopter::InvalidArgument);
  unchanged();
  cv::Mat f32;
  view(tex, -kB / 2).convertTo(f32, CV_32F);
  EXPECT_THROW(slam.process(f32, view(tex, kB / 2), 0.05), horopter::InvalidArgument);
  unchanged();
  EXPECT_THROW(slam.process(view(tex, -kB / 2), view(tex, kB / 2), std::nan("")), horopter::InvalidArgument);
  unchanged();
  const horopter::cga::Motord bad(horopter::cga::Motord::Base({2, 0, 0, 0, 0, 0, 0, 0}));  // not rigid
  EXPECT_THROW(slam.process(view(tex, -kB / 2), view(tex, kB / 2), 0.05, bad, slam.filter().rig().right().head_T_camera),
               horopter::InvalidArgument);
  unchanged();
  EXPECT_THROW(slam.process(view(tex, -kB / 2), view(tex, kB / 2), 0.05, slam.filter().rig().left().head_T_camera),
               horopter::InvalidArgument);  // only one of the two
  unchanged();
  // still works afterwards
  EXPECT_NO_THROW(slam.process(view(tex, -kB / 2), view(tex, kB / 2), 0.05));

  // A calibration that does not match the images.
  StereoSlam big(parallel_calibration(800, 600));
  EXPECT_THROW(big.process(view(tex, -kB / 2), view(tex, kB / 2), 0.05), horopter::InvalidArgument);
  EXPECT_EQ(big.filter().feature_count(), 0);
  EXPECT_EQ(big.frames_processed(), 0);
  // principal point outside the image / unknown size: refused at construction
  EXPECT_THROW(
      { StereoSlam s(parallel_calibration(320, 240)); },
      horopter::InvalidArgument);
  auto nosize = parallel_calibration();
  nosize.image_size.reset();
  EXPECT_THROW({ StereoSlam s(nosize); },
               horopter::InvalidArgument);
}
