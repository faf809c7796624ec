#include "horopter/binocular/disparity.hpp"

#include <cmath>
#include <limits>

#include "horopter/error.hpp"

namespace horopter::binocular {

cv::Matx44d RectifiedCamera::Q() const {
  return {1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, focal, 0, 0, 1.0 / baseline, doffs / baseline};
}

RectifiedCamera RectifiedCamera::from_Q(const cv::Matx44d& Q) {
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(Q.val[i])) throw InvalidArgument("RectifiedCamera::from_Q: Q is not finite");
  if (!(Q(2, 3) > 0 && Q(3, 2) > 0 && Q(0, 0) == 1 && Q(1, 1) == 1))
    throw InvalidArgument("RectifiedCamera::from_Q: Q is not a stereoRectify reprojection matrix");
  RectifiedCamera c;
  c.focal = Q(2, 3);
  c.cx = -Q(0, 3);
  c.cy = -Q(1, 3);
  c.baseline = 1.0 / std::fabs(Q(3, 2));
  c.doffs = Q(3, 3) * c.baseline;
  return c;
}

StereoRig RectifiedCamera::rig() const {
  if (!(baseline > 0 && std::isfinite(baseline))) throw InvalidArgument("RectifiedCamera: baseline must be > 0");
  return StereoRig::from_poses(Motord(), Motord(cga::Rotor<double>(), Vec3d{baseline, 0, 0}));
}

camera::PinholeCamerad RectifiedCamera::left_camera(cv::Size size) const {
  return camera::PinholeCamerad(size.width, size.height, {focal, focal, cx, cy});
}

double disparity_at(const cv::Mat& d, int r, int c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double v = nan;
  switch (d.type()) {
    case CV_32F: v = d.at<float>(r, c); break;
    case CV_64F: v = d.at<double>(r, c); break;
    case CV_16S: v = d.at<short>(r, c) / 16.0; break;
    case CV_8U: v = d.at<unsigned char>(r, c); break;
    case CV_16U: v = d.at<unsigned short>(r, c); break;
    default: throw InvalidArgument("disparity_at: the disparity map must be CV_32F, CV_64F, CV_16S, CV_8U or CV_16U");
  }
  return std::isfinite(v) ? v : nan;
}

namespace {
void check_map(const cv::Mat& d, const char* function) {
  if (d.empty()) throw InvalidArgument(std::string(function) + ": the disparity map is empty");
  const int t = d.type();
  if (t != CV_32F && t != CV_64F && t != CV_16S && t != CV_8U && t != CV_16U)
    throw InvalidArgument(std::string(function) +
                          ": the disparity map must be single-channel CV_32F, CV_64F, CV_16S, CV_8U or CV_16U");
}
bool reproject(const cv::Matx44d& Q, double u, double v, double d, Vec3d& p) {
  const cv::Vec4d h = Q * cv::Vec4d(u, v, d, 1.0);
  if (!(std::fabs(h[3]) > 0)) return false;
  p = {h[0] / h[3], h[1] / h[3], h[2] / h[3]};
  return cga::is_finite(p);
}
}  // namespace

DisparityPoints points_from_disparity(const cv::Mat& disparity, const cv::Matx44d& Q, double min_disparity) {
  check_map(disparity, "points_from_disparity");
  DisparityPoints out;
  for (int r = 0; r < disparity.rows; ++r)
    for (int c = 0; c < disparity.cols; ++c) {
      const double d = disparity_at(disparity, r, c);
      Vec3d p;
      if (!(d > min_disparity) || !reproject(Q, c, r, d, p)) {
        ++out.invalid;
        continue;
      }
      out.points.push_back(p);
      out.pixels.emplace_back(c, r);
    }
  return out;
}

cv::Mat binocular_from_disparity(const cv::Mat& disparity, const RectifiedCamera& camera, std::size_t* valid,
                                 double min_disparity) {
  check_map(disparity, "binocular_from_disparity");
  const BinocularFrame frame(camera.rig());
  const cv::Matx44d Q = camera.Q();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cv::Mat out(disparity.size(), CV_64FC3, cv::Scalar(nan, nan, nan));
  std::size_t n = 0;
  for (int r = 0; r < disparity.rows; ++r)
    for (int c = 0; c < disparity.cols; ++c) {
      const double d = disparity_at(disparity, r, c);
      Vec3d p;
      if (!(d > min_disparity) || !reproject(Q, c, r, d, p)) continue;
      const Vec3d h = frame.rig().head_from_base(p);
      if (classify_head_point(h, frame.half_baseline()) != PointStatus::ok) continue;
      const Binoculard b = binocular_from_head(h, frame.half_baseline());
      out.at<cv::Vec3d>(r, c) = {b.sigma, b.tau, b.kappa};
      ++n;
    }
  if (valid) *valid = n;
  return out;
}

std::size_t accumulate_disparity(LogPolarGrid& grid, const cv::Mat& disparity, const RectifiedCamera& camera,
                                 double min_disparity) {
  const cv::Mat b = binocular_from_disparity(disparity, camera, nullptr, min_disparity);
  std::size_t n = 0;
  for (int r = 0; r < b.rows; ++r)
    for (int c = 0; c < b.cols; ++c) {
      const cv::Vec3d v = b.at<cv::Vec3d>(r, c);
      if (!std::isfinite(v[0])) continue;
      n += grid.add(Binoculard{v[0], v[1], v[2]}) ? 1 : 0;
    }
  return n;
}

cv::Mat disparity_from_grid(const LogPolarGrid& grid, const RectifiedCamera& camera, cv::Size size) {
  if (size.width <= 0 || size.height <= 0) throw InvalidArgument("disparity_from_grid: empty size");
  const BinocularFrame frame(camera.rig());
  const camera::PinholeCamerad left = camera.left_camera(size);
  cv::Mat out(size, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  for (const Vec3d& p : grid.occupied_centres(frame)) {
    if (!(p.z > 0)) continue;
    const Eigen::Vector2d uv = left.project(cga::to_eigen(p));
    const int c = static_cast<int>(std::lround(uv.x())), r = static_cast<int>(std::lround(uv.y()));
    if (c < 0 || r < 0 || c >= size.width || r >= size.height) continue;
    const float d = static_cast<float>(camera.focal * camera.baseline / p.z - camera.doffs);
    float& o = out.at<float>(r, c);
    if (!(o >= d)) o = d;  // NaN or farther -> replace (larger disparity = nearer)
  }
  return out;
}

}  // namespace horopter::binocular
