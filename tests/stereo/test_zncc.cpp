// ZNCC epipolar matching on the held-out real chessboard pairs 12, 13, 14
// against findChessboardCorners + cornerSubPix in the right image,
// plus exact checks on synthetic shifts.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"
#include "stereo_data.hpp"

using namespace horopter::stereo;
using namespace stereo_test;

namespace {

/// Board corners of the left and right image in the same order (the
/// detector may number a board from either end).
bool same_order(const std::vector<cv::Point2f>& l, std::vector<cv::Point2f>& r, double max_dy = 3.0) {
  auto err = [&](bool rev) {
    double e = 0;
    for (std::size_t k = 0; k < l.size(); ++k) e += std::abs(l[k].y - r[rev ? r.size() - 1 - k : k].y);
    return e / static_cast<double>(l.size());
  };
  if (err(true) < err(false)) std::reverse(r.begin(), r.end());
  return err(false) < max_dy;
}

/// Disparity interval from the board's apparent size in the LEFT image only
/// (the paper's depth prior "of one object's fixed point"): Z ~ f s / pitch,
/// d0 = f B / Z; the interval is d0 +- 40% (narrower than the 2-square period
/// at which a chessboard corner repeats itself).
std::pair<int, int> interval_from_board(const std::vector<cv::Point2f>& l, const Rectification& rect) {
  double pitch = 0;
  int n = 0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c + 1 < 9; ++c, ++n) pitch += cv::norm(l[static_cast<std::size_t>(r * 9 + c + 1)] - l[static_cast<std::size_t>(r * 9 + c)]);
  pitch /= n;
  const double f = rect.P1.at<double>(0, 0);
  const double fB = -rect.P2.at<double>(0, 3);  // = f * baseline
  const double Z = f * 0.025 / pitch;
  const double d0 = fB / Z;
  return {static_cast<int>(std::floor(d0 * 0.6)), static_cast<int>(std::ceil(d0 * 1.4))};
}

double plane_rms(const std::vector<Eigen::Vector3d>& p) { return fit_plane_least_squares(p).rms; }

double mean_neighbour_distance(const std::vector<Eigen::Vector3d>& p) {
  double s = 0;
  int n = 0;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 9; ++c) {
      const auto i = static_cast<std::size_t>(r * 9 + c);
      if (c + 1 < 9) s += (p[i + 1] - p[i]).norm(), ++n;
      if (r + 1 < 6) s += (p[i + 9] - p[i]).norm(), ++n;
    }
  return s / n;
}

/// Smooth random texture: uniform noise in [0, 255), Gaussian blur, stretched back to [0, 255] (float).
cv::Mat smooth_texture(int rows, int cols, int seed, double blur) {
  cv::Mat t(rows, cols, CV_32F);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  rng.fill(t, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(t, t, cv::Size(0, 0), blur);
  cv::normalize(t, t, 0, 255, cv::NORM_MINMAX);
  return t;
}

/// Mean absolute disparity error of the matches against truth(index).
template <class Truth>
double mean_abs_error(const std::vector<Match>& m, Truth truth) {
  double s = 0;
  for (const auto& x : m) s += std::abs(x.disparity - truth(x.index));
  return m.empty() ? 1e9 : s / static_cast<double>(m.size());
}

}  // namespace

TEST(ZnccMatcher, SyntheticShiftIsRecoveredExactly) {
  // A real texture (the left chessboard image) shifted by 7 px: every
  // textured point must match at disparity 7 with score ~1.
  STEREO_REQUIRE(cache(pair_name("left", 1)));
  const cv::Mat l = read_grey(cache(pair_name("left", 1)));
  cv::Mat r = cv::Mat::zeros(l.size(), l.type());
  l(cv::Rect(7, 0, l.cols - 7, l.rows)).copyTo(r(cv::Rect(0, 0, l.cols - 7, l.rows)));
  const auto pts = shi_tomasi_corners(l, cv::Rect(100, 50, 440, 380), {200, 0.01, 8, 3});
  ASSERT_GT(pts.size(), 50u);
  ZnccParams p;
  p.d_min = 0;
  p.d_max = 20;
  MatchStats st;
  p.subpixel = false;
  const auto m = ZnccMatcher(l, r, p).match_rectified(pts, &st);
  EXPECT_GE(m.size(), pts.size() * 9 / 10);
  for (const auto& x : m) {
    EXPECT_EQ(x.disparity, 7.0f);
    EXPECT_GT(x.score, 0.999f);
    EXPECT_FLOAT_EQ(x.right.y, x.left.y);
    EXPECT_FLOAT_EQ(x.right.x, x.left.x - 7.0f);
  }
  // With the parabola the peak moves by less than 0.2 px: ZNCC peaks of sharp
  // corners are V-shaped rather than parabolic (a known bias of the fit).
  p.subpixel = true;
  const auto ms = ZnccMatcher(l, r, p).match_rectified(pts);
  EXPECT_EQ(ms.size(), m.size());
  for (const auto& x : ms) EXPECT_NEAR(x.disparity, 7.0, 0.2);
  // A flat image has no texture: nothing is matched.
  const cv::Mat flat(l.size(), CV_8U, cv::Scalar(90));
  MatchStats st2;
  EXPECT_TRUE(ZnccMatcher(flat, flat, p).match_rectified(pts, &st2).empty());
  EXPECT_EQ(st2.no_texture, pts.size());
}

TEST(ZnccMatcher, SubPixelShiftOfASmoothImage) {
  // A smooth random texture shifted by 4.3 px (cubic resampling): the
  // sub-pixel refinement must land within 0.15 px.
  const cv::Mat noise = smooth_texture(240, 320, 7, 2.0);
  cv::Mat shifted;
  const cv::Mat A = (cv::Mat_<double>(2, 3) << 1, 0, -4.3, 0, 1, 0);
  cv::warpAffine(noise, shifted, A, noise.size(), cv::INTER_CUBIC);
  std::vector<cv::Point2f> pts;
  for (int y = 30; y < 210; y += 15)
    for (int x = 60; x < 300; x += 15) pts.emplace_back(static_cast<float>(x) + 0.25f, static_cast<float>(y) + 0.5f);
  ZnccParams p;
  p.d_min = 0;
  p.d_max = 12;
  const auto m = ZnccMatcher(noise, shifted, p).match_rectified(pts);
  ASSERT_GE(m.size(), pts.size() * 9 / 10);
  double worst = 0;
  for (const auto& x : m) worst = std::max(worst, std::abs(x.disparity - 4.3));
  std::printf("[stereo] synthetic 4.3 px shift: %zu/%zu matched, worst error %.3f px\n", m.size(), pts.size(), worst);
  EXPECT_LT(worst, 0.15);
}

TEST(ZnccMatcher, HeldOutChessboardCornersMatchCornerSubPix) {
  STEREO_REQUIRE(cache(pair_name("left", 12)));
  const auto& cal = training_calibration();
  const Rectification rect = make_rectification(cal.calib);
  const Eigen::Matrix4d Q = [&] {
    Eigen::Matrix4d q;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) q(r, c) = rect.Q.at<double>(r, c);
    return q;
  }();
  int within = 0, total = 0;
  for (int id : held_out_ids()) {
    const auto [l, r] = rectify_pair(rect, read_grey(cache(pair_name("left", id))), read_grey(cache(pair_name("right", id))));
    auto cl = find_chessboard(l, {9, 6});
    auto cr = find_chessboard(r, {9, 6});
    ASSERT_TRUE(cl && cr) << "pair " << id;
    ASSERT_TRUE(same_order(*cl, *cr)) << "pair " << id;
    const auto [dmin, dmax] = interval_from_board(*cl, rect);
    ZnccParams p;
    p.d_min = dmin;
    p.d_max = dmax;
    MatchStats st;
    const auto m = ZnccMatcher(l, r, p).match_rectified(*cl, &st);
    std::vector<Eigen::Vector3d> ours, ref;
    double worst = 0;
    int ok = 0;
    for (const auto& x : m) {
      const cv::Point2f& ref_r = (*cr)[x.index];
      const double e = std::abs(x.right.x - ref_r.x);  // along the epipolar line (the row)
      worst = std::max(worst, e);
      ok += e <= 0.5;
    }
    within += ok;
    total += 54;
    // Boards triangulated from our matches and from cornerSubPix in both images.
    bool all = m.size() == 54;
    if (all) {
      for (const auto& x : m) {
        const cv::Point2f& ref_r = (*cr)[x.index];
        ours.push_back(triangulate_disparity(Q, x.left.x, x.left.y, x.disparity, 0.3)->X);
        ref.push_back(triangulate_disparity(Q, x.left.x, x.left.y, x.left.x - ref_r.x, 0.3)->X);
      }
      const double rms_o = plane_rms(ours), rms_r = plane_rms(ref);
      const double nd_o = mean_neighbour_distance(ours), nd_r = mean_neighbour_distance(ref);
      std::printf("[stereo] pair %d: d in [%d,%d], matched %zu/54, within 0.5 px %d, worst %.3f px; plane RMS ours %.3f mm ref %.3f mm (ratio %.3f); neighbour distance ours %.3f mm ref %.3f mm (%.2f%%)\n",
                  id, dmin, dmax, m.size(), ok, worst, rms_o * 1e3, rms_r * 1e3, rms_o / rms_r, nd_o * 1e3, nd_r * 1e3,
                  100 * (nd_o / nd_r - 1));
      EXPECT_LE(rms_o, 1.2 * rms_r) << "pair " << id;
      EXPECT_NEAR(nd_o / nd_r, 1.0, 0.02) << "pair " << id;
    } else {
      std::printf("[stereo] pair %d: matched %zu/54 (border %zu low %zu bound %zu unique %zu lr %zu)\n", id, m.size(),
                  st.border, st.low_score, st.at_bound, st.not_unique, st.lr_failed);
    }
    EXPECT_TRUE(all) << "pair " << id << ": every corner must be matched to compare the boards";
  }
  std::printf("[stereo] held-out pairs 12,13,14: %d/%d corners within 0.5 px of cornerSubPix\n", within, total);
  EXPECT_GE(within, 154);
}

TEST(ZnccMatcher, UnrectifiedThroughFundamentalMatrix) {
  // Undistorted (not rectified) held-out pairs: search along F x_left.
  STEREO_REQUIRE(cache(pair_name("left", 12)));
  const auto& cal = training_calibration();
  const cv::Matx33d F(cal.calib.F);
  int within = 0, total = 0;
  for (int id : held_out_ids()) {
    const cv::Mat raw_l = read_grey(cache(pair_name("left", id))), raw_r = read_grey(cache(pair_name("right", id)));
    cv::Mat l, r;
    cv::undistort(raw_l, l, cal.calib.M1, cal.calib.D1, cal.calib.M1);
    cv::undistort(raw_r, r, cal.calib.M2, cal.calib.D2, cal.calib.M2);
    // Corners found in the raw images (the undistorted ones lose the board
    // edge), mapped into the undistorted images.
    auto cl = find_chessboard(raw_l, {9, 6});
    auto cr = find_chessboard(raw_r, {9, 6});
    ASSERT_TRUE(cl && cr) << "pair " << id;
    cv::undistortPoints(std::vector<cv::Point2f>(*cl), *cl, cal.calib.M1, cal.calib.D1, cv::noArray(), cal.calib.M1);
    cv::undistortPoints(std::vector<cv::Point2f>(*cr), *cr, cal.calib.M2, cal.calib.D2, cv::noArray(), cal.calib.M2);
    ASSERT_TRUE(same_order(*cl, *cr, 40.0)) << "pair " << id;
    double dsum = 0;  // interval from the left board only, as above (raw x difference)
    const double f = cal.calib.M1.at<double>(0, 0);
    double pitch = 0;
    for (int c = 0; c + 1 < 9; ++c) pitch += cv::norm((*cl)[static_cast<std::size_t>(c + 1)] - (*cl)[static_cast<std::size_t>(c)]);
    pitch /= 8;
    dsum = f * cv::norm(cal.calib.T) / (f * 0.025 / pitch);
    ZnccParams p = ZnccParams::epipolar();
    p.d_min = static_cast<int>(std::floor(dsum * 0.6));
    p.d_max = static_cast<int>(std::ceil(dsum * 1.4));
    const auto m = ZnccMatcher(l, r, p).match_epipolar(*cl, F);
    int ok = 0;
    for (const auto& x : m) {
      const double e = cv::norm(x.right - (*cr)[x.index]);
      ok += e <= 0.5;
      const cv::Vec3d line = F * cv::Vec3d(x.left.x, x.left.y, 1);
      EXPECT_NEAR(line.dot(cv::Vec3d(x.right.x, x.right.y, 1)) / std::hypot(line[0], line[1]), 0.0, 1e-3);
    }
    std::printf("[stereo] F path pair %d: matched %zu/54, %d within 0.5 px\n", id, m.size(), ok);
    within += ok;
    total += 54;
  }
  EXPECT_GE(within, total * 9 / 10);
}

TEST(ZnccMatcher, WindowConsistencyRejectsDepthEdges) {
  // Synthetic fronto-parallel scene: a textured foreground rectangle at
  // disparity 15 in front of a textured background at disparity 5.
  const cv::Mat B = smooth_texture(240, 340, 1, 1.5), Fg = smooth_texture(240, 340, 2, 1.5);
  const cv::Rect fg(120, 60, 80, 120);
  cv::Mat L(240, 320, CV_32F), R(240, 320, CV_32F);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      L.at<float>(y, x) = fg.contains({x, y}) ? Fg.at<float>(y, x) : B.at<float>(y, x);
      R.at<float>(y, x) = fg.contains({x + 15, y}) ? Fg.at<float>(y, x + 15) : B.at<float>(y, x + 5);
    }
  std::vector<cv::Point2f> pts;
  std::vector<float> truth;
  for (int y = 70; y <= 170; y += 5)
    for (int x = 90; x < 230; ++x) {
      const bool in_fg = fg.contains({x, y});
      if (!in_fg && fg.contains({x - 5 + 15, y})) continue;  // background occluded in the right image
      pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
      truth.push_back(in_fg ? 15.f : 5.f);
    }
  ZnccParams p;
  p.d_min = 0;
  p.d_max = 24;
  auto wrong = [&](const std::vector<Match>& m) {
    int n = 0;
    for (const auto& x : m) n += std::abs(x.disparity - truth[x.index]) > 1.f;
    return n;
  };
  const auto plain = ZnccMatcher(L, R, p).match_rectified(pts);
  p.shiftable_windows = 2;
  p.window_consistency = true;
  MatchStats st;
  const auto checked = ZnccMatcher(L, R, p).match_rectified(pts, &st);
  std::printf("[stereo] depth edge: %zu points; plain %zu matched, %d wrong by > 1 px; window consistency %zu matched, %d wrong, %zu rejected as depth edges\n",
              pts.size(), plain.size(), wrong(plain), checked.size(), wrong(checked), st.depth_edge);
  EXPECT_GT(wrong(plain), 10);     // the centred window fattens the foreground
  EXPECT_LE(wrong(checked), 2);    // the shifted windows catch the edge
  EXPECT_GT(st.depth_edge, 20u);
  EXPECT_GE(checked.size(), pts.size() * 7 / 10);  // interior points are kept
}


TEST(ZnccMatcher, SlantedRefinementRecoversASlantedPlane) {
  // Right image of a plane whose disparity is linear in the left image,
  // d(x, y) = d0 + a (x - x0) + b (y - y0) (a = 0.15 px/px: the disparity
  // changes by 1.8 px across a 13x13 window): x_r = x_l - d(x_l, y), so the
  // right pixel x_r shows the left sample x_l = (x_r + d0 - a x0 + b (y - y0)) / (1 - a).
  const double d0 = 9.0, a = 0.15, b = 0.05, x0 = 160, y0 = 120;
  const cv::Mat L = smooth_texture(240, 320, 11, 1.5);
  cv::Mat mapx(L.size(), CV_32F), mapy(L.size(), CV_32F), R;
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      mapx.at<float>(y, x) = static_cast<float>((x + d0 - a * x0 + b * (y - y0)) / (1 - a));
      mapy.at<float>(y, x) = static_cast<float>(y);
    }
  cv::remap(L, R, mapx, mapy, cv::INTER_CUBIC, cv::BORDER_REFLECT);
  std::vector<cv::Point2f> pts;
  std::vector<double> truth;
  for (int y = 40; y <= 200; y += 8)
    for (int x = 60; x <= 260; x += 8) {
      pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
      truth.push_back(d0 + a * (x - x0) + b * (y - y0));
    }
  ZnccParams p;
  p.d_min = -10;
  p.d_max = 40;
  p.half_window = 4;
  p.subpixel_half_window = 6;
  p.uniqueness = 0;  // neighbouring candidates of a slanted window score alike
  const auto fronto = ZnccMatcher(L, R, p).match_rectified(pts);
  p.slanted_subpixel = true;
  const auto slanted = ZnccMatcher(L, R, p).match_rectified(pts);
  auto t = [&](std::size_t i) { return truth[i]; };
  const double ef = mean_abs_error(fronto, t), es = mean_abs_error(slanted, t);
  std::printf("[stereo] slanted plane (a = %.2f, b = %.2f px/px): %zu points; fronto-parallel 13x13 refinement %zu matched, mean |error| %.4f px; slanted %zu matched, %.4f px\n",
              a, b, pts.size(), fronto.size(), ef, slanted.size(), es);
  ASSERT_GE(slanted.size(), pts.size() * 9 / 10);
  EXPECT_LT(es, 0.05);
  EXPECT_LT(es, 0.5 * ef);
  // The same with the search window (9x9) as refinement window.
  p.subpixel_half_window = 0;
  const auto slanted9 = ZnccMatcher(L, R, p).match_rectified(pts);
  const double es9 = mean_abs_error(slanted9, t);
  std::printf("[stereo] slanted plane, 9x9 slanted refinement: %zu matched, mean |error| %.4f px\n", slanted9.size(), es9);
  EXPECT_LT(es9, 0.05);
}

TEST(ZnccMatcher, RobustRefinementNearADepthEdge) {
  // A textured foreground band at disparity 12.4 over a background at 4.7
  // (fractional, cubic resampling). Points 2-5 px from the vertical edges,
  // where a 13x13 refinement window reaches across the edge: the Cauchy
  // weights must pull the estimate back to the point's own surface.
  const double dfg = 12.4, dbg = 4.7;
  const cv::Mat Bt = smooth_texture(240, 360, 21, 1.5), Ft = smooth_texture(240, 360, 22, 1.5);
  const int fx0 = 140, fx1 = 220;  // foreground columns in the left image
  cv::Mat L(240, 320, CV_32F), R(240, 320, CV_32F), Fs, Bs;
  const cv::Mat Af = (cv::Mat_<double>(2, 3) << 1, 0, dfg, 0, 1, 0), Ab = (cv::Mat_<double>(2, 3) << 1, 0, dbg, 0, 1, 0);
  cv::warpAffine(Ft, Fs, Af, Ft.size(), cv::INTER_CUBIC | cv::WARP_INVERSE_MAP);  // Fs(x) = Ft(x + dfg)
  cv::warpAffine(Bt, Bs, Ab, Bt.size(), cv::INTER_CUBIC | cv::WARP_INVERSE_MAP);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      const bool fg = x >= fx0 && x < fx1;
      L.at<float>(y, x) = fg ? Ft.at<float>(y, x) : Bt.at<float>(y, x);
      // Right: the foreground occupies [fx0 - dfg, fx1 - dfg).
      const double xl_fg = x + dfg;
      R.at<float>(y, x) = (xl_fg >= fx0 && xl_fg < fx1) ? Fs.at<float>(y, x) : Bs.at<float>(y, x);
    }
  std::vector<cv::Point2f> pts;
  std::vector<double> truth;
  for (int y = 30; y <= 210; y += 4)
    for (int off = 2; off <= 5; ++off) {
      pts.emplace_back(static_cast<float>(fx0 + off), static_cast<float>(y));  // foreground, left edge
      truth.push_back(dfg);
      pts.emplace_back(static_cast<float>(fx1 - 1 - off), static_cast<float>(y));  // foreground, right edge
      truth.push_back(dfg);
      pts.emplace_back(static_cast<float>(fx1 + off + 8), static_cast<float>(y));  // background right of it (visible)
      truth.push_back(dbg);
    }
  ZnccParams p;
  p.d_min = 0;
  p.d_max = 24;
  p.half_window = 4;
  p.subpixel_half_window = 6;
  p.uniqueness = 0;
  const auto plain = ZnccMatcher(L, R, p).match_rectified(pts);
  p.robust_subpixel = 2.385;
  const auto robust = ZnccMatcher(L, R, p).match_rectified(pts);
  auto t = [&](std::size_t i) { return truth[i]; };
  const double ep = mean_abs_error(plain, t), er = mean_abs_error(robust, t);
  auto over = [&](const std::vector<Match>& m, double e) {
    int n = 0;
    for (const auto& x : m) n += std::abs(x.disparity - truth[x.index]) > e;
    return n;
  };
  std::printf("[stereo] depth edge, 13x13 refinement: %zu points; unweighted %zu matched, mean |error| %.4f px, > 0.25 px %d, > 0.5 px %d, > 1 px %d; Cauchy-weighted %zu matched, %.4f px, %d, %d, %d\n",
              pts.size(), plain.size(), ep, over(plain, 0.25), over(plain, 0.5), over(plain, 1), robust.size(), er,
              over(robust, 0.25), over(robust, 0.5), over(robust, 1));
  ASSERT_GE(robust.size(), pts.size() * 8 / 10);
  EXPECT_LT(er, 0.8 * ep);                                // measured 0.199 vs 0.277 px
  EXPECT_LT(over(robust, 0.25), over(plain, 0.25) / 2);   // 53 vs 118
  EXPECT_LT(over(robust, 0.5), over(plain, 0.5) / 2);     // 22 vs 58
}

TEST(ZnccMatcher, RejectsBadSubpixelParameters) {
  const cv::Mat img = smooth_texture(60, 80, 3, 1.5);
  ZnccParams p;
  p.subpixel_half_window = -1;
  EXPECT_THROW(ZnccMatcher(img, img, p), horopter::InvalidArgument);
  p.subpixel_half_window = 33;
  EXPECT_THROW(ZnccMatcher(img, img, p), horopter::InvalidArgument);
  p = ZnccParams{};
  p.robust_subpixel = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ZnccMatcher(img, img, p), horopter::InvalidArgument);
  p.robust_subpixel = -1;
  EXPECT_THROW(ZnccMatcher(img, img, p), horopter::InvalidArgument);
  p = ZnccParams{};
  p.subpixel_iterations = -1;
  EXPECT_THROW(ZnccMatcher(img, img, p), horopter::InvalidArgument);
}

namespace {
// The message of the InvalidArgument that f throws ("" when none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const horopter::InvalidArgument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ZnccMatcher, RejectsFieldsThatTheOtherFieldsLeaveUnused) {
  const cv::Mat img = smooth_texture(60, 80, 3, 1.5);
  auto ctor = [&](const ZnccParams& p) { return error_of([&] { (void)ZnccMatcher(img, img, p); }); };
  EXPECT_EQ(ctor(ZnccParams{}), "");
  EXPECT_EQ(ctor(ZnccParams::middlebury()), "");
  ZnccParams p;
  p.left_right_check = false;
  EXPECT_EQ(ctor(p), "");  // lr_tolerance at its default: not set
  p.lr_tolerance = 0;
  EXPECT_NE(ctor(p).find("lr_tolerance is set but left_right_check is off"), std::string::npos) << ctor(p);
  p = ZnccParams{};
  p.window_consistency = true;
  EXPECT_NE(ctor(p).find("window_consistency needs shiftable_windows"), std::string::npos) << ctor(p);
  p = ZnccParams{};
  p.subpixel = false;
  EXPECT_EQ(ctor(p), "");
  p.subpixel_iterations = 3;
  EXPECT_NE(ctor(p).find("subpixel_iterations is set but subpixel is off"), std::string::npos) << ctor(p);
  p = ZnccParams{};
  p.subpixel_iterations = 0;
  EXPECT_EQ(ctor(p), "");
  p.slanted_subpixel = true;
  EXPECT_NE(ctor(p).find("slanted_subpixel is set but subpixel_iterations is 0"), std::string::npos) << ctor(p);
  p = ZnccParams{};
  p.shiftable_windows = 3;
  EXPECT_NE(ctor(p).find("shiftable_windows must be 0, 1 or 2"), std::string::npos) << ctor(p);
}

TEST(ZnccMatcher, EpipolarPathRejectsEachRectifiedOnlyField) {
  // match_epipolar uses 9 of the 16 fields; each of the other 7 is refused
  // when set, with its name in the message.
  const cv::Mat img = smooth_texture(60, 80, 3, 1.5);
  const cv::Matx33d F(0, 0, 0, 0, 0, -1, 0, 1, 0);  // rectified pair: y_r = y_l
  const std::vector<cv::Point2f> pts{{40.f, 30.f}};
  auto epi = [&](const ZnccParams& p) { return error_of([&] { (void)ZnccMatcher(img, img, p).match_epipolar(pts, F); }); };
  EXPECT_EQ(epi(ZnccParams::epipolar()), "");
  EXPECT_NE(epi(ZnccParams{}).find("subpixel_iterations"), std::string::npos);  // the default refines: rectified only
  const std::vector<std::pair<std::string, void (*)(ZnccParams&)>> fields = {
      {"subpixel_iterations", [](ZnccParams& p) { p.subpixel_iterations = 5; }},
      {"subpixel_half_window", [](ZnccParams& p) { p.subpixel_iterations = 5; p.subpixel_half_window = 6; }},
      {"slanted_subpixel", [](ZnccParams& p) { p.subpixel_iterations = 5; p.slanted_subpixel = true; }},
      {"robust_subpixel", [](ZnccParams& p) { p.subpixel_iterations = 5; p.robust_subpixel = 2.385; }},
      {"symmetric_subpixel", [](ZnccParams& p) { p.subpixel_iterations = 5; p.symmetric_subpixel = true; }},
      {"shiftable_windows", [](ZnccParams& p) { p.shiftable_windows = 1; }},
      {"window_consistency", [](ZnccParams& p) { p.shiftable_windows = 1; p.window_consistency = true; }},
  };
  for (const auto& [name, set] : fields) {
    ZnccParams p = ZnccParams::epipolar();
    set(p);
    const std::string e = epi(p);
    EXPECT_NE(e.find("ZnccMatcher::match_epipolar: "), std::string::npos) << name << ": " << e;
    EXPECT_NE(e.find(name + " "), std::string::npos) << name << ": " << e;
  }
}

TEST(ZnccMatcher, PresetsByName) {
  EXPECT_EQ(ZnccParams::preset("paper").subpixel_iterations, 5);
  EXPECT_EQ(ZnccParams::preset("epipolar").subpixel_iterations, 0);
  const ZnccParams m = ZnccParams::preset("middlebury");
  EXPECT_EQ(m.half_window, 4);
  EXPECT_TRUE(m.window_consistency && m.slanted_subpixel && m.symmetric_subpixel);
  EXPECT_EQ(m.robust_subpixel, 2.385);
  EXPECT_THROW((void)ZnccParams::preset("sgbm"), horopter::InvalidArgument);
}

TEST(ZnccMatcher, SymmetricRefinementOnASharpTexture) {
  // Fractional shifts 6.1 .. 6.9 px of a sharp random texture (blur 0.6 px,
  // cubic resampling, independent noise sigma 2 on both images). The forward
  // step resamples only the right window, the backward step only the left
  // one; their mean must be closer to the truth than the forward estimate.
  const cv::Mat L = smooth_texture(200, 320, 31, 0.6);
  std::vector<cv::Point2f> pts;
  for (int y = 30; y < 170; y += 10)
    for (int x = 60; x < 300; x += 10) pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
  double e_fwd = 0, e_sym = 0;
  std::size_t n_fwd = 0, n_sym = 0;
  for (int k = 1; k <= 9; ++k) {
    const double shift = 6 + 0.1 * k;
    cv::Mat R, Ln = L.clone(), n1(L.size(), CV_32F), n2(L.size(), CV_32F);
    const cv::Mat A = (cv::Mat_<double>(2, 3) << 1, 0, shift, 0, 1, 0);
    cv::warpAffine(L, R, A, L.size(), cv::INTER_CUBIC | cv::WARP_INVERSE_MAP);  // R(x) = L(x + shift)
    cv::RNG rng(static_cast<std::uint64_t>(100 + k));
    rng.fill(n1, cv::RNG::NORMAL, 0, 2.0);
    rng.fill(n2, cv::RNG::NORMAL, 0, 2.0);
    Ln += n1;
    R += n2;
    ZnccParams p;
    p.d_min = 0;
    p.d_max = 16;
    const auto fwd = ZnccMatcher(Ln, R, p).match_rectified(pts);
    p.symmetric_subpixel = true;
    const auto sym = ZnccMatcher(Ln, R, p).match_rectified(pts);
    for (const auto& x : fwd) e_fwd += std::abs(x.disparity - shift), ++n_fwd;
    for (const auto& x : sym) e_sym += std::abs(x.disparity - shift), ++n_sym;
  }
  ASSERT_GT(n_fwd, pts.size() * 9 * 9 / 10);
  ASSERT_EQ(n_sym, n_fwd);  // the option changes the sub-pixel value only
  e_fwd /= static_cast<double>(n_fwd);
  e_sym /= static_cast<double>(n_sym);
  std::printf("[stereo] fractional shifts 6.1 .. 6.9 px, sharp texture: %zu matches; mean |error| forward %.4f px, symmetric %.4f px\n",
              n_fwd, e_fwd, e_sym);
  EXPECT_LT(e_sym, 0.9 * e_fwd);  // measured 0.0299 vs 0.0372
}
