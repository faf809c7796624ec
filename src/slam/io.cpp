#include <horopter/slam/io.hpp>

#include <horopter/detail/atomic_file.hpp>

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace horopter::slam {

namespace {

template <class T>
void put(std::ostream& os, const T& v) {
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T get(std::istream& is, const std::string& path) {
  T v{};
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!is) throw IoError("map file is truncated", path);
  return v;
}
constexpr char kMagic[] = "HOROPTER-SLAM-MAP";
// Version 2 adds each patch's camera pose (Patch::world_T_camera); version 1
// files still load (no pose).
constexpr std::uint32_t kVersion = 2;

Vec4 quat_of(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return to_wxyz(q);
}

}  // namespace

Mat3 ellipsoid_axes(const Mat3& cov) {
  const Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (cov + cov.transpose()));
  Mat3 a;
  for (int i = 0; i < 3; ++i) a.col(i) = std::sqrt(std::max(0.0, es.eigenvalues()[i])) * es.eigenvectors().col(i);
  return a;
}

FrameRecord make_record(const StereoEkf& ekf, double time, const UpdateReport& report) {
  FrameRecord r;
  r.frame = ekf.frame();
  r.time = time;
  r.world_T_head = ekf.world_T_head();
  r.pose_covariance = ekf.pose_covariance();
  r.report = report;
  r.timings = ekf.timings();
  r.motor_error = ekf.motor_constraint_error();
  return r;
}

void write_tum(const std::string& path, const std::vector<TimedPose>& poses) {
  for (const TimedPose& p : poses)
    if (!std::isfinite(p.time) || !p.world_T_head.t.allFinite() || !p.world_T_head.R.allFinite())
      throw InvalidArgument("write_tum: non-finite pose", path);
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "# timestamp tx ty tz qx qy qz qw (world_T_head)\n" << std::setprecision(9);
    for (const TimedPose& p : poses) {
      const Vec4 q = quat_of(p.world_T_head.R);
      os << std::fixed << p.time << ' ' << std::defaultfloat << p.world_T_head.t.x() << ' ' << p.world_T_head.t.y()
         << ' ' << p.world_T_head.t.z() << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << ' ' << q[0] << '\n';
    }
  });
}

void write_frame_log(const std::string& path, const std::vector<FrameRecord>& records) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "frame,time,tx,ty,tz,cov_trace_t,axis1_m,axis2_m,axis3_m,sigma_rot_max_rad,accepted,rejected,too_few,"
          "predict_us,linearise_us,gate_us,update_us,correct_us,manage_us,motor_error\n";
    os << std::setprecision(9);
    for (const FrameRecord& r : records) {
      const Mat3 Pt = r.pose_covariance.bottomRightCorner<3, 3>();
      const Mat3 ax = ellipsoid_axes(Pt);
      const Mat3 ar = ellipsoid_axes(r.pose_covariance.topLeftCorner<3, 3>());
      os << r.frame << ',' << r.time << ',' << r.world_T_head.t.x() << ',' << r.world_T_head.t.y() << ','
         << r.world_T_head.t.z() << ',' << Pt.trace() << ',' << ax.col(0).norm() << ',' << ax.col(1).norm() << ','
         << ax.col(2).norm() << ',' << ar.col(2).norm() << ',' << r.report.accepted << ',' << r.report.rejected << ','
         << (r.report.too_few_features ? 1 : 0) << ',' << r.timings.predict_us << ',' << r.timings.linearise_us << ','
         << r.timings.gate_us << ',' << r.timings.update_us << ',' << r.timings.correct_us << ','
         << r.timings.manage_us << ',' << r.motor_error << '\n';
    }
  });
}

void write_map_ply(const std::string& path, const StereoEkf& ekf) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "ply\nformat ascii 1.0\ncomment horopter slam map (world frame)\nelement vertex " << ekf.feature_count()
       << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
          "property uchar blue\nend_header\n";
    for (const Feature& f : ekf.features()) {
      const Vec3 X = feature_position(f.type, f.y);
      const bool xyz = f.type == FeatureType::Xyz;
      os << X.x() << ' ' << X.y() << ' ' << X.z() << ' ' << (xyz ? "255 255 255" : "255 140 0") << '\n';
    }
  });
}

void save_map(const std::string& path, const StereoEkf& ekf) {
  const FilterSnapshot s = ekf.snapshot();
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os.write(kMagic, sizeof(kMagic));
    put(os, kVersion);
    put(os, static_cast<std::int32_t>(s.variant));
    put(os, static_cast<std::int64_t>(s.frame));
    put(os, static_cast<std::int32_t>(s.next_id));
    put(os, static_cast<std::int32_t>(s.head.size()));
    for (int i = 0; i < s.head.size(); ++i) put(os, s.head[i]);
    put(os, static_cast<std::int32_t>(s.features.size()));
    for (const Feature& f : s.features) {
      put(os, static_cast<std::int32_t>(f.id));
      put(os, static_cast<std::int32_t>(f.type));
      put(os, static_cast<std::int32_t>(f.offset));
      for (int i = 0; i < 6; ++i) put(os, f.y[i]);
      put(os, static_cast<std::int32_t>(f.failures));
      put(os, static_cast<std::int32_t>(f.times_matched));
      put(os, static_cast<std::int64_t>(f.last_matched));
      put(os, static_cast<std::int32_t>(f.patch.size));
      os.write(reinterpret_cast<const char*>(f.patch.pixels.data()), static_cast<std::streamsize>(f.patch.pixels.size()));
      put(os, f.patch.centre.x());
      put(os, f.patch.centre.y());
      put(os, static_cast<std::int32_t>(f.patch.world_T_camera.has_value()));
      if (f.patch.world_T_camera) {
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) put(os, f.patch.world_T_camera->R(i, j));
        for (int i = 0; i < 3; ++i) put(os, f.patch.world_T_camera->t[i]);
      }
    }
    const auto n = static_cast<std::int32_t>(s.covariance.rows());
    put(os, n);
    os.write(reinterpret_cast<const char*>(s.covariance.data()), static_cast<std::streamsize>(sizeof(double)) * n * n);
  }, true);
}

FilterSnapshot load_map(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw IoError("cannot open the map file", path);
  char magic[sizeof(kMagic)];
  is.read(magic, sizeof(magic));
  if (!is || std::string(magic, sizeof(magic) - 1) != std::string(kMagic)) throw IoError("not a horopter slam map file", path);
  const auto version = get<std::uint32_t>(is, path);
  if (version < 1 || version > kVersion) throw IoError("unsupported map file version", path, std::to_string(version));
  FilterSnapshot s;
  const auto var = get<std::int32_t>(is, path);
  if (var < 0 || var > 2) throw IoError("bad variant in the map file", path, std::to_string(var));
  s.variant = static_cast<Variant>(var);
  s.frame = get<std::int64_t>(is, path);
  s.next_id = get<std::int32_t>(is, path);
  const auto nh = get<std::int32_t>(is, path);
  if (nh != head_params(s.variant)) throw IoError("bad head size in the map file", path, std::to_string(nh));
  s.head.resize(nh);
  for (int i = 0; i < nh; ++i) s.head[i] = get<double>(is, path);
  const auto nf = get<std::int32_t>(is, path);
  if (nf < 0 || nf > 10000000) throw IoError("bad feature count in the map file", path, std::to_string(nf));
  for (int k = 0; k < nf; ++k) {
    Feature f;
    f.id = get<std::int32_t>(is, path);
    const auto t = get<std::int32_t>(is, path);
    if (t < 0 || t > 1) throw IoError("bad feature type in the map file", path, std::to_string(t));
    f.type = static_cast<FeatureType>(t);
    f.offset = get<std::int32_t>(is, path);
    for (int i = 0; i < 6; ++i) f.y[i] = get<double>(is, path);
    f.failures = get<std::int32_t>(is, path);
    f.times_matched = get<std::int32_t>(is, path);
    f.last_matched = get<std::int64_t>(is, path);
    f.patch.size = get<std::int32_t>(is, path);
    if (f.patch.size < 0 || f.patch.size > 4096) throw IoError("bad patch size in the map file", path);
    f.patch.pixels.resize(static_cast<std::size_t>(f.patch.size) * f.patch.size);
    is.read(reinterpret_cast<char*>(f.patch.pixels.data()), static_cast<std::streamsize>(f.patch.pixels.size()));
    if (!is) throw IoError("map file is truncated", path);
    if (version >= 2) {
      f.patch.centre.x() = get<double>(is, path);
      f.patch.centre.y() = get<double>(is, path);
      if (!f.patch.centre.allFinite() || f.patch.centre.minCoeff() < 0 || f.patch.centre.maxCoeff() > f.patch.size - 1)
        throw IoError("bad patch centre in the map file", path);
      const auto has_pose = get<std::int32_t>(is, path);
      if (has_pose != 0 && has_pose != 1) throw IoError("bad patch pose flag in the map file", path);
      if (has_pose == 1) {
        Pose c;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) c.R(i, j) = get<double>(is, path);
        for (int i = 0; i < 3; ++i) c.t[i] = get<double>(is, path);
        if (!c.R.allFinite() || !c.t.allFinite() || (c.R.transpose() * c.R - Mat3::Identity()).norm() > 1e-6)
          throw IoError("bad patch pose in the map file", path);
        f.patch.world_T_camera = c;
      }
    } else {
      f.patch.centre = Vec2::Constant(f.patch.size / 2);  // version 1: the centre pixel
    }
    s.features.push_back(std::move(f));
  }
  const auto n = get<std::int32_t>(is, path);
  if (n < 0 || n > 100000) throw IoError("bad covariance size in the map file", path, std::to_string(n));
  s.covariance.resize(n, n);
  is.read(reinterpret_cast<char*>(s.covariance.data()), static_cast<std::streamsize>(sizeof(double)) * n * n);
  if (!is) throw IoError("map file is truncated", path);
  return s;
}

void plot_trajectory_png(const std::string& path, const std::vector<FrameRecord>& records, const std::vector<Vec3>& truth,
                         const std::vector<Vec3>& map_points, int ellipse_every, int size_px) {
  if (records.empty()) throw InvalidArgument("plot_trajectory_png: no frames", path);
  // world x to the right, world z up in the image (top view; y is "down" in the head convention)
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  auto grow = [&](const Vec3& p) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  };
  for (const FrameRecord& r : records) grow(r.world_T_head.t);
  for (const Vec3& p : truth) grow(p);
  for (const Vec3& p : map_points) grow(p);
  const double span = std::max({xmax - xmin, zmax - zmin, 1e-3}) * 1.1;
  const double cx = 0.5 * (xmin + xmax), cz = 0.5 * (zmin + zmax);
  const double s = (size_px - 40) / span;
  auto px = [&](double x, double z) {
    return cv::Point2d(size_px / 2.0 + (x - cx) * s, size_px / 2.0 - (z - cz) * s);
  };
  cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const Vec3& p : map_points) cv::circle(img, px(p.x(), p.z()), 2, cv::Scalar(60, 160, 60), cv::FILLED, cv::LINE_AA);
  for (std::size_t i = 1; i < truth.size(); ++i)
    cv::line(img, px(truth[i - 1].x(), truth[i - 1].z()), px(truth[i].x(), truth[i].z()), cv::Scalar(150, 150, 150), 2,
             cv::LINE_AA);
  for (std::size_t i = 1; i < records.size(); ++i) {
    const Vec3& a = records[i - 1].world_T_head.t;
    const Vec3& b = records[i].world_T_head.t;
    cv::line(img, px(a.x(), a.z()), px(b.x(), b.z()), cv::Scalar(200, 60, 20), 2, cv::LINE_AA);
  }
  const int every = std::max(1, ellipse_every);
  for (std::size_t i = 0; i < records.size(); i += static_cast<std::size_t>(every)) {
    const Mat3& P = records[i].pose_covariance.bottomRightCorner<3, 3>();
    Eigen::Matrix2d C;
    C << P(0, 0), P(0, 2), P(2, 0), P(2, 2);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    const double a = 3 * std::sqrt(std::max(0.0, es.eigenvalues()[1])) * s;
    const double b = 3 * std::sqrt(std::max(0.0, es.eigenvalues()[0])) * s;
    const Eigen::Vector2d e = es.eigenvectors().col(1);
    const double ang = std::atan2(-e.y(), e.x()) * 180.0 / CV_PI;  // image y points down
    const Vec3& t = records[i].world_T_head.t;
    cv::ellipse(img, cv::RotatedRect(cv::Point2f(px(t.x(), t.z())), cv::Size2f(float(2 * a), float(2 * b)), float(ang)),
                cv::Scalar(30, 30, 220), 1, cv::LINE_AA);
  }
  std::ostringstream legend;
  legend << "top view (x right, z up), 3-sigma position ellipses every " << every << " frames; 1 m = " << std::fixed
         << std::setprecision(0) << s << " px";
  cv::putText(img, legend.str(), cv::Point(10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw IoError("PNG encoding failed", path);
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) { os.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size())); }, true);
}

}  // namespace horopter::slam
