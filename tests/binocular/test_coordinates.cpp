// Binocular (bispherical) coordinates, the inversion about LC, σ vs depth and
// disparity, the log-polar voxel grid, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

#include "horopter/binocular.hpp"
#include "random_rigs.hpp"

using namespace horopter;
using namespace horopter::binocular;
using cga::Vec3d;

namespace {
double dist(const Vec3d& a, const Vec3d& b) { return cga::norm(a - b); }
double angle_between(const Vec3d& u, const Vec3d& v) {
  return std::atan2(cga::norm(cga::cross(u, v)), cga::dot(u, v));
}
}  // namespace

TEST(Binocular, DefinitionsOnKnownPoints) {
  const double a = 0.05;
  // on the median line at depth z: σ = 2 atan(a/z), τ = 0, κ = 0
  for (double z : {0.1, 0.5, 2.0, 10.0}) {
    const Binoculard b = binocular_from_head(Vec3d{0, 0, z}, a);
    EXPECT_NEAR(b.sigma, 2 * std::atan(a / z), 1e-15);
    EXPECT_NEAR(b.tau, 0, 1e-15);
    EXPECT_NEAR(b.kappa, 0, 1e-15);
    EXPECT_NEAR(sigma_on_median_line(z, a), b.sigma, 1e-15);
    EXPECT_NEAR(depth_on_median_line(b.sigma, a), z, 1e-13 * z);
  }
  // straight up (y < 0): κ = π/2; a point nearer RC has τ < 0
  const Binoculard up = binocular_from_head(Vec3d{0.02, -0.3, 0}, a);
  EXPECT_NEAR(up.kappa, std::numbers::pi / 2, 1e-15);
  EXPECT_LT(up.tau, 0);
  EXPECT_NEAR(up.tau, std::log(std::hypot(0.02 - a, 0.3) / std::hypot(0.02 + a, 0.3)), 1e-15);
}

// Shown by (4): (σ, τ, κ) round-trips random points to 1e-10; each Jacobian
// matches numerical differentiation.
TEST(Binocular, RoundTripAndJacobians) {
  std::mt19937_64 g(23);
  double worst_rt = 0, worst_jf = 0, worst_ji = 0;
  for (const auto& rr : test::random_rigs(10, 31)) {
    const BinocularFrame frame(rr.rig);
    for (const Vec3d& p : test::random_points_in_front(rr.rig, 100, g)) {
      cga::Mat3<double> Jf, Ji;
      const Binoculard b = frame.to_binocular(p, &Jf);
      const Vec3d q = frame.from_binocular(b, &Ji);
      const double e = dist(p, q);
      worst_rt = std::fmax(worst_rt, e);
      EXPECT_LT(e, 1e-10);
      // central differences, step h
      const double h = 1e-6;
      for (int j = 0; j < 3; ++j) {
        Vec3d pp = p, pm = p;
        pp[j] += h;
        pm[j] -= h;
        const Binoculard bp = frame.to_binocular(pp), bm = frame.to_binocular(pm);
        for (int i = 0; i < 3; ++i) {
          const double num = (bp[i] - bm[i]) / (2 * h);
          const double err = std::fabs(num - Jf(i, j)) / std::fmax(1.0, std::fabs(num));
          worst_jf = std::fmax(worst_jf, err);
          EXPECT_LT(err, 1e-7) << "forward J(" << i << "," << j << ")";
        }
        Binoculard cp = b, cm = b;
        const double hb = 1e-7;
        cp[j] += hb;
        cm[j] -= hb;
        const Vec3d xp = frame.from_binocular(cp), xm = frame.from_binocular(cm);
        for (int i = 0; i < 3; ++i) {
          const double num = (xp[i] - xm[i]) / (2 * hb);
          const double err = std::fabs(num - Ji(i, j)) / std::fmax(1.0, std::fabs(num));
          worst_ji = std::fmax(worst_ji, err);
          EXPECT_LT(err, 1e-6) << "inverse J(" << i << "," << j << ")";
        }
      }
      // the two Jacobians are inverse to each other
      const auto I = Jf * Ji;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(I(i, j), i == j ? 1.0 : 0.0, 1e-7);
    }
  }
  std::cout << "[figures] round trip max |p - p'| [m]: " << worst_rt << "\n[figures] forward Jacobian max rel err: "
            << worst_jf << "\n[figures] inverse Jacobian max rel err: " << worst_ji << "\n";
}

// Shown by (3): after inversion about LC every horopter circle is a line
// through RC′; ln|P′ − RC′| − τ(P) is the same constant for all P and the
// polar angle at RC′ equals σ(P).
TEST(Binocular, InversionAboutLeftCentreGivesLogPolar) {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> uk(0.3, 3.0);
  double worst_collinear = 0, worst_line = 0, worst_const = 0, worst_angle = 0, worst_kappa = 0;
  for (const auto& rr : test::random_rigs(12, 43)) {
    const StereoRig& rig = rr.rig;
    const HoropterPencil pencil(rig);
    const BinocularFrame frame(rig);
    for (double kscale : {1.0, uk(g)}) {
      const double k = kscale * rig.baseline();
      const Sphered inv = inversion_sphere(rig, k);
      const Vec3d rcp = inverted_right_centre(rig, k);
      // RC′ is the image of RC
      EXPECT_LT(dist(cga::invert(inv, cga::point(rig.right_centre()))->euclidean(), rcp), 1e-12);
      // the same inversion built from e+: T_LC D_k e+ D̃_k T̃_LC
      const auto v = inversion_versor_from_eplus(rig, k);
      const double c = std::log(k * k / rig.baseline());
      for (const Vec3d& p : test::random_points_in_front(rig, 30, g)) {
        const Vec3d p1 = cga::invert(inv, cga::point(p))->euclidean();
        const Vec3d p2 = cga::apply(v, cga::point(p)).euclidean();
        EXPECT_LT(dist(p1, p2), 1e-12 * std::fmax(1.0, cga::norm(p1)));
        const Binoculard b = frame.to_binocular(p);
        // ln|P′ − RC′| − τ(P) = ln(k²/B)
        const double e = std::fabs(std::log(dist(p1, rcp)) - b.tau - c);
        worst_const = std::fmax(worst_const, e);
        EXPECT_LT(e, 1e-12);
        // polar angle at RC′ from the axis toward LC equals σ(P)
        const double ang = angle_between(p1 - rcp, rig.left_centre() - rcp);
        worst_angle = std::fmax(worst_angle, std::fabs(ang - b.sigma));
        EXPECT_NEAR(ang, b.sigma, 1e-12);
        // κ is kept; the closed form log_polar_image_head gives P′
        const Vec3d ph = rig.head_from_base(p1);
        worst_kappa = std::fmax(worst_kappa, std::fabs(std::atan2(-ph.y, ph.z) - b.kappa));
        EXPECT_LT(dist(rig.base_from_head(log_polar_image_head(b, frame.half_baseline(), k)), p1),
                  1e-11 * std::fmax(1.0, cga::norm(p1)));
        // P's horopter circle becomes a line through RC′ (and through P′):
        // (a) geometrically: the images of points of the circle lie on the line through RC′ at polar
        //     angle σ(P), azimuth κ(P);
        const double d = *pencil.parameter_through(p);
        const double r0 = frame.half_baseline();
        const Vec3d uh{0, -std::sin(b.kappa), std::cos(b.kappa)};      // in-plane direction of π_κ (head)
        const Vec3d ch = uh * (d * std::cos(b.kappa));                  // circle centre (head)
        const double cr = std::sqrt(r0 * r0 + d * d * std::cos(b.kappa) * std::cos(b.kappa));
        // the line's direction predicted from (σ, κ) of P: polar angle σ from the axis toward LC
        const Vec3d dir_p = rig.base_T_head().rotor().rotate(
            Vec3d{-std::cos(b.sigma), -std::sin(b.sigma) * std::sin(b.kappa), std::sin(b.sigma) * std::cos(b.kappa)});
        for (int i = 0; i < 16; ++i) {
          const double t = 2 * std::numbers::pi * (i + 0.5) / 16;
          const Vec3d qh = ch + Vec3d{cr * std::cos(t), 0, 0} + uh * (cr * std::sin(t));
          const Vec3d q = rig.base_from_head(qh);
          // conditioning: near RC the direction from RC′ is ill-defined (q′ → RC′), and near LC the
          // sandwich loses digits like (|q|/|q − LC|)² (e∞ coefficients ½|x|² cancel): keep 0.5·B away
          if (dist(q, rig.left_centre()) < 0.5 * rig.baseline() || dist(q, rig.right_centre()) < 0.5 * rig.baseline())
            continue;
          const Vec3d q1 = cga::invert(inv, cga::point(q))->euclidean();
          // the direction from RC′ is ill-conditioned for images close to RC′: keep those at least
          // a tenth of |RC′ − LC| = k²/B away
          if (dist(q1, rcp) < 0.1 * k * k / rig.baseline()) continue;
          // sine of the angle between q′ − RC′ and that direction (0 on the line through RC′ and P′)
          const double s = cga::norm(cga::cross(cga::normalized(q1 - rcp), dir_p));
          worst_collinear = std::fmax(worst_collinear, s);
          EXPECT_LT(s, 1e-12);
        }
        // (b) algebraically: the inverted OPNS circle contains e∞ (a line), RC′ and P′ (relative
        // to the coefficient scale)
        const Circled circle = pencil.horopter_circle(b.kappa, d);
        const Circled image = cga::invert(inv, circle);
        const auto& ib = static_cast<const Circled::Base&>(image);
        const double scale = cga::max_abs(ib);
        const double flat = cga::max_abs(ib ^ cga::einf<double>()) / scale;  // a line contains e∞
        const auto& rb = static_cast<const cga::Point<double>::Base&>(cga::point(rcp));
        const auto& pb = static_cast<const cga::Point<double>::Base&>(cga::point(p1));
        const double through_rc = cga::max_abs(rb ^ ib) / (scale * cga::max_abs(rb));
        const double through_p = cga::max_abs(pb ^ ib) / (scale * cga::max_abs(pb));
        worst_line = std::fmax(worst_line, std::fmax(flat, std::fmax(through_rc, through_p)));
        EXPECT_LT(flat, 1e-12);
        EXPECT_LT(through_rc, 1e-12);
        EXPECT_LT(through_p, 1e-12);
      }
    }
  }
  std::cout << "[figures] inverted horopter circle points: max sin(angle) between q'-RC' and P'-RC': " << worst_collinear << "\n";
  std::cout << "[figures] inverted horopter circle: max |C'^einf|, |RC'^C'|, |P'^C'| (relative): " << worst_line
            << "\n[figures] max |ln|P'-RC'| - tau - ln(k^2/B)|: " << worst_const
            << "\n[figures] max |polar angle - sigma| [rad]: " << worst_angle << "\n[figures] max |kappa' - kappa|: "
            << worst_kappa << "\n";
}

TEST(Binocular, SigmaVersusRectifiedDisparity) {
  // rectified rig, fronto-parallel plane at depth Z: constant disparity d = fB/Z
  RectifiedCamera cam{500.0, 319.5, 239.5, 0.12};
  const StereoRig rig = cam.rig();
  const BinocularFrame frame(rig);
  const double Z = 1.5, d = cam.focal * cam.baseline / Z;
  const double s_approx = sigma_from_rectified_disparity(d, cam.focal);
  double worst_rel = 0, predicted = 0;
  for (int v = 0; v < 480; v += 16)
    for (int u = 0; u < 640; u += 16) {
      // the point of left pixel (u, v) on the plane, in the left camera (= base) frame
      const Vec3d p{(u - cam.cx) * Z / cam.focal, (v - cam.cy) * Z / cam.focal, Z};
      const double s = frame.to_binocular(p).sigma;
      EXPECT_LE(s, s_approx + 1e-15);
      worst_rel = std::fmax(worst_rel, (s_approx - s) / s);
      // leading order in a/r: σ ≈ 2aρ/r² (head frame), so σ_approx/σ − 1 ≈ r²/(Zρ) − 1
      const Vec3d h = rig.head_from_base(p);
      const double rho = std::hypot(h.y, h.z);
      predicted = std::fmax(predicted, cga::squared_norm(h) / (Z * rho) - 1);
    }
  // exact on the median line (x_H = y_H = 0): the left pixel of the egocentre's forward ray
  const Vec3d median = rig.base_from_head(Vec3d{0, 0, Z});
  EXPECT_NEAR(frame.to_binocular(median).sigma, s_approx, 1e-15);
  // σ is constant on the torus: turning a point about the baseline keeps σ but changes the disparity
  const Vec3d h{0.2, 0, Z};
  const Vec3d h2{0.2, -Z * std::sin(0.4), Z * std::cos(0.4)};
  EXPECT_NEAR(binocular_from_head(h, frame.half_baseline()).sigma, binocular_from_head(h2, frame.half_baseline()).sigma,
              1e-15);
  EXPECT_GT(std::fabs(Z - h2.z), 0.1);  // different depth, hence different rectified disparity
  std::cout << "[figures] sigma_from_rectified_disparity: max relative overestimate over a 640x480 f=500 image at Z=1.5 m: "
            << worst_rel << "\n";
  EXPECT_GT(worst_rel, 0.1);  // it IS an approximation off the median line
  EXPECT_NEAR(worst_rel, predicted, 0.01);
}

TEST(Binocular, DisparityMapToBinocular) {
  RectifiedCamera cam{400.0, 80.0, 60.0, 0.1};
  cv::Mat disp(120, 160, CV_32F, cv::Scalar(20.0f));
  disp.at<float>(5, 7) = 0.0f;                                       // unknown
  disp.at<float>(6, 7) = std::numeric_limits<float>::quiet_NaN();    // unknown
  std::size_t valid = 0;
  const cv::Mat b = binocular_from_disparity(disp, cam, &valid);
  EXPECT_EQ(valid, 120u * 160u - 2u);
  EXPECT_TRUE(std::isnan(b.at<cv::Vec3d>(5, 7)[0]));
  EXPECT_TRUE(std::isnan(b.at<cv::Vec3d>(6, 7)[0]));
  const double a = cam.baseline / 2;
  for (int r = 0; r < 120; r += 13)
    for (int c = 0; c < 160; c += 17) {
      if (r == 5 || r == 6) continue;
      // independent: Z = fB/d, X = (u − cx)Z/f, Y = (v − cy)Z/f; head frame x = X − B/2
      const double Z = cam.focal * cam.baseline / 20.0;
      const double X = (c - cam.cx) * Z / cam.focal, Y = (r - cam.cy) * Z / cam.focal;
      const Vec3d lc{-a, 0, 0}, rc{a, 0, 0}, p{X - a, Y, Z};
      const double sigma = angle_between(lc - p, rc - p);
      const double tau = std::log(dist(p, rc) / dist(p, lc));
      const cv::Vec3d got = b.at<cv::Vec3d>(r, c);
      EXPECT_NEAR(got[0], sigma, 1e-12);
      EXPECT_NEAR(got[1], tau, 1e-12);
      EXPECT_NEAR(got[2], std::atan2(-Y, Z), 1e-12);
    }
  // Q round trip and StereoSGBM fixed point
  const auto cam2 = RectifiedCamera::from_Q(cam.Q());
  EXPECT_DOUBLE_EQ(cam2.focal, cam.focal);
  EXPECT_DOUBLE_EQ(cam2.baseline, cam.baseline);
  cv::Mat d16(4, 4, CV_16S, cv::Scalar(16 * 20));
  EXPECT_DOUBLE_EQ(disparity_at(d16, 1, 1), 20.0);
  EXPECT_THROW(binocular_from_disparity(cv::Mat(), cam), InvalidArgument);
  EXPECT_THROW(binocular_from_disparity(cv::Mat(4, 4, CV_32FC2), cam), InvalidArgument);
  EXPECT_THROW(RectifiedCamera::from_Q(cv::Matx44d::eye()), InvalidArgument);
}

TEST(LogPolarGrid, CountsAndRoundTrip) {
  const StereoRig rig = StereoRig::from_angles(0.1, 0.1);
  const BinocularFrame frame(rig);
  LogPolarGridSpec spec;
  spec.sigma = {0.01, 0.6, 30};
  spec.tau = {-0.8, 0.8, 20};
  spec.kappa = {-1.2, 1.2, 24};
  LogPolarGrid grid(spec);
  std::mt19937_64 g(3);
  const auto pts = test::random_points_in_front(rig, 3000, g);
  std::vector<Binoculard> b(pts.size());
  std::vector<PointStatus> st(pts.size());
  ASSERT_EQ(frame.to_binocular(pts, b, st), pts.size());
  const std::size_t inside = grid.add(b, st);
  // brute-force count of points in the box and in one cell
  std::size_t in_box = 0, in_cell = 0;
  const int ci = 3, cj = 9, ck = 12;
  for (const auto& x : b) {
    const bool in = x.sigma >= 0.01 && x.sigma <= 0.6 && x.tau >= -0.8 && x.tau <= 0.8 && x.kappa >= -1.2 &&
                    x.kappa <= 1.2;
    in_box += in ? 1 : 0;
    const double ws = 0.59 / 30, wt = 1.6 / 20, wk = 2.4 / 24;
    if (x.sigma >= 0.01 + ci * ws && x.sigma < 0.01 + (ci + 1) * ws && x.tau >= -0.8 + cj * wt &&
        x.tau < -0.8 + (cj + 1) * wt && x.kappa >= -1.2 + ck * wk && x.kappa < -1.2 + (ck + 1) * wk)
      ++in_cell;
  }
  EXPECT_EQ(inside, in_box);
  EXPECT_EQ(grid.inside() + grid.outside(), pts.size());
  EXPECT_EQ(grid.count(ci, cj, ck), in_cell);
  // back: the occupied cells' centres fall into the same cells again
  const auto centres = grid.occupied_centres(frame);
  EXPECT_EQ(centres.size(), grid.occupied());
  LogPolarGrid again(spec);
  for (const Vec3d& c : centres) again.add(frame.to_binocular(c));
  EXPECT_EQ(again.occupied(), grid.occupied());
  for (std::size_t i = 0; i < grid.cells(); ++i) EXPECT_EQ(again.counts()[i] > 0, grid.counts()[i] > 0);
  // disparity map -> grid -> disparity map of the voxel centres
  RectifiedCamera cam{300.0, 40.0, 30.0, 0.1};
  cv::Mat disp(60, 80, CV_32F, cv::Scalar(25.0f));
  LogPolarGridSpec s2;
  s2.sigma = {0.07, 0.1, 30};
  s2.tau = {-0.15, 0.15, 60};
  s2.kappa = {-0.12, 0.12, 60};
  LogPolarGrid g2(s2);
  EXPECT_EQ(accumulate_disparity(g2, disp, cam), 60u * 80u);
  const cv::Mat back = disparity_from_grid(g2, cam, disp.size());
  int filled = 0;
  for (int r = 0; r < back.rows; ++r)
    for (int c = 0; c < back.cols; ++c)
      if (std::isfinite(back.at<float>(r, c))) {
        ++filled;
        EXPECT_NEAR(back.at<float>(r, c), 25.0, 1.0);  // voxel quantisation of depth
      }
  EXPECT_GT(filled, 100);
  EXPECT_THROW(LogPolarGrid(LogPolarGridSpec{{0, 4.0, 10}, {-1, 1, 10}, {-1, 1, 10}}), InvalidArgument);
  EXPECT_THROW(LogPolarGrid(LogPolarGridSpec{{0.1, 0.2, 0}, {-1, 1, 10}, {-1, 1, 10}}), InvalidArgument);
  // The cell budget, 2^27 (2000 bins an axis used to end in std::bad_alloc).
  EXPECT_THROW(LogPolarGrid(LogPolarGridSpec{{0, 0.2, 2000}, {-1, 1, 2000}, {-1, 1, 2000}}), InvalidArgument);
  EXPECT_THROW(LogPolarGrid(LogPolarGridSpec{{0, 0.2, 513}, {-1, 1, 512}, {-1, 1, 512}}), InvalidArgument);
  EXPECT_THROW(LogPolarGrid(LogPolarGridSpec{{0, 0.2, 1 << 30}, {-1, 1, 1 << 30}, {-1, 1, 1 << 30}}), InvalidArgument);
}

// Shown by (6): bad input throws horopter::Error or is reported per point.
TEST(Binocular, BadInputReportedOrThrown) {
  const StereoRig rig = StereoRig::from_angles(0.1, 0.2, 0.0, 0.1);
  const BinocularFrame frame(rig);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Vec3d behind = rig.base_from_head(Vec3d{0.1, 0.2, -1.0});
  const Vec3d on_base = rig.base_from_head(Vec3d{0.02, 0, 0});
  const Vec3d beyond = rig.base_from_head(Vec3d{0.5, 0, 0});  // on the baseline axis, outside the foci
  const Vec3d bad{nan, 0, 1};
  const Vec3d good = rig.base_from_head(Vec3d{0.1, 0.1, 1.0});
  EXPECT_THROW((void)frame.to_binocular(behind), InvalidArgument);
  EXPECT_THROW((void)frame.to_binocular(on_base), InvalidArgument);
  EXPECT_THROW((void)frame.to_binocular(beyond), InvalidArgument);
  EXPECT_THROW((void)frame.to_binocular(bad), InvalidArgument);
  try {
    (void)frame.to_binocular(behind);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not in front"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)frame.from_binocular({0.0, 0.1, 0.0}), InvalidArgument);
  EXPECT_THROW((void)frame.from_binocular({std::numbers::pi, 0.1, 0.0}), InvalidArgument);
  EXPECT_THROW((void)frame.from_binocular({0.1, nan, 0.0}), InvalidArgument);
  const std::vector<Vec3d> pts{good, behind, on_base, bad, beyond};
  std::vector<Binoculard> out(pts.size());
  std::vector<PointStatus> st(pts.size());
  EXPECT_EQ(frame.to_binocular(pts, out, st), 1u);
  EXPECT_EQ(st[0], PointStatus::ok);
  EXPECT_EQ(st[1], PointStatus::behind);
  EXPECT_EQ(st[2], PointStatus::on_baseline);
  EXPECT_EQ(st[3], PointStatus::not_finite);
  EXPECT_EQ(st[4], PointStatus::on_baseline);
  EXPECT_TRUE(std::isnan(out[1].sigma));
  EXPECT_NEAR(out[0].sigma, frame.to_binocular(good).sigma, 0);
  std::vector<Binoculard> short_out(2);
  EXPECT_THROW(frame.to_binocular(pts, short_out, st), InvalidArgument);
  LogPolarGrid grid(LogPolarGridSpec{});
  grid.add(out, st);
  EXPECT_EQ(grid.rejected(), 4u);
  EXPECT_THROW((void)inversion_sphere(rig, 0.0), InvalidArgument);
  EXPECT_THROW((void)inversion_sphere(rig, nan), InvalidArgument);
}

TEST(Binocular, CovariancePropagationMatchesMonteCarlo) {
  // a point 1.2 m ahead with 5 mm isotropic noise: J Σ Jᵀ against the sample covariance of (σ, τ, κ)
  const double a = 0.06;
  const Vec3d p{0.2, -0.1, 1.2};
  cga::Mat3<double> J, cov;
  (void)binocular_from_head(p, a, &J);
  for (int i = 0; i < 3; ++i) cov(i, i) = 0.005 * 0.005;
  const auto pred = propagate_covariance(J, cov);
  std::mt19937_64 g(99);
  std::normal_distribution<double> n(0.0, 0.005);
  const int N = 20000;
  double mean[3] = {0, 0, 0}, m2[3][3] = {};
  std::vector<Binoculard> s(N);
  for (int k = 0; k < N; ++k) {
    s[k] = binocular_from_head(Vec3d{p.x + n(g), p.y + n(g), p.z + n(g)}, a);
    for (int i = 0; i < 3; ++i) mean[i] += s[k][i] / N;
  }
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m2[i][j] += (s[k][i] - mean[i]) * (s[k][j] - mean[j]) / (N - 1);
  for (int i = 0; i < 3; ++i) {
    // sampling error of a variance with N = 20000 is about 1 %; nonlinearity adds a little
    EXPECT_NEAR(m2[i][i], pred(i, i), 0.04 * pred(i, i)) << i;
    for (int j = 0; j < i; ++j)
      EXPECT_NEAR(m2[i][j], pred(i, j), 0.05 * std::sqrt(pred(i, i) * pred(j, j))) << i << "," << j;
  }
}
