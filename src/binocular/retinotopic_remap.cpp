#include "horopter/binocular/remap.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "horopter/error.hpp"

namespace horopter::binocular {

namespace {
bool finite(const std::complex<double>& z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }
}  // namespace

RetinotopicRemap::RetinotopicRemap(Fn forward, Fn inverse, cv::Size image_size, cv::Point2d fovea,
                                   cv::Size cortical_size, CorticalWindow window, bool pixel_centres)
    : image_size_(image_size), cortical_size_(cortical_size), fovea_(fovea), window_(window), centres_(pixel_centres) {
  if (image_size.width <= 0 || image_size.height <= 0 || cortical_size.width <= 0 || cortical_size.height <= 0)
    throw InvalidArgument("RetinotopicRemap: image and cortical sizes must be positive");
  if (!(std::isfinite(window.u_min) && std::isfinite(window.u_max) && std::isfinite(window.v_min) &&
        std::isfinite(window.v_max) && window.u_max > window.u_min && window.v_max > window.v_min))
    throw InvalidArgument("RetinotopicRemap: the cortical window must be finite and non-empty");
  if (!(std::isfinite(fovea.x) && std::isfinite(fovea.y))) throw InvalidArgument("RetinotopicRemap: fovea not finite");
  if (!forward || !inverse) throw InvalidArgument("RetinotopicRemap: forward and inverse maps are required");
  const float outside = -1e6f;  // far outside: cv::remap fills with the border value
  cx_.create(cortical_size, CV_32F);
  cy_.create(cortical_size, CV_32F);
  for (int r = 0; r < cortical_size.height; ++r) {
    auto* px = cx_.ptr<float>(r);
    auto* py = cy_.ptr<float>(r);
    for (int c = 0; c < cortical_size.width; ++c) {
      const std::complex<double> z = inverse(w_of_pixel(c, r));
      if (finite(z)) {
        px[c] = static_cast<float>(fovea.x + z.real());
        py[c] = static_cast<float>(fovea.y + z.imag());
      } else {
        px[c] = py[c] = outside;
      }
    }
  }
  ix_.create(image_size, CV_32F);
  iy_.create(image_size, CV_32F);
  for (int r = 0; r < image_size.height; ++r) {
    auto* px = ix_.ptr<float>(r);
    auto* py = iy_.ptr<float>(r);
    for (int c = 0; c < image_size.width; ++c) {
      const std::complex<double> w = forward({c - fovea.x, r - fovea.y});
      if (finite(w)) {
        const cv::Point2d p = pixel_of_w(w);
        px[c] = static_cast<float>(p.x);
        py[c] = static_cast<float>(p.y);
      } else {
        px[c] = py[c] = outside;
      }
    }
  }
  ++built_;
}

std::complex<double> RetinotopicRemap::w_of_pixel(double col, double row) const {
  const double off = centres_ ? 0.5 : 0.0;
  const double du = (window_.u_max - window_.u_min) / cortical_size_.width;
  const double dv = (window_.v_max - window_.v_min) / cortical_size_.height;
  return {window_.u_min + (col + off) * du, window_.v_min + (row + off) * dv};
}

cv::Point2d RetinotopicRemap::pixel_of_w(std::complex<double> w) const {
  const double off = centres_ ? 0.5 : 0.0;
  const double du = (window_.u_max - window_.u_min) / cortical_size_.width;
  const double dv = (window_.v_max - window_.v_min) / cortical_size_.height;
  return {(w.real() - window_.u_min) / du - off, (w.imag() - window_.v_min) / dv - off};
}

CorticalWindow RetinotopicRemap::fit_window(const Fn& forward, cv::Size image_size, cv::Point2d fovea) {
  if (image_size.width <= 0 || image_size.height <= 0) throw InvalidArgument("fit_window: empty image size");
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (int r = 0; r < image_size.height; ++r)
    for (int c = 0; c < image_size.width; ++c) {
      const auto w = forward({c - fovea.x, r - fovea.y});
      if (!finite(w)) continue;
      u0 = std::fmin(u0, w.real());
      u1 = std::fmax(u1, w.real());
      v0 = std::fmin(v0, w.imag());
      v1 = std::fmax(v1, w.imag());
    }
  if (!(u1 > u0 && v1 > v0)) throw InvalidArgument("fit_window: the map sends the image to an empty window");
  return {u0, u1, v0, v1};
}

cv::Mat RetinotopicRemap::to_cortical(const cv::Mat& image, int interpolation) const {
  if (image.size() != image_size_)
    throw InvalidArgument("RetinotopicRemap::to_cortical: image size differs from the tables'", {},
                          std::to_string(image.cols) + "x" + std::to_string(image.rows));
  cv::Mat out;
  cv::remap(image, out, cx_, cy_, interpolation, cv::BORDER_CONSTANT, cv::Scalar::all(border_value));
  return out;
}

cv::Mat RetinotopicRemap::from_cortical(const cv::Mat& cortical, int interpolation) const {
  if (cortical.size() != cortical_size_)
    throw InvalidArgument("RetinotopicRemap::from_cortical: cortical image size differs from the tables'", {},
                          std::to_string(cortical.cols) + "x" + std::to_string(cortical.rows));
  cv::Mat out;
  cv::remap(cortical, out, ix_, iy_, interpolation, cv::BORDER_CONSTANT, cv::Scalar::all(border_value));
  return out;
}

cv::Mat RetinotopicRemap::cortical_valid_mask(double margin) const {
  cv::Mat m(cortical_size_, CV_8U, cv::Scalar(0));
  for (int r = 0; r < cortical_size_.height; ++r) {
    const auto* px = cx_.ptr<float>(r);
    const auto* py = cy_.ptr<float>(r);
    auto* pm = m.ptr<unsigned char>(r);
    for (int c = 0; c < cortical_size_.width; ++c)
      if (px[c] >= margin && py[c] >= margin && px[c] <= image_size_.width - 1 - margin &&
          py[c] <= image_size_.height - 1 - margin)
        pm[c] = 255;
  }
  return m;
}

}  // namespace horopter::binocular
