// The colour tracker on synthetic frames: a red ellipse moving and turning
// over a noisy, cluttered background; accuracy, the 180° rule, loss and
// re-acquisition, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/imgproc.hpp>

#include "error_of.hpp"
#include "horopter/error.hpp"
#include "horopter/foveation/tracker.hpp"

namespace {

using horopter::InvalidArgument;
using horopter::foveation::ColourTracker;
using horopter::foveation::Ellipse;
using test_util::error_of;

constexpr double kPi = std::numbers::pi;

/// A 640 × 480 frame: grey noise, a green and a blue blob (clutter of other
/// colours), and the object, a red filled ellipse drawn with 1/16 px precision.
cv::Mat frame(const Ellipse* object, int seed) {
  cv::Mat img(480, 640, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(img, cv::RNG::NORMAL, cv::Scalar::all(110), cv::Scalar::all(25));
  cv::circle(img, {120, 400}, 40, cv::Scalar(40, 170, 40), cv::FILLED);
  cv::rectangle(img, cv::Rect(500, 50, 90, 60), cv::Scalar(180, 60, 30), cv::FILLED);
  if (object != nullptr) {
    constexpr int shift = 4;
    const cv::Point c(int(std::lround(object->centre.x() * 16)), int(std::lround(object->centre.y() * 16)));
    const cv::Size ax(int(std::lround(object->a * 16)), int(std::lround(object->b * 16)));
    cv::ellipse(img, c, ax, object->angle * 180 / kPi, 0, 360, cv::Scalar(30, 40, 200), cv::FILLED, cv::LINE_8, shift);
    // a little per-pixel noise on the object too
    cv::Mat noise(img.size(), CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(12));
    img += noise;
  }
  return img;
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

TEST(Tracker, FollowsAMovingTurningEllipseWithoutFlipping) {
  Ellipse truth{{150, 240}, 40, 22, 0.2};
  ColourTracker tracker(frame(&truth, 0), truth);
  double worst_centre = 0, worst_axes = 0, worst_angle = 0, prev_angle = truth.angle;
  for (int f = 1; f <= 70; ++f) {
    truth.centre += Eigen::Vector2d(5, 1.5 * std::sin(0.2 * f));
    truth.angle += 4 * kPi / 180;  // 280° in all: through the 180° ambiguity
    const auto r = tracker.track(frame(&truth, f));
    ASSERT_TRUE(r.found) << f;
    EXPECT_FALSE(r.reacquired);
    worst_centre = std::max(worst_centre, (r.ellipse.centre - truth.centre).norm());
    worst_axes = std::max({worst_axes, std::abs(r.ellipse.a - truth.a), std::abs(r.ellipse.b - truth.b)});
    worst_angle = std::max(worst_angle, std::abs(wrap(r.ellipse.angle - truth.angle)));
    EXPECT_LT(std::abs(r.ellipse.angle - prev_angle), 10 * kPi / 180) << "the window turned by a jump at frame " << f;
    prev_angle = r.ellipse.angle;
  }
  EXPECT_LE(worst_centre, 1.0);
  EXPECT_LE(worst_axes, 1.0);
  EXPECT_LE(worst_angle, 2 * kPi / 180);
  // The unwrapped angle went on past π: no flip back by 180°.
  EXPECT_NEAR(prev_angle, truth.angle, 2 * kPi / 180);
  std::cout << "centre error <= " << worst_centre << " px, axes <= " << worst_axes << " px, angle <= "
            << worst_angle * 180 / kPi << " deg\n";
}

TEST(Tracker, NearCircularObjectKeepsItsWindowOrientation) {
  // A nearly round object: its major axis swaps with noise; the rule keeps
  // the angle within ±45° of the previous instead of jumping by 90°.
  Ellipse truth{{320, 240}, 35, 34, 0.0};
  ColourTracker tracker(frame(&truth, 100), truth);
  double prev = 0;
  for (int f = 1; f <= 20; ++f) {
    truth.centre.x() += 3;
    const auto r = tracker.track(frame(&truth, 100 + f));
    ASSERT_TRUE(r.found);
    EXPECT_LE(std::abs(r.ellipse.angle - prev), kPi / 4 + 1e-9) << f;
    prev = r.ellipse.angle;
    EXPECT_LE((r.ellipse.centre - truth.centre).norm(), 1.0);
  }
}

TEST(Tracker, ReacquiresAfterTheObjectLeavesTheView) {
  Ellipse truth{{300, 200}, 30, 18, 0.5};
  ColourTracker tracker(frame(&truth, 7), truth);
  int f = 1, out_frames = 0, lost_frames = 0;
  // Leave across the right edge at 20 px/frame, stay out for 12 frames.
  for (; out_frames < 12; ++f) {
    truth.centre.x() += 20;
    const bool outside = truth.centre.x() - truth.a > 640;
    const auto r = tracker.track(frame(&truth, 7 + f));
    if (outside) {
      ++out_frames;
      EXPECT_FALSE(r.found) << "found an object that is out of view at frame " << f;
      ++lost_frames;
    } else if (truth.centre.x() + truth.a < 630) {
      ASSERT_TRUE(r.found) << f;
      EXPECT_LE((r.ellipse.centre - truth.centre).norm(), 1.0) << f;
    }
  }
  EXPECT_TRUE(tracker.lost());
  EXPECT_GE(tracker.frames_lost(), 10);
  // Re-enter from the left edge, lower down, moving right.
  truth.centre = {-40, 300};
  int entered = -1, reacquired = -1;
  for (int k = 0; k < 30; ++k, ++f) {
    truth.centre.x() += 15;
    const auto r = tracker.track(frame(&truth, 7 + f));
    const bool inside = truth.centre.x() - truth.a >= 0;
    if (inside && entered < 0) entered = k;
    if (r.found && (r.ellipse.centre - truth.centre).norm() < 2.0 && reacquired < 0 && inside) reacquired = k;
    if (reacquired >= 0 && inside) {
      EXPECT_TRUE(r.found) << k;
      EXPECT_LE((r.ellipse.centre - truth.centre).norm(), 1.0) << k;
    }
  }
  ASSERT_GE(entered, 0);
  ASSERT_GE(reacquired, 0) << "never re-acquired";
  EXPECT_LE(reacquired - entered, 10);
  std::cout << "lost for " << lost_frames << " frames out of view; re-acquired " << reacquired - entered
            << " frames after re-entering\n";
}

TEST(Tracker, BadInputIsAnError) {
  const Ellipse e{{300, 200}, 30, 18, 0.5};
  const cv::Mat img = frame(&e, 1);
  EXPECT_NE(error_of<InvalidArgument>([&] { ColourTracker(cv::Mat(), e); }).what.find("the image is empty"),
            std::string::npos);
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  EXPECT_NE(error_of<InvalidArgument>([&] { ColourTracker(grey, e); }).what.find("8-bit BGR"), std::string::npos);
  EXPECT_NE(error_of<InvalidArgument>([&] { ColourTracker(img, Ellipse{{300, 200}, 0, 18, 0}); })
                .what.find("degenerate ellipse"),
            std::string::npos);
  // a grey image: no colour to learn
  const cv::Mat flat(480, 640, CV_8UC3, cv::Scalar::all(120));
  EXPECT_NE(error_of<InvalidArgument>([&] { ColourTracker(flat, Ellipse{{300, 300}, 20, 20, 0}); })
                .what.find("too few coloured pixels"),
            std::string::npos);
  ColourTracker t(img, e);
  cv::Mat small;
  cv::resize(img, small, {320, 240});
  EXPECT_NE(error_of<InvalidArgument>([&] { (void)t.track(small); }).what.find("size differs"), std::string::npos);
  horopter::foveation::TrackerOptions o;
  o.lost_ratio = 1.5;
  EXPECT_NE(error_of<InvalidArgument>([&] { ColourTracker(img, e, o); })
                .what.find("foveation::TrackerOptions: lost_ratio must be in [0, 1)"),
            std::string::npos);
}

}  // namespace
