// Landmark geometry (Sec. 4.3): centre of gravity, covering sphere with a
// share parameter, robust plane; analytic truth and the real chessboard.
#include <random>

#include <Eigen/Geometry>

#include "horopter/cga/eigen.hpp"
#include "horopter/error.hpp"
#include "stereo_data.hpp"

using namespace horopter::stereo;
using namespace stereo_test;

TEST(Landmark, CoveringSphereHoldsTheRequestedShare) {
  // 100 points at distances 0.01, 0.02, ..., 1.00 from (1, 2, 3) in
  // directions that cancel in pairs: centre of gravity = (1, 2, 3) exactly.
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d c(1, 2, 3);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int k = 1; k <= 50; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    pts.push_back(c + 0.01 * (2 * k - 1) * u);
    pts.push_back(c - 0.01 * (2 * k) * u);
  }
  // Mean = c + 0.01 sum_k ((2k-1) - 2k) u_k / 100, not exactly c: compute it.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= 100.0;
  EXPECT_LT((centre_of_gravity(pts) - mean).norm(), 1e-12);
  for (double share : {0.5, 0.9, 1.0}) {
    const CoveringSphere s = covering_sphere(pts, share);
    std::vector<double> d;
    for (const auto& p : pts) d.push_back((p - mean).norm());
    std::sort(d.begin(), d.end());
    const auto k = static_cast<std::size_t>(std::ceil(share * 100));
    EXPECT_DOUBLE_EQ(s.radius, d[k - 1]);
    EXPECT_EQ(s.inside, k);
    const auto g = to_cga(s);
    EXPECT_NEAR(g.radius(), s.radius, 1e-12);
    EXPECT_NEAR(g.centre().x, s.centre.x(), 1e-12);
    EXPECT_NEAR(g.centre().z, s.centre.z(), 1e-12);
  }
  EXPECT_THROW((void)covering_sphere(pts, 0.0), horopter::InvalidArgument);
  EXPECT_THROW((void)covering_sphere(pts, 1.5), horopter::InvalidArgument);
  EXPECT_THROW((void)covering_sphere({}, 0.5), horopter::InvalidArgument);
}

TEST(Landmark, RobustPlaneIgnoresOutliers) {
  // 200 points on n . x = d with 1 mm noise, plus 60 gross outliers.
  const Eigen::Vector3d nrm = Eigen::Vector3d(0.2, -0.3, -1.0).normalized();
  const double d = -1.5;  // oriented towards the origin
  const Eigen::Vector3d u = nrm.unitOrthogonal(), v = nrm.cross(u);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 200; ++k) pts.push_back(d * nrm + uni(rng) * u + uni(rng) * v + noise(rng) * nrm);
  for (int k = 0; k < 60; ++k) pts.push_back(d * nrm + uni(rng) * u + uni(rng) * v + (0.05 + std::abs(uni(rng))) * nrm);
  const PlaneFit f = fit_plane_robust(pts, 0.005);
  EXPECT_GT(f.normal.dot(nrm), std::cos(0.01));
  EXPECT_NEAR(f.d, d, 0.002);
  EXPECT_GE(f.inliers.size(), 195u);
  EXPECT_LE(f.inliers.size(), 200u);
  EXPECT_NEAR(f.rms, 0.001, 0.0003);
  const PlaneFit ls = fit_plane_least_squares(pts);
  EXPECT_GT(std::abs(ls.d - d), 0.01);  // least squares is pulled away by the outliers
  const auto g = to_cga(f);
  EXPECT_NEAR(g.signed_distance(horopter::cga::to_vec3(pts[0])), f.normal.dot(pts[0]) - f.d, 1e-9);
  const auto geo = landmark_geometry(pts, 0.9, 0.005);
  ASSERT_TRUE(geo.plane && geo.cga_plane);
  EXPECT_NEAR(geo.cga_plane->distance(), f.d, 1e-12);
  EXPECT_NEAR(geo.cga_sphere.radius(), geo.sphere.radius, 1e-12);
  // Collinear points: no plane.
  std::vector<Eigen::Vector3d> line{{0, 0, 1}, {0.1, 0, 1}, {0.2, 0, 1}, {0.3, 0, 1}};
  EXPECT_THROW((void)fit_plane_robust(line, 0.01), horopter::InvalidArgument);
  EXPECT_FALSE(landmark_geometry(line, 1.0, 0.01).plane.has_value());
}

TEST(Landmark, RealChessboardIsAPlaneOfTheRightSize) {
  // Held-out pair 12, our ZNCC matches, triangulated through Q: the board's
  // plane residual is sub-millimetre and the covering sphere of all 54
  // corners has the radius of the 8 x 5 squares' half-diagonal (25 mm squares).
  STEREO_REQUIRE(cache(pair_name("left", 12)));
  const auto& cal = training_calibration();
  const Rectification rect = make_rectification(cal.calib);
  const auto [l, r] = rectify_pair(rect, read_grey(cache(pair_name("left", 12))), read_grey(cache(pair_name("right", 12))));
  const auto cl = find_chessboard(l, {9, 6});
  ASSERT_TRUE(cl);
  ZnccParams p;
  p.d_min = 84;
  p.d_max = 197;
  const auto m = ZnccMatcher(l, r, p).match_rectified(*cl);
  ASSERT_EQ(m.size(), 54u);
  Eigen::Matrix4d Q;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) Q(i, j) = rect.Q.at<double>(i, j);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& x : m) pts.push_back(triangulate_disparity(Q, x.left.x, x.left.y, x.disparity, 0.3)->X);
  const auto g = landmark_geometry(pts, 1.0, 0.002);
  ASSERT_TRUE(g.plane);
  EXPECT_EQ(g.plane->inliers.size(), 54u);
  EXPECT_LT(g.plane->rms, 0.0005);
  const double half_diag = 0.5 * std::hypot(8 * 0.025, 5 * 0.025);
  std::printf("[stereo] board 12: plane RMS %.3f mm, covering radius %.2f mm (half diagonal %.2f mm), depth %.3f m\n",
              g.plane->rms * 1e3, g.sphere.radius * 1e3, half_diag * 1e3, g.centre_of_gravity.z());
  EXPECT_NEAR(g.sphere.radius, half_diag, 0.01 * half_diag);
  EXPECT_LT(g.plane->d, 0.0);  // normal faces the camera
}
