#include "horopter/foveation/ellipse.hpp"

#include <numbers>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::foveation {

namespace {
std::string ellipse_text(const Ellipse& e) {
  std::ostringstream s;
  s << "centre (" << e.centre.x() << ", " << e.centre.y() << "), a " << e.a << ", b " << e.b << ", angle " << e.angle;
  return s.str();
}
}  // namespace

void Ellipse::validate(const std::string& where) const {
  if (!(centre.allFinite() && std::isfinite(a) && std::isfinite(b) && std::isfinite(angle)))
    throw InvalidArgument(where + ": degenerate ellipse: a parameter is not finite", {}, ellipse_text(*this));
  if (!(a >= kMinSemiAxis && b >= kMinSemiAxis))
    throw InvalidArgument(where + ": degenerate ellipse: both semi-axes must be >= 0.5 px", {}, ellipse_text(*this));
}

Ellipse Ellipse::from_rotated_rect(const cv::RotatedRect& r) {
  Ellipse e;
  e.centre = {r.center.x, r.center.y};
  const double theta = double(r.angle) * std::numbers::pi / 180.0;
  if (r.size.width >= r.size.height) {
    e.a = 0.5 * r.size.width;
    e.b = 0.5 * r.size.height;
    e.angle = theta;
  } else {
    e.a = 0.5 * r.size.height;
    e.b = 0.5 * r.size.width;
    e.angle = theta + 0.5 * std::numbers::pi;
  }
  return e;
}

cv::RotatedRect Ellipse::rotated_rect() const {
  return cv::RotatedRect(cv::Point2f(float(centre.x()), float(centre.y())), cv::Size2f(float(2 * a), float(2 * b)),
                         float(angle * 180.0 / std::numbers::pi));
}

Ellipse Ellipse::from_moments(const cv::Moments& m) {
  if (!(m.m00 > 0)) throw InvalidArgument("foveation::Ellipse::from_moments: the region is empty (m00 <= 0)");
  const double cxx = m.mu20 / m.m00, cyy = m.mu02 / m.m00, cxy = m.mu11 / m.m00;
  // eigenvalues of [cxx cxy; cxy cyy]; the major axis direction from atan2
  const double mean = 0.5 * (cxx + cyy), diff = 0.5 * (cxx - cyy);
  const double root = std::sqrt(diff * diff + cxy * cxy);
  Ellipse e;
  e.centre = {m.m10 / m.m00, m.m01 / m.m00};
  e.a = 2.0 * std::sqrt(std::max(0.0, mean + root));  // a uniform ellipse has variance a²/4 along its axis
  e.b = 2.0 * std::sqrt(std::max(0.0, mean - root));
  e.angle = 0.5 * std::atan2(2 * cxy, cxx - cyy);
  return e;
}

}  // namespace horopter::foveation
