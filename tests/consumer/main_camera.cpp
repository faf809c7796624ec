// The consumer project's camera program: uses the installed camera component
// (header-only model and rig, compiled OpenCV conversions).
#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>

#include "horopter/camera.hpp"

int main() {
  using namespace horopter::camera;
  // fx 500, fy 480, skew 2.5, (cx, cy) = (320, 240), k1 = 0.1; X = (0.1, 0.2, 1):
  // x_d = 0.1005, y_d = 0.201, u = 370.7525, v = 336.48.
  const PinholeCamerad skewed(640, 480, {500, 480, 320, 240, 2.5}, {0.1, 0, 0, 0, 0});
  const Eigen::Vector2d uv = skewed.project(Eigen::Vector3d(0.1, 0.2, 1));
  // A stereo pair from OpenCV's K, D, R, T (compiled part): right camera 0.12 m to the right.
  const cv::Mat K = cv::Mat(cv::Matx33d(500, 0, 319.5, 0, 500, 239.5, 0, 0, 1)), D = cv::Mat::zeros(1, 5, CV_64F);
  const Rigd rig = rig_from_opencv(K, D, K, D, cv::Mat(cv::Matx33d::eye()), cv::Mat(cv::Vec3d(-0.12, 0, 0)),
                                   cv::Size(640, 480));
  std::printf("consumer_camera: pixel (%.6f, %.6f) (expected (370.752500, 336.480000)), baseline %.6f (expected 0.12)\n",
              uv.x(), uv.y(), rig.baseline());
  const bool ok = std::fabs(uv.x() - 370.7525) < 1e-9 && std::fabs(uv.y() - 336.48) < 1e-9 &&
                  std::fabs(rig.baseline() - 0.12) < 1e-15;
  bool refused = false;
  try {
    cv::Mat Ks, Ds;
    to_opencv(skewed, Ks, Ds);  // skew has no OpenCV form
  } catch (const horopter::InvalidArgument&) {
    refused = true;
  }
  return ok && refused ? 0 : 1;
}
