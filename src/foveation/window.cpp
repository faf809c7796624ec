#include "horopter/foveation/window.hpp"

#include <cmath>
#include <string>

#include "horopter/error.hpp"

namespace horopter::foveation {

namespace {
void check_size(const WindowOptions& o, const std::string& where) {
  if (o.width < 2 || o.height < 2)
    throw InvalidArgument(where + ": the window must be at least 2 x 2 pixels", {},
                          std::to_string(o.width) + "x" + std::to_string(o.height));
}
}  // namespace

cv::Matx23d window_from_image(const Ellipse& e, const WindowOptions& o) {
  const std::string where = "foveation::window_from_image";
  check_size(o, where);
  e.validate(where);
  const double sx = o.width / (2.0 * e.a), sy = o.height / (2.0 * e.b);
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  // rows of S Rθᵀ: sx uᵀ, sy vᵀ with u = (c, s), v = (−s, c)
  const double m00 = sx * c, m01 = sx * s, m10 = -sy * s, m11 = sy * c;
  const double cwx = 0.5 * (o.width - 1), cwy = 0.5 * (o.height - 1);
  return {m00, m01, cwx - (m00 * e.centre.x() + m01 * e.centre.y()),  //
          m10, m11, cwy - (m10 * e.centre.x() + m11 * e.centre.y())};
}

cv::Mat window_mask(const WindowOptions& o) {
  check_size(o, "foveation::window_mask");
  cv::Mat mask(o.height, o.width, CV_8U);
  const double cwx = 0.5 * (o.width - 1), cwy = 0.5 * (o.height - 1), ax = 0.5 * o.width, ay = 0.5 * o.height;
  for (int y = 0; y < o.height; ++y) {
    auto* row = mask.ptr<unsigned char>(y);
    const double dy = (y - cwy) / ay;
    for (int x = 0; x < o.width; ++x) {
      const double dx = (x - cwx) / ax;
      row[x] = dx * dx + dy * dy <= 1.0 ? 255 : 0;
    }
  }
  return mask;
}

void warp_window(const cv::Mat& image, const Ellipse& e, ObjectWindow& out, const WindowOptions& o) {
  const std::string where = "foveation::warp_window";
  if (image.empty()) throw InvalidArgument(where + ": the image is empty");
  const cv::Matx23d M = window_from_image(e, o);
  // The ellipse's bounding box (half-extents √(a² cos² + b² sin²) ...) must meet the image.
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  const double hx = std::hypot(e.a * c, e.b * s), hy = std::hypot(e.a * s, e.b * c);
  if (e.centre.x() + hx < -0.5 || e.centre.x() - hx > image.cols - 0.5 || e.centre.y() + hy < -0.5 ||
      e.centre.y() - hy > image.rows - 0.5)
    throw InvalidArgument(where + ": the ellipse lies entirely outside the image", {},
                          std::to_string(image.cols) + "x" + std::to_string(image.rows));
  cv::warpAffine(image, out.image, M, cv::Size(o.width, o.height), o.interpolation, cv::BORDER_CONSTANT, o.fill);
  if (out.mask.rows != o.height || out.mask.cols != o.width || out.outside.size() != out.mask.size()) {
    out.mask = window_mask(o);
    cv::bitwise_not(out.mask, out.outside);
  }
  if (o.mask_outside) out.image.setTo(o.fill, out.outside);
  out.window_from_image = M;
  out.ellipse = e;
}

ObjectWindow warp_window(const cv::Mat& image, const Ellipse& e, const WindowOptions& o) {
  ObjectWindow w;
  warp_window(image, e, w, o);
  return w;
}

}  // namespace horopter::foveation
