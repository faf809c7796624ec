// The object window: the tracker's ellipse onto the window's inscribed
// ellipse, checked analytically (boundary points through the affine map) and
// on a rendered, anti-aliased filled ellipse (the warped region's boundary
// and moments); the mask; the ellipse conversions; bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/foveation/window.hpp"

namespace {

using horopter::InvalidArgument;
using horopter::foveation::Ellipse;
using horopter::foveation::WindowOptions;
using test_util::error_of;

constexpr double kPi = std::numbers::pi;

Eigen::Vector2d apply(const cv::Matx23d& M, const Eigen::Vector2d& p) {
  return {M(0, 0) * p.x() + M(0, 1) * p.y() + M(0, 2), M(1, 0) * p.x() + M(1, 1) * p.y() + M(1, 2)};
}

/// Coverage of the filled ellipse per pixel (8 × 8 samples per pixel), CV_32F in [0, 1].
cv::Mat render_ellipse(const Ellipse& e, int w, int h) {
  cv::Mat img(h, w, CV_32F);
  const Eigen::Vector2d u = e.u(), v = e.v();
  constexpr int n = 8;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int inside = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Eigen::Vector2d p(x - 0.5 + (i + 0.5) / n - e.centre.x(), y - 0.5 + (j + 0.5) / n - e.centre.y());
          const double s = p.dot(u) / e.a, t = p.dot(v) / e.b;
          inside += s * s + t * t <= 1.0;
        }
      img.at<float>(y, x) = float(inside) / float(n * n);
    }
  return img;
}

double bilinear(const cv::Mat& img, double x, double y) {
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const auto at = [&](int xx, int yy) { return double(img.at<float>(yy, xx)); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

const Ellipse kCases[] = {
    {{300.3, 200.7}, 60, 45, 30 * kPi / 180},    // mild down-scale... up-scale 1.33
    {{350.8, 260.2}, 200, 90, 100 * kPi / 180},  // down-scale 0.4 / 0.67
    {{120.1, 380.6}, 30, 20, -170 * kPi / 180},  // up-scale 2.7 / 3, near the image corner
    {{420.0, 150.0}, 45, 44, 179.9 * kPi / 180}, // nearly a circle, angle near π
};

TEST(Window, BoundaryPointsMapOntoTheInscribedEllipse) {
  const WindowOptions o;  // 160 × 120
  double worst = 0;
  for (const Ellipse& e : kCases) {
    const cv::Matx23d M = horopter::foveation::window_from_image(e, o);
    for (int k = 0; k < 360; ++k) {
      const double s = k * kPi / 180;
      const Eigen::Vector2d expected(79.5 + 80 * std::cos(s), 59.5 + 60 * std::sin(s));
      const Eigen::Vector2d got = apply(M, e.point(s));
      const double err = got.allFinite() ? (got - expected).norm() : std::numeric_limits<double>::infinity();
      worst = std::max(worst, err);
    }
    // the centre to the window centre; the first axis along the window's x axis
    EXPECT_LE((apply(M, e.centre) - Eigen::Vector2d(79.5, 59.5)).norm(), 1e-9);
    const Eigen::Vector2d du = apply(M, e.centre + e.u()) - apply(M, e.centre);
    EXPECT_NEAR(du.y(), 0, 1e-12);
    EXPECT_GT(du.x(), 0);
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(Window, RenderedEllipseWarpsToTheInscribedEllipse) {
  WindowOptions o;
  o.mask_outside = false;  // measure the warped region itself
  for (const Ellipse& e : kCases) {
    const cv::Mat img = render_ellipse(e, 640, 480);
    const auto win = horopter::foveation::warp_window(img, e, o);
    ASSERT_EQ(win.image.size(), cv::Size(160, 120));
    ASSERT_EQ(win.image.type(), CV_32F);
    // (1) the 0.5 level along rays from the window centre, where the boundary
    // lies between pixel centres
    double worst = 0;
    int rays = 0;
    for (int k = 0; k < 360; ++k) {
      const double phi = k * kPi / 180, c = std::cos(phi), s = std::sin(phi);
      const double r_true = 1.0 / std::hypot(c / 80.0, s / 60.0);
      const Eigen::Vector2d edge(79.5 + r_true * c, 59.5 + r_true * s);
      if (edge.x() < 1 || edge.x() > 158 || edge.y() < 1 || edge.y() > 118) continue;
      double prev_r = 0, prev_v = bilinear(win.image, 79.5, 59.5), r_meas = -1;
      for (double r = 0.05; r < r_true + 3; r += 0.05) {
        const double val = bilinear(win.image, 79.5 + r * c, 59.5 + r * s);
        if (prev_v >= 0.5 && val < 0.5) {
          r_meas = prev_r + (prev_v - 0.5) / (prev_v - val) * (r - prev_r);
          break;
        }
        prev_r = r;
        prev_v = val;
      }
      ASSERT_GT(r_meas, 0) << "no edge on the ray at " << k << " degrees";
      worst = std::max(worst, std::abs(r_meas - r_true));
      ++rays;
    }
    EXPECT_GT(rays, 200);
    EXPECT_LE(worst, 0.5) << "ellipse a " << e.a << " b " << e.b;
    // (2) the intensity moments of the warped region: the inscribed ellipse
    const Ellipse got = Ellipse::from_moments(cv::moments(win.image, false));
    EXPECT_NEAR(got.centre.x(), 79.5, 0.5);
    EXPECT_NEAR(got.centre.y(), 59.5, 0.5);
    EXPECT_NEAR(got.a, 80, 0.5);
    EXPECT_NEAR(got.b, 60, 0.5);
    EXPECT_NEAR(std::sin(got.angle), 0, 0.01);  // major axis along x
    std::cout << "a " << e.a << " b " << e.b << ": ray edge error <= " << worst << " px; moments centre ("
              << got.centre.x() << ", " << got.centre.y() << ") axes " << got.a << " " << got.b << "\n";
  }
}

TEST(Window, PixelsOutsideTheEllipseAreMasked) {
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(10, 200, 77));
  const Ellipse e{{320, 240}, 100, 50, 0.4};
  const auto win = horopter::foveation::warp_window(img, e);
  ASSERT_EQ(win.image.type(), CV_8UC3);
  ASSERT_EQ(win.mask.size(), cv::Size(160, 120));
  int inside = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const double dx = (x - 79.5) / 80, dy = (y - 59.5) / 60;
      const bool in = dx * dx + dy * dy <= 1;
      inside += in;
      ASSERT_EQ(win.mask.at<unsigned char>(y, x), in ? 255 : 0) << x << " " << y;
      const auto px = win.image.at<cv::Vec3b>(y, x);
      if (in) {
        ASSERT_EQ(px, cv::Vec3b(10, 200, 77)) << x << " " << y;
      } else {
        ASSERT_EQ(px, cv::Vec3b(0, 0, 0)) << x << " " << y;
      }
    }
  EXPECT_NEAR(inside, kPi * 80 * 60, 160);  // area of the inscribed ellipse, ± the boundary's pixels
  // A 64 × 48 window and another fill.
  WindowOptions o;
  o.width = 64;
  o.height = 48;
  o.fill = cv::Scalar::all(255);
  const auto small = horopter::foveation::warp_window(img, e, o);
  EXPECT_EQ(small.image.size(), cv::Size(64, 48));
  EXPECT_EQ(small.image.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(small.image.at<cv::Vec3b>(24, 32), cv::Vec3b(10, 200, 77));
}

TEST(Window, ReusedBuffersGiveTheSameWindow) {
  const cv::Mat img = render_ellipse(kCases[0], 640, 480);
  horopter::foveation::ObjectWindow w;
  horopter::foveation::warp_window(img, kCases[0], w);
  const auto* data = w.image.data;
  horopter::foveation::warp_window(img, kCases[0], w);
  EXPECT_EQ(w.image.data, data);  // no reallocation
  const auto fresh = horopter::foveation::warp_window(img, kCases[0]);
  EXPECT_EQ(cv::norm(w.image, fresh.image, cv::NORM_INF), 0.0);
}

TEST(Ellipse, RotatedRectConversionsAgreeWithOpenCV) {
  // cv::RotatedRect::points() are c ± (w/2) u ± (h/2) v.
  for (const cv::RotatedRect& r : {cv::RotatedRect({100.5f, 80.25f}, {60.f, 20.f}, 25.f),
                                   cv::RotatedRect({10.f, 20.f}, {20.f, 60.f}, -40.f)}) {
    const Ellipse e = Ellipse::from_rotated_rect(r);
    EXPECT_GE(e.a, e.b);
    cv::Point2f corners[4];
    r.points(corners);
    const Eigen::Vector2d u = e.u() * e.a, v = e.v() * e.b;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(e.centre + u + v), Eigen::Vector2d(e.centre + u - v),
                                     Eigen::Vector2d(e.centre - u + v), Eigen::Vector2d(e.centre - u - v)}) {
      double best = 1e9;
      for (const auto& c : corners) best = std::min(best, std::hypot(p.x() - c.x, p.y() - c.y));
      EXPECT_LE(best, 1e-4);
    }
    const cv::RotatedRect back = e.rotated_rect();
    EXPECT_NEAR(back.size.width, std::max(r.size.width, r.size.height), 1e-4);
  }
  // Moments of a rendered ellipse give the ellipse back.
  const Ellipse truth{{200.2, 150.7}, 50, 20, 0.3};
  const Ellipse m = Ellipse::from_moments(cv::moments(render_ellipse(truth, 400, 300), false));
  EXPECT_NEAR(m.centre.x(), 200.2, 0.01);
  EXPECT_NEAR(m.centre.y(), 150.7, 0.01);
  EXPECT_NEAR(m.a, 50, 0.05);
  EXPECT_NEAR(m.b, 20, 0.05);
  EXPECT_NEAR(m.angle, 0.3, 1e-3);
  EXPECT_FALSE(error_of<InvalidArgument>([] { (void)Ellipse::from_moments(cv::Moments()); }).what.empty());
}

TEST(Window, DegenerateEllipseAndBadInputAreErrors) {
  const cv::Mat img(480, 640, CV_8U, cv::Scalar(1));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Ellipse& e : {Ellipse{{320, 240}, 0, 10, 0}, Ellipse{{320, 240}, 10, -1, 0}, Ellipse{{320, 240}, 10, 0.3, 0},
                           Ellipse{{320, 240}, 1e-12, 1e-12, 0}}) {
    const auto err = error_of<InvalidArgument>([&] { (void)horopter::foveation::warp_window(img, e); });
    EXPECT_NE(err.what.find("foveation::window_from_image: degenerate ellipse: both semi-axes must be >= 0.5 px"),
              std::string::npos)
        << err.what;
  }
  for (const Ellipse& e : {Ellipse{{nan, 240}, 10, 10, 0}, Ellipse{{320, 240}, 10, 10, nan},
                           Ellipse{{320, 240}, std::numeric_limits<double>::infinity(), 10, 0}}) {
    const auto err = error_of<InvalidArgument>([&] { (void)horopter::foveation::warp_window(img, e); });
    EXPECT_NE(err.what.find("degenerate ellipse: a parameter is not finite"), std::string::npos) << err.what;
  }
  const Ellipse ok{{320, 240}, 40, 30, 0};
  EXPECT_NE(error_of<InvalidArgument>([&] { (void)horopter::foveation::warp_window(cv::Mat(), ok); })
                .what.find("the image is empty"),
            std::string::npos);
  WindowOptions tiny;
  tiny.width = 1;
  EXPECT_NE(error_of<InvalidArgument>([&] { (void)horopter::foveation::warp_window(img, ok, tiny); })
                .what.find("at least 2 x 2"),
            std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([&] { (void)horopter::foveation::warp_window(img, Ellipse{{-100, 240}, 40, 30, 0}); })
                .what.find("entirely outside the image"),
            std::string::npos);
}

}  // namespace
