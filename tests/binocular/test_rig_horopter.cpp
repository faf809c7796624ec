// StereoRig and the horopter pencil.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <random>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/binocular.hpp"
#include "random_rigs.hpp"

using namespace horopter;
using namespace horopter::binocular;
using cga::Vec3d;

namespace {

double dist(const Vec3d& a, const Vec3d& b) { return cga::norm(a - b); }

/// Angle A–Q–B, robustly: atan2(|u×v|, u·v).
double angle_at(const Vec3d& q, const Vec3d& a, const Vec3d& b) {
  const Vec3d u = a - q, v = b - q;
  return std::atan2(cga::norm(cga::cross(u, v)), cga::dot(u, v));
}

/// max |x − λy| / max|x| with the least-squares λ.
template <class M>
double relative_residual_up_to_scale(const M& x, const M& y, double* lambda = nullptr) {
  double xy = 0, yy = 0;
  for (int i = 0; i < M::size; ++i) {
    xy += x[i] * y[i];
    yy += y[i] * y[i];
  }
  const double l = xy / yy;
  if (lambda) *lambda = l;
  double r = 0;
  for (int i = 0; i < M::size; ++i) r = std::fmax(r, std::fabs(x[i] - l * y[i]));
  return r / cga::max_abs(x);
}

}  // namespace

TEST(StereoRig, FromAnglesFramesAndAngles) {
  const double B = 0.12, verg = 0.2, vers = 0.1, tilt = 0.3;
  const StereoRig rig = StereoRig::from_angles(B, verg, vers, tilt);
  EXPECT_NEAR(rig.baseline(), B, 1e-15);
  EXPECT_NEAR(rig.vergence(), verg, 1e-14);
  EXPECT_NEAR(rig.version(), vers, 1e-14);
  // head frame: x along the baseline, egocentre at the base origin, forward tilted up by `tilt`
  EXPECT_NEAR(dist(rig.egocentre(), Vec3d{0, 0, 0}), 0, 1e-15);
  EXPECT_NEAR(dist(rig.head_x(), Vec3d{1, 0, 0}), 0, 1e-15);
  EXPECT_NEAR(dist(rig.forward(), Vec3d{0, -std::sin(tilt), std::cos(tilt)}), 0, 1e-15);
  // head_T_left maps the left camera origin to LC = (−B/2, 0, 0) in H
  EXPECT_NEAR(dist(rig.head_T_left().translation(), Vec3d{-B / 2, 0, 0}), 0, 1e-15);
  EXPECT_NEAR(dist(rig.head_T_right().translation(), Vec3d{B / 2, 0, 0}), 0, 1e-15);
  // fixation point: on both optical axes, and its vergence angle is `verg`
  const auto f = rig.fixation_point();
  ASSERT_TRUE(f.has_value());
  const Vec3d fl = *f - rig.left_centre(), fr = *f - rig.right_centre();
  EXPECT_NEAR(cga::norm(cga::cross(fl, rig.left_axis())), 0, 1e-14);
  EXPECT_NEAR(cga::norm(cga::cross(fr, rig.right_axis())), 0, 1e-14);
  EXPECT_NEAR(angle_at(*f, rig.left_centre(), rig.right_centre()), verg, 1e-13);
  // κ of the fixation is 0 in the head frame (it lies in the head's y = 0 plane)
  const Vec3d fh = rig.head_from_base(*f);
  EXPECT_NEAR(fh.y, 0, 1e-15);
  // Eigen forms agree with the motors
  const Eigen::Vector3d p(0.3, -0.2, 1.1);
  EXPECT_NEAR((rig.base_T_head_iso() * p - cga::to_eigen(rig.base_from_head(cga::to_vec3(p)))).norm(), 0, 1e-15);
}

TEST(StereoRig, FromCalibrationMatchesOpenCvConvention) {
  // A right camera 0.1 m to the right of the left one, turned 0.05 rad inward (about −y).
  const auto left_R_right = cga::rotor(Vec3d{0, 1, 0}, -0.05);
  const Vec3d rc{0.1, 0.002, -0.001};
  const auto m = left_R_right.inverse().matrix();
  cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R.at<double>(r, c) = m(r, c);
  const Vec3d t = m * rc * -1.0;
  T.at<double>(0) = t.x;
  T.at<double>(1) = t.y;
  T.at<double>(2) = t.z;
  const StereoRig rig = rig_from_stereo_calibration(R, T);
  // a point X_l seen by the right camera at X_r = R X_l + T
  const Vec3d xl{0.2, -0.1, 1.5};
  const Vec3d xr = m * xl + t;
  const Vec3d xr_rig = rig.base_T_right().inverse().transform(xl);
  EXPECT_NEAR(dist(xr, xr_rig), 0, 1e-15);
  EXPECT_NEAR(dist(rig.right_centre(), rc), 0, 1e-15);
  EXPECT_NEAR(rig.baseline(), cga::norm(rc), 1e-15);
  EXPECT_GT(rig.vergence(), 0.0);
  // the same through an extrinsics file written by cv::FileStorage
  const std::string yml = (std::filesystem::temp_directory_path() / "horopter_binocular_extrinsics.yml").string();
  {
    cv::FileStorage fs(yml, cv::FileStorage::WRITE);
    fs << "R" << R << "T" << T;
  }
  EXPECT_NEAR(dist(rig_from_extrinsics_file(yml).right_centre(), rc), 0, 1e-15);
  {
    cv::FileStorage fs(yml, cv::FileStorage::WRITE);
    fs << "R" << R;
  }
  EXPECT_THROW(rig_from_extrinsics_file(yml), IoError);  // T missing
  std::filesystem::remove(yml);
  // the same from a Rodrigues vector
  cv::Mat rvec;
  cv::Rodrigues(R, rvec);
  EXPECT_NEAR(dist(rig_from_stereo_calibration(rvec, T).right_centre(), rc), 0, 1e-14);
}

TEST(StereoRig, BadInputThrows) {
  const Motord id;
  EXPECT_THROW(StereoRig::from_poses(id, id), InvalidArgument);  // coincident centres
  EXPECT_THROW(StereoRig::from_angles(0.0, 0.1), InvalidArgument);
  EXPECT_THROW(StereoRig::from_angles(-0.1, 0.1), InvalidArgument);
  EXPECT_THROW(StereoRig::from_angles(std::nan(""), 0.1), InvalidArgument);
  EXPECT_THROW(StereoRig::from_angles(0.1, 0.1, std::nan("")), InvalidArgument);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  EXPECT_THROW(StereoRig::from_calibration(R, Eigen::Vector3d::Zero()), InvalidArgument);
  EXPECT_THROW(StereoRig::from_calibration(2.0 * R, Eigen::Vector3d(-0.1, 0, 0)), InvalidArgument);
  R(0, 0) = std::nan("");
  EXPECT_THROW(StereoRig::from_calibration(R, Eigen::Vector3d(-0.1, 0, 0)), InvalidArgument);
  EXPECT_THROW(rig_from_stereo_calibration(cv::Mat(), cv::Mat()), InvalidArgument);
  EXPECT_THROW(rig_from_stereo_calibration(cv::Mat::eye(2, 2, CV_64F), cv::Mat::zeros(3, 1, CV_64F)),
               InvalidArgument);
  EXPECT_THROW(rig_from_extrinsics_file("/nonexistent/extrinsics.yml"), IoError);
  // parallel axes: no fixation point (not an error)
  EXPECT_FALSE(StereoRig::from_angles(0.1, 0.0).fixation_point().has_value());
}

// Shown by (1): for random rigs the meet of two pencil spheres equals
// s0 ∧ e3 up to scale and its wedge with s0 is zero; the Poncelet pair
// regained both ways equals LC and RC to 1e-12.
TEST(HoropterPencil, MeetIsDegenerateAndPonceletPairRegained) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> ud(-3.0, 3.0), uk(-1.4, 1.4);
  double worst_scale = 0, worst_wedge = 0, worst_paper = 0, worst_circle = 0, worst_line = 0;
  for (const auto& rr : test::random_rigs(40)) {
    const HoropterPencil pencil(rr.rig);
    const Vec3d lc = rr.rig.left_centre(), rc = rr.rig.right_centre();
    for (int rep = 0; rep < 5; ++rep) {
      const double d1 = ud(g), d2 = d1 + 0.1 + std::fabs(ud(g));
      const Sphered s1 = pencil.sphere(d1), s2 = pencil.sphere(d2);
      // the pencil spheres themselves: through LC and RC, centre and radius as stated
      EXPECT_NEAR(s1.signed_power(cga::point(lc)), 0, 1e-13);
      EXPECT_NEAR(s1.signed_power(cga::point(rc)), 0, 1e-13);
      EXPECT_NEAR(dist(s1.centre(), rr.rig.egocentre() + rr.rig.forward() * d1), 0, 1e-13);
      EXPECT_NEAR(s1.radius(), std::hypot(rr.rig.half_baseline(), d1), 1e-13);
      // meet of two pencil spheres = s0 ∧ e3 up to the scale (d2 − d1)
      const Circled c12 = HoropterPencil::meet(s1, s2);
      double lambda = 0;
      const double res = relative_residual_up_to_scale(c12, pencil.pencil_circle(), &lambda);
      worst_scale = std::fmax(worst_scale, res);
      EXPECT_LT(res, 1e-12);
      EXPECT_NEAR(std::fabs(lambda), d2 - d1, 1e-12 * (d2 - d1 + 1));
      EXPECT_NEAR(c12.radius(), rr.rig.half_baseline(), 1e-12);
      EXPECT_NEAR(dist(c12.centre(), rr.rig.egocentre()), 0, 1e-12);
      // its (IPNS) wedge with s0 is zero: (s1 ∧ s2) ∧ s0
      const auto& b1 = static_cast<const Sphered::Base&>(s1);
      const auto& b2 = static_cast<const Sphered::Base&>(s2);
      const auto& b0 = static_cast<const Sphered::Base&>(pencil.unit_sphere());
      const auto w = (b1 ^ b2) ^ b0;
      const double wrel = cga::max_abs(w) / (cga::max_abs(b1 ^ b2) * cga::max_abs(b0));
      worst_wedge = std::fmax(worst_wedge, wrel);
      EXPECT_LT(wrel, 1e-12);
      // the paper's "meet that circle with s0": the same zero through the core's meet
      const PointPaird degenerate = pencil.paper_circle_meet_s0(d1, d2);
      worst_paper = std::fmax(worst_paper, cga::max_abs(degenerate) / (cga::max_abs(c12) * cga::max_abs(b0)));
      // way 1: the circle met with a plane through the baseline other than z = 0
      const auto p1 = pencil.poncelet_points(pencil.poncelet_from_circle(d1, d2, uk(g)));
      ASSERT_TRUE(p1.has_value());
      worst_circle = std::fmax(worst_circle, std::fmax(dist(p1->first, lc), dist(p1->second, rc)));
      EXPECT_LT(dist(p1->first, lc), 1e-12);
      EXPECT_LT(dist(p1->second, rc), 1e-12);
    }
    // way 2: the baseline line (IPNS π_a ∧ π_b) wedged with s0
    const auto p2 = pencil.poncelet_points(pencil.poncelet_from_line(uk(g), uk(g) + 1.5));
    ASSERT_TRUE(p2.has_value());
    worst_line = std::fmax(worst_line, std::fmax(dist(p2->first, lc), dist(p2->second, rc)));
    EXPECT_LT(dist(p2->first, lc), 1e-12);
    EXPECT_LT(dist(p2->second, rc), 1e-12);
    // the OPNS baseline line through the core's line_through gives the same pair
    const auto p3 = pencil.poncelet_points(cga::meet(cga::line_through(cga::point(lc), cga::point(rc)),
                                                     pencil.unit_sphere()));
    ASSERT_TRUE(p3.has_value());
    EXPECT_LT(dist(p3->first, lc), 1e-12);
    EXPECT_LT(dist(p3->second, rc), 1e-12);
  }
  EXPECT_LT(worst_paper, 1e-12);
  std::cout << "[figures] meet residual vs s0^e3 (relative, up to scale): " << worst_scale
            << "\n[figures] |(s1^s2)^s0| relative: " << worst_wedge
            << "\n[figures] |paper meet(z, s0)| relative: " << worst_paper
            << "\n[figures] Poncelet via circle^plane max error [m]: " << worst_circle
            << "\n[figures] Poncelet via line^s0 max error [m]: " << worst_line << "\n";
  RecordProperty("meet_residual", std::to_string(worst_scale));
  RecordProperty("poncelet_circle_err", std::to_string(worst_circle));
  RecordProperty("poncelet_line_err", std::to_string(worst_line));
}

TEST(HoropterPencil, SphereThroughPointAndPaperRadius) {
  std::mt19937_64 g(5);
  for (const auto& rr : test::random_rigs(10, 3)) {
    const HoropterPencil pencil(rr.rig);
    for (const Vec3d& p : test::random_points_in_front(rr.rig, 20, g)) {
      const auto s = pencil.sphere_through(p);
      ASSERT_TRUE(s.has_value());
      EXPECT_NEAR(s->first.signed_power(cga::point(p)), 0, 1e-12);
      EXPECT_NEAR(s->first.signed_power(cga::point(rr.rig.left_centre())), 0, 1e-12);
      // an independent check: the centre is equidistant from P and LC
      EXPECT_NEAR(dist(s->first.centre(), p), dist(s->first.centre(), rr.rig.left_centre()), 1e-12);
    }
    // ρ = ρ0 (1 + δ)  <=>  d = ρ0 √(δ(2 + δ))
    for (double delta : {0.0, 0.5, 1.0, 4.0, 19.0}) {
      const double d = pencil.delta_to_parameter(delta);
      EXPECT_NEAR(pencil.sphere(d).radius(), rr.rig.half_baseline() * (1 + delta), 1e-12);
    }
    // on the plane π0 no sphere of the pencil is singled out
    EXPECT_FALSE(pencil.parameter_through(rr.rig.base_from_head(Vec3d{0.3, 0.2, 0.0})).has_value());
    EXPECT_THROW((void)pencil.parameter_through(Vec3d{std::nan(""), 0, 1}), InvalidArgument);
    EXPECT_THROW((void)pencil.delta_to_parameter(-0.5), InvalidArgument);
  }
}

// Shown by (2): every point of the forward arc of P's horopter circle sees
// LC–RC under σ(P); on the Vieth–Müller circle through the fixation point it
// is the fixation's vergence angle. The arc points are sampled analytically
// in the head frame (circle of π_κ ∧ s(d): centre d cos κ·u_κ, radius
// √(ρ0² + d² cos² κ)); that the core's OPNS circle contains them is checked
// separately (X ∧ C = 0).
TEST(HoropterPencil, InscribedAngleOnHoropterAndViethMuellerCircles) {
  std::mt19937_64 g(17);
  double worst = 0, worst_vm = 0, worst_on = 0;
  const auto on_circle = [](const Circled& c, const Vec3d& q) {
    const auto& cb = static_cast<const Circled::Base&>(c);
    const auto& qb = static_cast<const cga::Point<double>::Base&>(cga::point(q));
    return cga::max_abs(qb ^ cb) / (cga::max_abs(qb) * cga::max_abs(cb));
  };
  for (const auto& rr : test::random_rigs(20, 9)) {
    const HoropterPencil pencil(rr.rig);
    const BinocularFrame frame(rr.rig);
    const double a = rr.rig.half_baseline();
    const Vec3d lh{-a, 0, 0}, rh{a, 0, 0};
    for (const Vec3d& p : test::random_points_in_front(rr.rig, 10, g)) {
      const Binoculard b = frame.to_binocular(p);
      const double d = *pencil.parameter_through(p);
      const Circled c = pencil.horopter_circle(b.kappa, d);
      EXPECT_NEAR(b.sigma, angle_at(p, rr.rig.left_centre(), rr.rig.right_centre()), 1e-12);
      // the core's circle contains P, LC and RC
      for (const Vec3d& q : {p, rr.rig.left_centre(), rr.rig.right_centre()}) {
        worst_on = std::fmax(worst_on, on_circle(c, q));
        EXPECT_LT(on_circle(c, q), 1e-12);
      }
      const Vec3d u{0, -std::sin(b.kappa), std::cos(b.kappa)};
      const double ck = std::cos(b.kappa);
      const Vec3d centre = u * (d * ck);
      const double r = std::sqrt(a * a + d * d * ck * ck);
      int on_arc = 0;
      for (int i = 0; i < 64; ++i) {
        const double t = 2 * std::numbers::pi * (i + 0.37) / 64;
        const Vec3d qh = centre + Vec3d{r * std::cos(t), 0, 0} + u * (r * std::sin(t));
        if (cga::dot(qh, u) <= 0) continue;  // the other arc sees π − σ
        ++on_arc;
        const Vec3d q = rr.rig.base_from_head(qh);
        EXPECT_LT(on_circle(c, q), 1e-12);
        const double e = std::fabs(angle_at(qh, lh, rh) - b.sigma);
        worst = std::fmax(worst, e);
        EXPECT_LT(e, 1e-12);
      }
      EXPECT_GT(on_arc, 8);
    }
    const auto vm = pencil.vieth_mueller_circle();
    ASSERT_TRUE(vm.has_value());
    const Vec3d f = *rr.rig.fixation_point();
    const double sf = angle_at(f, rr.rig.left_centre(), rr.rig.right_centre());
    if (rr.axes_meet) {
      EXPECT_NEAR(sf, rr.vergence, 1e-12);
    }
    // the Vieth–Müller circle in its plane: in-plane axes x̂ and w (F's part orthogonal to the baseline)
    const Vec3d fh = rr.rig.head_from_base(f);
    const Vec3d w = cga::normalized(Vec3d{0, fh.y, fh.z});
    const double sfp = std::hypot(fh.y, fh.z);
    const double h = (fh.x * fh.x + sfp * sfp - a * a) / (2 * sfp);
    const double rv = std::hypot(a, h);
    EXPECT_LT(on_circle(*vm, f), 1e-12);
    for (int i = 0; i < 64; ++i) {
      const double t = 2 * std::numbers::pi * (i + 0.37) / 64;
      const Vec3d qh = w * (h + rv * std::sin(t)) + Vec3d{rv * std::cos(t), 0, 0};
      if (cga::dot(qh, w) <= 0) continue;
      worst_on = std::fmax(worst_on, on_circle(*vm, rr.rig.base_from_head(qh)));
      EXPECT_LT(on_circle(*vm, rr.rig.base_from_head(qh)), 1e-12);
      const double e = std::fabs(angle_at(qh, lh, rh) - sf);
      worst_vm = std::fmax(worst_vm, e);
      EXPECT_LT(e, 1e-12);
    }
  }
  std::cout << "[figures] inscribed angle max error on horopter arcs [rad]: " << worst
            << "\n[figures] inscribed angle max error on Vieth-Mueller arcs [rad]: " << worst_vm
            << "\n[figures] max relative |X ^ C| of arc points on the core's circles: " << worst_on << "\n";
}

// The worked example of docs/binocular.md: B = 1 (the paper's unit), head frame = base.
TEST(HoropterPencil, WorkedExampleNumbers) {
  const StereoRig rig = StereoRig::from_angles(1.0, 2 * std::atan(0.5 / 2.0));  // fixation at 2 on the median line
  const HoropterPencil pencil(rig);
  const Sphered s1 = pencil.sphere(0.5), s2 = pencil.sphere(1.3);
  const Circled c = HoropterPencil::meet(s1, s2), c0 = pencil.pencil_circle();
  double lambda = 0;
  const double res = relative_residual_up_to_scale(c, c0, &lambda);
  const auto& b0 = static_cast<const Sphered::Base&>(pencil.unit_sphere());
  const double wedge = cga::max_abs((static_cast<const Sphered::Base&>(s1) ^ static_cast<const Sphered::Base&>(s2)) ^ b0);
  const auto pp1 = pencil.poncelet_points(pencil.poncelet_from_circle(0.5, 1.3, 0.0));
  const auto pp2 = pencil.poncelet_points(pencil.poncelet_from_line());
  ASSERT_TRUE(pp1 && pp2);
  std::cout.precision(17);
  std::cout << "[example] s(0.5): centre z " << s1.centre().z << " radius " << s1.radius() << " (sqrt(0.25+0.25) = "
            << std::sqrt(0.5) << ")\n[example] meet(s(0.5), s(1.3)) = lambda * (s0^e3), lambda = " << lambda
            << ", residual " << res << "; circle centre (" << c.centre().x << ", " << c.centre().y << ", "
            << c.centre().z << ") radius " << c.radius() << " normal z " << c.normal().z
            << "\n[example] max |(s1^s2)^s0| = " << wedge << "; max |meet(z, s0)| = "
            << cga::max_abs(pencil.paper_circle_meet_s0(0.5, 1.3)) << "\n[example] Poncelet via z ^ pi_0: ("
            << pp1->first.x << ", " << pp1->first.y << ", " << pp1->first.z << ") (" << pp1->second.x << ", "
            << pp1->second.y << ", " << pp1->second.z << ")\n[example] Poncelet via L ^ s0: (" << pp2->first.x << ", "
            << pp2->first.y << ", " << pp2->first.z << ") (" << pp2->second.x << ", " << pp2->second.y << ", "
            << pp2->second.z << ")\n";
  EXPECT_NEAR(std::fabs(lambda), 0.8, 1e-15);
  EXPECT_LT(wedge, 1e-15);
  EXPECT_NEAR(pp1->first.x, -0.5, 1e-15);
  EXPECT_NEAR(pp2->second.x, 0.5, 1e-15);
  // ρi = ½(1 + δ) (B = 1) against √(ρ0² + d²): d = ½√(δ(2 + δ)); far point on the median line z = d + ρ
  for (double delta : {0.0, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    const double d = pencil.delta_to_parameter(delta);
    const double rho = pencil.sphere(d).radius();
    const double zfar = d + rho;
    std::cout << "[example] delta " << delta << ": d " << d << ", rho " << rho << " (1/2(1+delta) = "
              << 0.5 * (1 + delta) << "), far point z " << zfar << ", sigma there "
              << binocular_from_head(Vec3d{0, 0, zfar}, 0.5).sigma << "\n";
    EXPECT_NEAR(rho, 0.5 * (1 + delta), 1e-15);
    // σ on the far arc of that sphere's median circle: the inscribed angle = atan(ρ0/d) (d > 0)
    if (delta > 0) {
      EXPECT_NEAR(binocular_from_head(Vec3d{0, 0, zfar}, 0.5).sigma, std::atan(0.5 / d), 1e-14);
    }
  }
}

// Real data: cv::stereoCalibrate on six OpenCV sample chessboard pairs (9x6 inner
// corners, 25 mm squares), then the rig. Independent truth: cv::stereoRectify puts
// both centres on its rectified x axis, so that axis (row 0 of R1, in left camera
// coordinates) must be the head frame's x axis.
TEST(StereoRig, RealCalibrationAgreesWithStereoRectify) {
  const std::string dir = std::string(HOROPTER_DATA_CACHE) + "/binocular/chessboard/";
  if (!std::filesystem::exists(dir + "left01.jpg")) {
    const char* ci = std::getenv("CI");
    if (ci != nullptr && std::string(ci) == "true") FAIL() << "missing " << dir << " (run scripts/fetch-data.sh)";
    GTEST_SKIP() << "missing " << dir << " (run scripts/fetch-data.sh)";
  }
  const cv::Size board(9, 6);
  std::vector<cv::Point3f> grid;
  for (int r = 0; r < board.height; ++r)
    for (int c = 0; c < board.width; ++c) grid.emplace_back(0.025f * c, 0.025f * r, 0.0f);
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> pl, pr;
  cv::Size size;
  for (int i = 1; i <= 6; ++i) {
    const cv::Mat l = cv::imread(dir + "left0" + std::to_string(i) + ".jpg", cv::IMREAD_GRAYSCALE);
    const cv::Mat r = cv::imread(dir + "right0" + std::to_string(i) + ".jpg", cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(l.empty() || r.empty());
    size = l.size();
    std::vector<cv::Point2f> cl, cr;
    const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
    if (!cv::findChessboardCorners(l, board, cl, flags) || !cv::findChessboardCorners(r, board, cr, flags)) continue;
    const auto crit = cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 30, 0.01);
    cv::cornerSubPix(l, cl, cv::Size(11, 11), cv::Size(-1, -1), crit);
    cv::cornerSubPix(r, cr, cv::Size(11, 11), cv::Size(-1, -1), crit);
    obj.push_back(grid);
    pl.push_back(cl);
    pr.push_back(cr);
  }
  ASSERT_GE(obj.size(), 4u);
  cv::Mat K1 = cv::initCameraMatrix2D(obj, pl, size), K2 = cv::initCameraMatrix2D(obj, pr, size), D1, D2, R, T, E, F;
  const double rms = cv::stereoCalibrate(obj, pl, pr, K1, D1, K2, D2, size, R, T, E, F,
                                         cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST);
  const StereoRig rig = rig_from_stereo_calibration(R, T);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K1, D1, K2, D2, size, R, T, R1, R2, P1, P2, Q);
  const Vec3d x_rect{R1.at<double>(0, 0), R1.at<double>(0, 1), R1.at<double>(0, 2)};
  const Vec3d z_rect{R1.at<double>(2, 0), R1.at<double>(2, 1), R1.at<double>(2, 2)};
  const double ex = cga::norm(rig.head_x() - x_rect);
  const double ez = std::acos(std::fmin(1.0, cga::dot(rig.forward(), z_rect)));
  std::cout << "[figures] real calibration (" << obj.size() << " pairs, rms " << rms << " px): baseline "
            << rig.baseline() * 1000 << " mm, vergence " << rig.vergence() << " rad, version " << rig.version()
            << " rad; |x_H - x_rect| " << ex << ", angle(z_H, z_rect) " << ez << " rad\n";
  EXPECT_LT(rms, 1.0);
  EXPECT_NEAR(rig.baseline(), cv::norm(T), 1e-12);
  EXPECT_LT(ex, 1e-9);  // exact up to OpenCV's own rounding
  // the rectified optical axis is a (minimal-rotation) compromise of the two axes, the head
  // z the normalised orthogonal part of their sum: close, not identical
  EXPECT_LT(ez, 1e-3);
  // and P2 confirms the right centre at +B on that axis
  EXPECT_NEAR(-P2.at<double>(0, 3) / P2.at<double>(0, 0), rig.baseline(), 1e-9);
}
