// Real rectified pairs with ground-truth disparity (Middlebury via Debian
// packages): aloe (opencv-doc, Middlebury 2006, full size, 8-bit GT in
// pixels, 0 = unknown) and motorcycle (python3-skimage, Middlebury 2014
// quarter size, float GT, inf/NaN = unknown). Convention: x_right = x_left - d.
// Canny points with ground truth are matched by our ZNCC matcher and compared
// with cv::StereoSGBM set up as OpenCV's samples/cpp/stereo_match.cpp.
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/detail/grey.hpp"
#include "stereo_data.hpp"

using namespace horopter::stereo;
using namespace stereo_test;

namespace {

struct Scores {
  std::size_t points = 0, matched = 0, sgbm_valid = 0, common = 0;
  double ours_gt1 = 0, ours_gt2 = 0, sgbm_gt1 = 0, sgbm_gt2 = 0;  // shares on common points
  double ours_all_gt1 = 0, ours_all_gt2 = 0, ours_mae = 0, sgbm_mae = 0;
};

/// cv::StereoSGBM exactly as samples/cpp/stereo_match.cpp (default block
/// size 3, colour images, MODE_SGBM) for numDisparities = num_disp.
cv::Mat sgbm_disparity(const cv::Mat& lc, const cv::Mat& rc, int num_disp) {
  const int win = 3, cn = lc.channels();
  auto sgbm = cv::StereoSGBM::create(0, num_disp, win);
  sgbm->setPreFilterCap(63);
  sgbm->setBlockSize(win);
  sgbm->setP1(8 * cn * win * win);
  sgbm->setP2(32 * cn * win * win);
  sgbm->setMinDisparity(0);
  sgbm->setNumDisparities(num_disp);
  sgbm->setUniquenessRatio(10);
  sgbm->setSpeckleWindowSize(100);
  sgbm->setSpeckleRange(32);
  sgbm->setDisp12MaxDiff(1);
  sgbm->setMode(cv::StereoSGBM::MODE_SGBM);
  cv::Mat d16;
  sgbm->compute(lc, rc, d16);
  cv::Mat d;
  d16.convertTo(d, CV_32F, 1.0 / 16);
  return d;  // < 0: no disparity
}

std::size_t max_points() { return 6000; }  // also under the sanitizers (about 4 s there)

Scores evaluate(const char* name, const cv::Mat& lc, const cv::Mat& rc, const cv::Mat& gt, int num_disp,
                const ZnccParams& params) {
  const cv::Mat lg = horopter::detail::to_grey(lc, "Middlebury"), rg = horopter::detail::to_grey(rc, "Middlebury");
  std::vector<cv::Point2f> all = canny_points(lg, cv::Rect(0, 0, lg.cols, lg.rows));
  std::vector<cv::Point2f> with_gt;
  for (const auto& p : all) {
    const float g = gt.at<float>(static_cast<int>(p.y), static_cast<int>(p.x));
    if (std::isfinite(g) && g > 0) with_gt.push_back(p);
  }
  // Even subsample (every k-th point in row-major order) to keep the test fast.
  std::vector<cv::Point2f> pts;
  const std::size_t step = std::max<std::size_t>(1, (with_gt.size() + max_points() - 1) / max_points());
  for (std::size_t i = 0; i < with_gt.size(); i += step) pts.push_back(with_gt[i]);
  const cv::Mat sg = sgbm_disparity(lc, rc, num_disp);
  MatchStats st;
  const auto m = ZnccMatcher(lg, rg, params).match_rectified(pts, &st);
  Scores s;
  s.points = pts.size();
  s.matched = m.size();
  std::vector<char> has(pts.size(), 0);
  std::vector<float> ours(pts.size(), 0.f);
  for (const auto& x : m) has[x.index] = 1, ours[x.index] = x.disparity;
  std::size_t o1 = 0, o2 = 0, s1 = 0, s2 = 0, a1 = 0, a2 = 0, o1e = 0, s1e = 0;
  double oabs = 0, sabs = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const int x = static_cast<int>(pts[i].x), y = static_cast<int>(pts[i].y);
    const double g = gt.at<float>(y, x);
    const double sd = sg.at<float>(y, x);
    if (sd >= 0) ++s.sgbm_valid;
    if (has[i]) {
      const double e = std::abs(ours[i] - g);
      a1 += e > 1;
      a2 += e > 2;
    }
    if (!has[i] || sd < 0) continue;
    ++s.common;
    const double eo = std::abs(ours[i] - g), es = std::abs(sd - g);
    o1 += eo > 1, o2 += eo > 2, s1 += es > 1, s2 += es > 2;
    o1e += eo >= 1, s1e += es >= 1;  // ties at exactly 1 px counted as errors (integer GT, SGBM's 1/16 grid)
    oabs += eo, sabs += es;
  }
  const double c = static_cast<double>(std::max<std::size_t>(1, s.common));
  s.ours_gt1 = o1 / c, s.ours_gt2 = o2 / c, s.sgbm_gt1 = s1 / c, s.sgbm_gt2 = s2 / c;
  s.ours_mae = oabs / c, s.sgbm_mae = sabs / c;
  s.ours_all_gt1 = a1 / static_cast<double>(std::max<std::size_t>(1, s.matched));
  s.ours_all_gt2 = a2 / static_cast<double>(std::max<std::size_t>(1, s.matched));
  std::printf("[stereo] %s: %zu Canny points with GT (of %zu), ours matched %zu (coverage %.1f%%), SGBM(%d) valid %zu (%.1f%%), common %zu\n"
              "[stereo] %s common points: ours >1px %.2f%% >2px %.2f%% MAE %.3f | SGBM >1px %.2f%% >2px %.2f%% MAE %.3f; ours on all its matches >1px %.2f%% >2px %.2f%%\n"
              "[stereo] %s common points with error >= 1 px (ties at 1 px counted): ours %zu, SGBM %zu\n"
              "[stereo] %s rejections: border %zu no_texture %zu low_score %zu at_bound %zu not_unique %zu lr %zu depth_edge %zu\n",
              name, s.points, with_gt.size(), s.matched, 100.0 * s.matched / s.points, num_disp, s.sgbm_valid,
              100.0 * s.sgbm_valid / s.points, s.common, name, 100 * s.ours_gt1, 100 * s.ours_gt2, s.ours_mae,
              100 * s.sgbm_gt1, 100 * s.sgbm_gt2, s.sgbm_mae, 100 * s.ours_all_gt1, 100 * s.ours_all_gt2, name, o1e, s1e, name,
              st.border, st.no_texture, st.low_score, st.at_bound, st.not_unique, st.lr_failed, st.depth_edge);
  return s;
}

int round_up16(double d) { return (static_cast<int>(std::ceil(d)) + 1 + 15) / 16 * 16; }

/// The matcher settings of these tests: the middlebury preset (docs/stereo.md)
/// with d in [0, numDisparities - 1] like SGBM.
ZnccParams middlebury_params(int num_disp) { return ZnccParams::middlebury(0, num_disp - 1); }

const Scores& aloe() {
  static const Scores s = [] {
    const cv::Mat lc = cv::imread(cache("aloe/aloeL.jpg").string(), cv::IMREAD_COLOR);
    const cv::Mat rc = cv::imread(cache("aloe/aloeR.jpg").string(), cv::IMREAD_COLOR);
    const cv::Mat gt8 = cv::imread(cache("aloe/aloeGT.png").string(), cv::IMREAD_GRAYSCALE);
    if (lc.empty() || rc.empty() || gt8.empty() || gt8.size() != lc.size()) throw std::runtime_error("aloe data unreadable");
    cv::Mat gt;
    gt8.convertTo(gt, CV_32F);  // pixels, 0 = unknown
    double gmax = 0;
    cv::minMaxLoc(gt, nullptr, &gmax);
    const int nd = round_up16(gmax);
    return evaluate("aloe", lc, rc, gt, nd, middlebury_params(nd));
  }();
  return s;
}

const Scores& motorcycle() {
  static const Scores s = [] {
    const cv::Mat lc = cv::imread(cache("motorcycle/motorcycle_left.png").string(), cv::IMREAD_COLOR);
    const cv::Mat rc = cv::imread(cache("motorcycle/motorcycle_right.png").string(), cv::IMREAD_COLOR);
    const cv::Mat gt = read_npz_first_array(cache("motorcycle/motorcycle_disp.npz"));  // inf = unknown
    if (lc.empty() || rc.empty() || gt.size() != lc.size()) throw std::runtime_error("motorcycle data unreadable");
    double gmax = 0;
    const cv::Mat finite_mask = (gt == gt) & (gt < 1e6);
    cv::minMaxLoc(gt, nullptr, &gmax, nullptr, nullptr, finite_mask);
    const int nd = round_up16(gmax);
    return evaluate("motorcycle", lc, rc, gt, nd, middlebury_params(nd));
  }();
  return s;
}

}  // namespace

TEST(Middlebury, AloeCoverageAndTwoPixelErrorsNotAboveSgbm) {
  STEREO_REQUIRE(cache("aloe/aloeGT.png"));
  const Scores& s = aloe();
  EXPECT_GE(static_cast<double>(s.matched) / s.points, 0.60);
  EXPECT_GT(s.common, s.points / 2);
  EXPECT_LE(s.ours_gt2, s.sgbm_gt2);  // the criterion, > 2 px
}

TEST(Middlebury, MotorcycleCoverageAndTwoPixelErrorsNotAboveSgbm) {
  STEREO_REQUIRE(cache("motorcycle/motorcycle_disp.npz"));
  const Scores& s = motorcycle();
  EXPECT_GE(static_cast<double>(s.matched) / s.points, 0.60);
  EXPECT_GT(s.common, s.points / 2);
  EXPECT_LE(s.ours_gt2, s.sgbm_gt2);
}

// The criterion for > 1 px: on the common points our share must not
// exceed SGBM's. Motorcycle (float GT): 109 vs 110 of 3272 points.
TEST(Middlebury, MotorcycleOnePixelErrorsNotAboveSgbm) {
  STEREO_REQUIRE(cache("motorcycle/motorcycle_disp.npz"));
  EXPECT_LE(motorcycle().ours_gt1, motorcycle().sgbm_gt1);
}

// Aloe: 27 vs 27 of 3004 points, met with no margin (docs/results.md). Aloe's
// ground truth is whole pixels and SGBM's output a 1/16 px grid: 66 of SGBM's
// disparities on these points lie exactly 1.000 px from the GT, which "> 1 px"
// does not count (with ties counted: ours 29, SGBM 93).
TEST(Middlebury, AloeOnePixelErrorsNotAboveSgbm) {
  STEREO_REQUIRE(cache("aloe/aloeGT.png"));
  EXPECT_LE(aloe().ours_gt1, aloe().sgbm_gt1);
}
