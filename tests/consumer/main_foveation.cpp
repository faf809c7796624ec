// The consumer project's foveation program: uses the installed foveation
// component (the Eqs. 7-8 geometry, header-only; the window warp, compiled).
#include <cmath>
#include <cstdio>

#include "horopter/foveation.hpp"

int main() {
  using namespace horopter::foveation;
  // R = I, the wide camera 5 cm below the narrow one: the narrow axis point at
  // Z = 1 m is 0.05 m above the wide axis, y_w = y0 - β 0.05 = 239.5 - 20 = 219.5.
  const auto xf = WideFromNarrow<double>::from_rt(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0.05, 0));
  const Eigen::Vector2d uv = ideal_wide_position(horopter::camera::Intrinsics<double>{400, 400, 319.5, 239.5, 0}, xf, 1.0);
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  const ObjectWindow w = warp_window(img, Ellipse{{320, 240}, 80, 60, 0.2});
  std::printf("consumer_foveation: wide target (%.6f, %.6f) (expected (319.500000, 219.500000)), window %dx%d\n", uv.x(),
              uv.y(), w.image.cols, w.image.rows);
  const bool ok = std::fabs(uv.x() - 319.5) < 1e-12 && std::fabs(uv.y() - 219.5) < 1e-12 && w.image.cols == 160 &&
                  w.image.rows == 120 && w.image.at<cv::Vec3b>(60, 80) == cv::Vec3b(10, 20, 30) &&
                  w.image.at<cv::Vec3b>(0, 0) == cv::Vec3b(0, 0, 0);
  return ok ? 0 : 1;
}
