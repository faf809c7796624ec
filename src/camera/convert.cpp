#include "horopter/camera/convert.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include <opencv2/calib3d.hpp>

#include "horopter/error.hpp"

namespace horopter::camera {
namespace {

std::string shape_text(const cv::Mat& m) {
  return std::to_string(m.rows) + "x" + std::to_string(m.cols) + "x" + std::to_string(m.channels());
}

/// A floating, single-channel matrix as CV_64F; throws otherwise.
cv::Mat as_double(const cv::Mat& m, const std::string& where, const char* name) {
  if (m.empty()) throw InvalidArgument(where + ": " + name + " is empty");
  if (m.channels() != 1) throw InvalidArgument(where + ": " + name + " must have one channel", {}, shape_text(m));
  if (m.depth() != CV_32F && m.depth() != CV_64F)
    throw InvalidArgument(where + ": " + name + " must be CV_32F or CV_64F", {}, shape_text(m));
  cv::Mat d;
  m.convertTo(d, CV_64F);
  if (!cv::checkRange(d)) throw InvalidArgument(where + ": " + name + " is not finite");
  return d;
}

void check_skew(const PinholeCamerad& c, const std::string& where) {
  if (c.skew() != 0)
    throw InvalidArgument(where + ": a camera with skew has no OpenCV form (OpenCV's K has K(0,1) = 0)", {},
                          std::to_string(c.skew()));
}

Eigen::Matrix3d to_eigen(const cv::Matx33d& R) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R(i, j);
  return m;
}

}  // namespace

cv::Matx33d camera_matrix(const PinholeCamerad& c) {
  check_skew(c, "camera::camera_matrix");
  return {c.fx(), 0, c.cx(), 0, c.fy(), c.cy(), 0, 0, 1};
}

cv::Vec<double, 5> distortion_coefficients(const PinholeCamerad& c) {
  const auto& d = c.distortion();
  return {d.k1, d.k2, d.p1, d.p2, d.k3};
}

void to_opencv(const PinholeCamerad& c, cv::Mat& K, cv::Mat& D) {
  check_skew(c, "camera::to_opencv");
  K = cv::Mat(camera_matrix(c)).clone();
  D = cv::Mat(distortion_coefficients(c)).reshape(1, 1).clone();
}

PinholeCamerad camera_from_opencv(const cv::Matx33d& K, const cv::Vec<double, 5>& D, cv::Size size) {
  const std::string where = "camera::camera_from_opencv";
  if (!(K(1, 0) == 0 && K(2, 0) == 0 && K(2, 1) == 0 && K(2, 2) == 1)) {
    std::ostringstream s;
    s << cv::Mat(K);
    throw InvalidArgument(where + ": K must be [fx s cx; 0 fy cy; 0 0 1]", {}, s.str());
  }
  return PinholeCamerad(size.width, size.height, Intrinsics<double>{K(0, 0), K(1, 1), K(0, 2), K(1, 2), K(0, 1)},
                        Distortion<double>{D[0], D[1], D[2], D[3], D[4]});
}

PinholeCamerad camera_from_opencv(const cv::Mat& K_in, const cv::Mat& D_in, cv::Size size) {
  const std::string where = "camera::camera_from_opencv";
  const cv::Mat K = as_double(K_in, where, "K");
  if (K.rows != 3 || K.cols != 3) throw InvalidArgument(where + ": K must be 3x3", {}, shape_text(K));
  cv::Vec<double, 5> d(0, 0, 0, 0, 0);
  if (!D_in.empty()) {
    const cv::Mat D = as_double(D_in, where, "D");
    const auto n = D.total();
    if ((D.rows != 1 && D.cols != 1) || !(n == 4 || n == 5 || n == 8 || n == 12 || n == 14))
      throw InvalidArgument(where + ": D must be 1xN or Nx1 with N in {4, 5, 8, 12, 14}", {}, shape_text(D));
    const cv::Mat v = D.reshape(1, 1);
    for (int i = 0; i < static_cast<int>(n); ++i) {
      const double x = v.at<double>(0, i);
      if (i < 5) {
        d[i] = x;
      } else if (x != 0) {
        static constexpr std::array<const char*, 9> extra{"k4", "k5", "k6", "s1", "s2", "s3", "s4", "tau_x", "tau_y"};
        throw InvalidArgument(where + ": only k1 k2 p1 p2 k3 are supported; a further coefficient is non-zero", {},
                              std::string(extra[static_cast<std::size_t>(i - 5)]) + " = " + std::to_string(x));
      }
    }
  }
  cv::Matx33d k;
  K.copyTo(cv::Mat(3, 3, CV_64F, k.val));
  return camera_from_opencv(k, d, size);
}

cga::Motord motor_from_opencv(const cv::Matx33d& R, const cv::Vec3d& t) {
  return detail::checked_motor(to_eigen(R), Eigen::Vector3d(t[0], t[1], t[2]), "camera::motor_from_opencv");
}

cga::Motord motor_from_opencv(const cv::Mat& R_in, const cv::Mat& t_in) {
  const std::string where = "camera::motor_from_opencv";
  cv::Mat R = as_double(R_in, where, "R");
  const cv::Mat t = as_double(t_in, where, "t");
  if (R.total() == 3 && (R.rows == 1 || R.cols == 1)) {
    cv::Mat m;
    cv::Rodrigues(R.reshape(1, 3), m);
    R = m;
  }
  if (R.rows != 3 || R.cols != 3)
    throw InvalidArgument(where + ": R must be 3x3 or a Rodrigues 3-vector", {}, shape_text(R));
  if (t.total() != 3 || (t.rows != 1 && t.cols != 1))
    throw InvalidArgument(where + ": t must have 3 elements", {}, shape_text(t));
  cv::Matx33d r;
  R.copyTo(cv::Mat(3, 3, CV_64F, r.val));
  const cv::Mat tv = t.reshape(1, 3);
  return motor_from_opencv(r, cv::Vec3d(tv.at<double>(0), tv.at<double>(1), tv.at<double>(2)));
}

OpenCvPose to_opencv(const cga::Motord& m) {
  const auto R = m.rotation_matrix();
  const auto t = m.translation();
  OpenCvPose p;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.R(i, j) = R(i, j);
  p.t = cv::Vec3d(t.x, t.y, t.z);
  return p;
}

void to_opencv(const cga::Motord& m, cv::Mat& R, cv::Mat& t) {
  const OpenCvPose p = to_opencv(m);
  R = cv::Mat(p.R).clone();
  t = cv::Mat(p.t).clone();
}

HeadFramed head_frame_from_opencv(const cv::Mat& R, const cv::Mat& T) {
  return HeadFramed::from_right_T_left(motor_from_opencv(R, T));
}

Rigd rig_from_opencv(const cv::Mat& K1, const cv::Mat& D1, const cv::Mat& K2, const cv::Mat& D2, const cv::Mat& R,
                     const cv::Mat& T, cv::Size size1, cv::Size size2) {
  if (size2.width == 0 && size2.height == 0) size2 = size1;
  return Rigd::from_right_T_left(camera_from_opencv(K1, D1, size1), camera_from_opencv(K2, D2, size2),
                                 motor_from_opencv(R, T));
}

}  // namespace horopter::camera
