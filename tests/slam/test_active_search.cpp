// Active search inside the innovation ellipse by ZNCC against the stored patch; frame checks.
#include "horopter/slam.hpp"
#include "horopter/slam/active_search.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <numbers>

#include "poses.hpp"

using namespace horopter;
using namespace horopter::slam;
using slamtest::pose;
using slamtest::vga;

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

TEST(SlamActiveSearch, UniquenessMarginRejectsARepeatedTexture) {
  // the patch's 11x11 neighbourhood copied 11 px to the right (a repeated texture):
  // two peaks of ZNCC 1, 11 px apart, both inside the 3-sigma ellipse
  cv::Mat img = texture(320, 240, 5);
  img(cv::Rect(195, 145, 11, 11)).clone().copyTo(img(cv::Rect(206, 145, 11, 11)));
  const auto patch = extract_patch(img, Vec2(200, 150), 5);
  ASSERT_TRUE(patch);
  const Eigen::Matrix2d S = Eigen::Matrix2d::Identity() * 16.0;  // 3 sigma = 12 px
  const Vec2 z(205.5, 150.0);
  EXPECT_FALSE(active_search(img, *patch, z, S, 3.0, 0.8, 60, 0.05));  // ambiguous: refused
  const auto r = active_search(img, *patch, z, S, 3.0, 0.8, 60, 0.0);  // the test off: a match
  ASSERT_TRUE(r);
  EXPECT_GT(r->score, 0.999);
  // without the copy the same search is unique
  const cv::Mat plain = texture(320, 240, 5);
  const auto u = active_search(plain, *patch, z, S, 3.0, 0.8, 60, 0.05);
  ASSERT_TRUE(u);
  EXPECT_NEAR(u->uv.x(), 200.0, 0.05);
  EXPECT_NEAR(u->uv.y(), 150.0, 0.05);
}

TEST(SlamActiveSearch, BadFramesAndInputs) {
  const camera::Rigd rig = camera::Rigd::from_stereo_calibration(vga(), vga(), Mat3::Identity(), Vec3(-0.1, 0, 0));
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

TEST(SlamPatchWarp, JacobianOfThePlaneMapping) {
  const camera::PinholeCamerad cam = vga();  // f = 500, (320, 240), no distortion
  cga::Motord src;                           // source camera at the origin looking along z
  const Vec3 X(0.0, 0.0, 4.0);
  // 1. moving halfway to the point along the ray: the patch now appears twice as large
  cga::Motord now = pose(Mat3::Identity(), Vec3(0, 0, 2.0));
  Eigen::Matrix2d A = patch_warp_jacobian(cam, src, cam, now, X);
  EXPECT_NEAR((A - 0.5 * Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  // 2. rolled by 30 deg about the optical axis: u_source = R(30 deg) u_now
  const double th = 30.0 * std::numbers::pi / 180.0;
  now = pose(Eigen::AngleAxisd(th, Vec3::UnitZ()).toRotationMatrix(), Vec3::Zero());
  A = patch_warp_jacobian(cam, src, cam, now, X);
  Eigen::Matrix2d Rz;
  Rz << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
  EXPECT_NEAR((A - Rz).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  // 3. general case with distortion: central differences of the two projections
  //    of points on the plane through X facing the source camera.
  const camera::PinholeCamerad c2(640, 480, {480, 470, 300, 250}, {-0.2, 0.05, 0.001, -0.002});
  const Mat3 src_R = Eigen::AngleAxisd(0.2, Vec3(0.3, 1, 0).normalized()).toRotationMatrix();
  src = pose(src_R, Vec3(0.1, -0.2, 0.0));
  now = pose(Eigen::AngleAxisd(-0.3, Vec3(0.1, 0.2, 1).normalized()).toRotationMatrix() * src_R, Vec3(0.8, 0.1, 1.2));
  const Vec3 P = apply(src, Vec3(0.4, -0.3, 3.5));
  A = patch_warp_jacobian(cam, src, c2, now, P);
  const Vec3 n = (P - translation_of(src)).normalized();
  const Vec3 e1 = n.cross(Vec3::UnitY()).normalized(), e2 = n.cross(e1);
  auto uv = [&](const camera::PinholeCamerad& c, const cga::Motord& T, double a, double b) {
    return c.project(apply(T.inverse(), P + a * e1 + b * e2));
  };
  const double h = 1e-5;
  Eigen::Matrix2d Us, Uc;
  Us.col(0) = (uv(cam, src, h, 0) - uv(cam, src, -h, 0)) / (2 * h);
  Us.col(1) = (uv(cam, src, 0, h) - uv(cam, src, 0, -h)) / (2 * h);
  Uc.col(0) = (uv(c2, now, h, 0) - uv(c2, now, -h, 0)) / (2 * h);
  Uc.col(1) = (uv(c2, now, 0, h) - uv(c2, now, 0, -h)) / (2 * h);
  const Eigen::Matrix2d A_num = Us * Uc.inverse();  // independent of the basis chosen in the plane
  EXPECT_LE((A - A_num).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, A.cwiseAbs().maxCoeff()));
  // behind the current camera: error
  now = pose(Mat3::Identity(), Vec3(0, 0, 5.0));
  EXPECT_THROW(patch_warp_jacobian(cam, src, cam, now, X), horopter::InvalidArgument);
}

TEST(SlamPatchWarp, WarpedPatchMatchesTheScaledView) {
  const cv::Mat img = texture(320, 240, 6);
  const Vec2 c(160.3, 119.6);
  const auto source = extract_patch(img, c, 15);
  ASSERT_TRUE(source);
  EXPECT_NEAR(source->centre.x(), 15.3, 1e-12);
  EXPECT_NEAR(source->centre.y(), 14.6, 1e-12);
  // The view now: the image magnified 1.8x about c (the point came closer).
  const double s = 1.8;
  cv::Mat now;
  const cv::Mat M = (cv::Mat_<double>(2, 3) << s, 0, (1 - s) * c.x(), 0, s, (1 - s) * c.y());
  cv::warpAffine(img, now, M, img.size(), cv::INTER_CUBIC);
  const auto warped = warp_patch(*source, Eigen::Matrix2d::Identity() / s, 5);
  ASSERT_TRUE(warped);
  EXPECT_EQ(warped->size, 11);
  const auto plain = extract_patch(img, c, 5);  // the unwarped template
  ASSERT_TRUE(plain);
  const Eigen::Matrix2d S = Eigen::Matrix2d::Identity() * 4.0;
  const auto rw = active_search(now, *warped, c + Vec2(1.2, -0.8), S, 3.0, 0.5);
  ASSERT_TRUE(rw);
  EXPECT_GT(rw->score, 0.97);
  EXPECT_NEAR(rw->uv.x(), c.x(), 0.2);
  EXPECT_NEAR(rw->uv.y(), c.y(), 0.2);
  const auto rp = active_search(now, *plain, c + Vec2(1.2, -0.8), S, 3.0, -1.0);
  ASSERT_TRUE(rp);
  EXPECT_LT(rp->score, rw->score - 0.05);  // without the warp the match is clearly worse (0.897 vs 0.992)
  // A warp reaching outside the stored patch cannot be predicted.
  EXPECT_FALSE(warp_patch(*source, Eigen::Matrix2d::Identity() * 3.5, 5));
  EXPECT_THROW(warp_patch(*source, Eigen::Matrix2d::Constant(std::nan("")), 5), horopter::InvalidArgument);
}

TEST(SlamFilterUpdate, NotSearchedFeaturesDoNotCountAsFailures) {
  const camera::Rigd rig = camera::Rigd::from_stereo_calibration(vga(), vga(), Mat3::Identity(), Vec3(-0.1, 0, 0));
  StereoEkf ekf(rig, FilterOptions{}, HeadState{}, Eigen::Matrix<double, 12, 12>::Identity() * 1e-6);
  const auto id = ekf.add_feature(Vec3(0.1, 0.0, 2.0), Mat3::Identity() * 1e-4);
  ASSERT_TRUE(id);
  UpdateReport r = ekf.update({}, {*id});
  EXPECT_EQ(r.predicted_in_view, 1);
  EXPECT_EQ(ekf.find_feature(*id)->failures, 0);
  r = ekf.update({});
  EXPECT_EQ(ekf.find_feature(*id)->failures, 1);
}

TEST(SlamConsensus, OneObservationHypothesesSeparateAWrongMatch) {
  // A map known in the world while the head was certain; then the head
  // drifts (prediction only: sigma 0.22 m, 1.3 deg) and comes back to see it,
  // 4 cm off its estimate: five correct stereo matches and one 15 px off.
  const camera::Rigd rig = camera::Rigd::from_stereo_calibration(vga(), vga(), Mat3::Identity(), Vec3(-0.1, 0, 0));
  const Eigen::Matrix<double, 12, 12> P0 = Eigen::Matrix<double, 12, 12>::Identity() * 1e-10;
  FilterOptions fo;
  fo.sigma_pixel = 0.5;
  fo.sigma_accel = 0.1;
  fo.sigma_alpha = 0.01;
  StereoEkf ekf(rig, fo, HeadState{}, P0);
  const std::vector<Vec3> pts = {{-0.6, -0.3, 3.0}, {0.5, -0.2, 2.5}, {0.1, 0.4, 4.0},
                                 {-0.3, 0.2, 2.0}, {0.7, 0.3, 3.5}, {0.0, -0.5, 3.0}};
  std::vector<int> ids;
  for (const Vec3& p : pts) ids.push_back(*ekf.add_feature(p, Mat3::Identity() * 1e-8));
  ekf.predict(1.0);
  ekf.predict(1.0);
  ASSERT_NEAR(ekf.pose_covariance()(3, 3), 0.05, 1e-3);
  const cga::Motord world_T_head_true = pose(Mat3::Identity(), Vec3(0.04, -0.01, 0.02));
  std::vector<StereoObservation> obs;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec3 Xh = apply(world_T_head_true.inverse(), pts[k]);
    StereoObservation o;
    o.id = ids[k];
    o.has_left = o.has_right = true;
    o.left = rig.left().model.project(apply(rig.left().head_T_camera.inverse(), Xh));
    o.right = rig.right().model.project(apply(rig.right().head_T_camera.inverse(), Xh));
    if (k == 2) {  // the wrong match (e.g. a repeated texture), in both images
      o.left.x() += 15;
      o.right.x() += 15;
    }
    obs.push_back(o);
  }
  // The prediction error of the correct matches (5-11 px) exceeds the threshold
  // before any hypothesis: the support really comes from the one-observation updates.
  const auto pred0 = ekf.predict_measurement(ids[0]);
  ASSERT_TRUE(pred0);
  EXPECT_GT((obs[0].left - pred0->z.head<2>()).norm(), 7.0);
  const VecX head_before = ekf.head_parameters();
  const std::vector<int> all = {0, 1, 2, 3, 4, 5};
  const std::vector<int> support = ekf.consensus(obs, all, 2.0);
  EXPECT_EQ(support, (std::vector<int>{0, 1, 3, 4, 5}));
  // Only the wrong match as hypothesis: it explains nothing but itself.
  EXPECT_EQ(ekf.consensus(obs, {2}, 2.0), (std::vector<int>{2}));
  // The filter is unchanged; bad arguments throw.
  EXPECT_EQ(ekf.head_parameters(), head_before);
  EXPECT_THROW((void)ekf.consensus(obs, {7}, 2.0), horopter::InvalidArgument);
  EXPECT_THROW((void)ekf.consensus(obs, all, 0.0), horopter::InvalidArgument);
}
