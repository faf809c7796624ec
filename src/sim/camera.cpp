#include "horopter/sim/camera.hpp"

namespace horopter::sim {

PinholeCamera default_camera() { return PinholeCamera(640, 480, {500, 500, 319.5, 239.5}); }

Eigen::Matrix4d gl_projection(const PinholeCamera& c, double n, double f) {
  // ndc_x = 2 (u + 1/2) / W - 1 with u = (fx x + γ y) / z + cx, and the same for y.
  const double W = c.width(), H = c.height();
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2 * c.fx() / W;
  P(0, 1) = 2 * c.skew() / W;
  P(0, 2) = 2 * (c.cx() + 0.5) / W - 1;
  P(1, 1) = 2 * c.fy() / H;
  P(1, 2) = 2 * (c.cy() + 0.5) / H - 1;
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
