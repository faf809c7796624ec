#include "horopter/sim/camera.hpp"

#include <cmath>
#include <string>

#include "horopter/error.hpp"

namespace horopter::sim {

bool PinholeCamera::has_distortion() const noexcept {
  for (double d : dist)
    if (d != 0.0) return true;
  return false;
}

Eigen::Vector2d PinholeCamera::distort_normalised(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double k1 = dist[0], k2 = dist[1], p1 = dist[2], p2 = dist[3], k3 = dist[4];
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  return {xd, yd};
}

Eigen::Vector2d PinholeCamera::project(const Eigen::Vector3d& X) const {
  const Eigen::Vector2d d = distort_normalised({X.x() / X.z(), X.y() / X.z()});
  return {K(0, 0) * d.x() + K(0, 2), K(1, 1) * d.y() + K(1, 2)};
}

void PinholeCamera::validate() const {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw InvalidArgument("camera: image size must be in 1..16384", {},
                          std::to_string(width) + "x" + std::to_string(height));
  if (!K.allFinite() || !(K(0, 0) > 0) || !(K(1, 1) > 0) || K(0, 1) != 0 || K(1, 0) != 0 || K(2, 0) != 0 ||
      K(2, 1) != 0 || K(2, 2) != 1)
    throw InvalidArgument("camera: K must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0 (OpenCV's model has no skew)");
  for (double d : dist)
    if (!std::isfinite(d)) throw InvalidArgument("camera: distortion coefficient is not finite");
}

Eigen::Matrix4d gl_projection(const Eigen::Matrix3d& K, int width, int height, double n, double f) {
  // ndc_x = 2 (u + 1/2) / W - 1 with u = (fx x + s y) / z + cx, and the same for y.
  const double W = width, H = height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2 * K(0, 0) / W;
  P(0, 1) = 2 * K(0, 1) / W;
  P(0, 2) = 2 * (K(0, 2) + 0.5) / W - 1;
  P(1, 1) = 2 * K(1, 1) / H;
  P(1, 2) = 2 * (K(1, 2) + 0.5) / H - 1;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = 1;
  return P;
}

double linearise_depth(double d, double n, double f) noexcept {
  // ndc = 2d - 1 = A + B/z  =>  z = B / (ndc - A).
  return 2 * f * n / ((f + n) - (2 * d - 1) * (f - n));
}

}  // namespace horopter::sim
