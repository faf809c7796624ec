#include "horopter/slam/io.hpp"

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/tum.hpp"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <system_error>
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
  if (!is) throw IoError("load_map: the map file is truncated", path);
  return v;
}
constexpr char kMagic[] = "HOROPTER-SLAM-MAP";
// Version 2 adds each patch's camera pose (Patch::world_T_camera) as R
// (row-major) and t; version 3 stores that pose as the motor's 8 coefficients
// (cga::Motor order), so that it loads bit for bit, and the motor variant's
// head in the core's coefficients (e_inf slots = -R'; versions 1 and 2 held
// +R' there, and their motor heads and covariances are converted on loading).
// Version 4 adds the landmark rows after the features (count, next id, then
// per landmark: id, label length and bytes, offset, centre, normal frame
// column-major, times matched, last matched; see docs/slam.md).
// Versions 1 (no pose), 2 and 3 still load (no landmarks).
constexpr std::uint32_t kVersion = 4;
constexpr std::int32_t kMaxLabel = 1024;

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

void RunLog::add(const StereoSlam& slam, double time, const FrontEndReport& rep) {
  const StereoEkf& ekf = slam.filter();
  frames.push_back(make_record(ekf, time, rep.update));
  trajectory.push_back({time, ekf.world_T_head()});
  FrontEndRecord r;
  r.frame = ekf.frame();
  r.time = time;
  r.searched = rep.searched;
  r.not_searched = rep.not_searched;
  r.found = rep.found;
  r.deferred = rep.deferred;
  r.accepted = rep.update.accepted;
  r.rejected = rep.update.rejected;
  r.initialised = rep.initialised;
  r.evicted = rep.evicted;
  r.deleted = rep.update.deleted;
  r.features = ekf.feature_count();
  r.predict_us = rep.predict_us;
  r.search_us = rep.search_us;
  r.update_us = rep.update_us;
  r.init_us = rep.init_us;
  r.total_us = rep.total_us;
  front_end.push_back(r);
}

void write_tum(const std::string& path, const std::vector<TimedPose>& poses) {
  for (const TimedPose& p : poses)
    if (!std::isfinite(p.time) || !is_finite(p.world_T_head))
      throw InvalidArgument("write_tum: non-finite pose", path);
  std::string text = "# timestamp tx ty tz qx qy qz qw (world_T_head)\n";
  Eigen::Quaterniond prev = Eigen::Quaterniond::Identity();
  for (const TimedPose& p : poses)
    text += horopter::detail::tum_line(p.time, translation_of(p.world_T_head), rotation_of(p.world_T_head), prev);
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) { os << text; });
}

std::vector<TimedPose> read_tum(const std::filesystem::path& path) {
  std::vector<TimedPose> out;
  for (const horopter::detail::TumRow& r : horopter::detail::read_tum(path, "read_tum")) {
    TimedPose p;
    p.time = r.time;
    p.world_T_head = cga::motor(r.q, r.t);
    out.push_back(p);
  }
  return out;
}

void write_frame_log(const std::string& path, const std::vector<FrameRecord>& records) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "frame,time,tx,ty,tz,cov_trace_t,axis1_m,axis2_m,axis3_m,sigma_rot_max_rad,accepted,rejected,too_few,"
          "motor_error\n";
    os << std::setprecision(9);
    for (const FrameRecord& r : records) {
      const Mat3 Pt = r.pose_covariance.bottomRightCorner<3, 3>();
      const Mat3 ax = ellipsoid_axes(Pt);
      const Mat3 ar = ellipsoid_axes(r.pose_covariance.topLeftCorner<3, 3>());
      const Vec3 t = translation_of(r.world_T_head);
      os << r.frame << ',' << r.time << ',' << t.x() << ',' << t.y() << ',' << t.z() << ',' << Pt.trace() << ',' << ax.col(0).norm() << ',' << ax.col(1).norm() << ','
         << ax.col(2).norm() << ',' << ar.col(2).norm() << ',' << r.report.accepted << ',' << r.report.rejected << ','
         << (r.report.too_few_features ? 1 : 0) << ',' << r.motor_error << '\n';
    }
  });
}

void write_front_end_log(const std::string& path, const std::vector<FrontEndRecord>& records) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "frame,time,searched,not_searched,found,deferred,accepted,rejected,initialised,evicted,deleted,features\n";
    os << std::setprecision(9);
    for (const FrontEndRecord& r : records)
      os << r.frame << ',' << r.time << ',' << r.searched << ',' << r.not_searched << ',' << r.found << ',' << r.deferred
         << ',' << r.accepted << ',' << r.rejected << ',' << r.initialised << ',' << r.evicted << ',' << r.deleted << ','
         << r.features << '\n';
  });
}

void write_timings(const std::string& path, const std::vector<FrameRecord>& frames,
                   const std::vector<FrontEndRecord>& front_end) {
  if (frames.size() != front_end.size())
    throw InvalidArgument("write_timings: the frame and front-end records differ in number", path,
                          std::to_string(frames.size()) + " vs " + std::to_string(front_end.size()));
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "frame,filter_predict_us,filter_linearise_us,filter_gate_us,filter_update_us,filter_correct_us,"
          "filter_manage_us,predict_us,search_us,update_us,init_us,total_us\n";
    os << std::setprecision(6);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const StageTimings& t = frames[i].timings;
      const FrontEndRecord& f = front_end[i];
      os << frames[i].frame << ',' << t.predict_us << ',' << t.linearise_us << ',' << t.gate_us << ',' << t.update_us
         << ',' << t.correct_us << ',' << t.manage_us << ',' << f.predict_us << ',' << f.search_us << ','
         << f.update_us << ',' << f.init_us << ',' << f.total_us << '\n';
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

void write_landmarks_csv(const std::string& path, const StereoEkf& ekf) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) {
    os << "id,label,cx,cy,cz,nx,ny,nz,sigma_cx,sigma_cy,sigma_cz,times_matched,last_matched\n";
    os.precision(9);
    for (const MapLandmark& l : ekf.landmarks()) {
      const Eigen::Matrix<double, 5, 5> P = ekf.landmark_covariance(l.id);
      const Vec3 n = l.normal();
      os << l.id << ',' << l.label << ',' << l.centre.x() << ',' << l.centre.y() << ',' << l.centre.z() << ',' << n.x()
         << ',' << n.y() << ',' << n.z() << ',' << std::sqrt(P(0, 0)) << ',' << std::sqrt(P(1, 1)) << ','
         << std::sqrt(P(2, 2)) << ',' << l.times_matched << ',' << l.last_matched << '\n';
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
      if (f.patch.world_T_camera)
        for (int i = 0; i < 8; ++i) put(os, (*f.patch.world_T_camera)[i]);
    }
    put(os, static_cast<std::int32_t>(s.landmarks.size()));
    put(os, static_cast<std::int32_t>(s.next_landmark_id));
    for (const MapLandmark& l : s.landmarks) {
      put(os, static_cast<std::int32_t>(l.id));
      put(os, static_cast<std::int32_t>(l.label.size()));
      os.write(l.label.data(), static_cast<std::streamsize>(l.label.size()));
      put(os, static_cast<std::int32_t>(l.offset));
      for (int i = 0; i < 3; ++i) put(os, l.centre[i]);
      for (int i = 0; i < 9; ++i) put(os, l.frame.data()[i]);
      put(os, static_cast<std::int32_t>(l.times_matched));
      put(os, static_cast<std::int64_t>(l.last_matched));
    }
    const auto n = static_cast<std::int32_t>(s.covariance.rows());
    put(os, n);
    os.write(reinterpret_cast<const char*>(s.covariance.data()), static_cast<std::streamsize>(sizeof(double)) * n * n);
  }, true);
}

FilterSnapshot load_map(const std::string& path) {
  std::ifstream is(path, std::ios::binary);
  if (!is) throw IoError("load_map: cannot open the map file", path);
  char magic[sizeof(kMagic)];
  is.read(magic, sizeof(magic));
  if (!is || std::string(magic, sizeof(magic) - 1) != std::string(kMagic)) throw IoError("load_map: not a horopter slam map file", path);
  const auto version = get<std::uint32_t>(is, path);
  if (version < 1 || version > kVersion) throw IoError("load_map: unsupported map file version", path, std::to_string(version));
  FilterSnapshot s;
  const auto var = get<std::int32_t>(is, path);
  if (var < 0 || var > 2) throw IoError("load_map: bad variant in the map file", path, std::to_string(var));
  s.variant = static_cast<Variant>(var);
  s.frame = get<std::int64_t>(is, path);
  s.next_id = get<std::int32_t>(is, path);
  const auto nh = get<std::int32_t>(is, path);
  if (nh != head_params(s.variant)) throw IoError("load_map: bad head size in the map file", path, std::to_string(nh));
  s.head.resize(nh);
  for (int i = 0; i < nh; ++i) s.head[i] = get<double>(is, path);
  const auto nf = get<std::int32_t>(is, path);
  if (nf < 0 || nf > 10000000) throw IoError("load_map: bad feature count in the map file", path, std::to_string(nf));
  for (int k = 0; k < nf; ++k) {
    Feature f;
    f.id = get<std::int32_t>(is, path);
    const auto t = get<std::int32_t>(is, path);
    if (t < 0 || t > 1) throw IoError("load_map: bad feature type in the map file", path, std::to_string(t));
    f.type = static_cast<FeatureType>(t);
    f.offset = get<std::int32_t>(is, path);
    for (int i = 0; i < 6; ++i) f.y[i] = get<double>(is, path);
    f.failures = get<std::int32_t>(is, path);
    f.times_matched = get<std::int32_t>(is, path);
    f.last_matched = get<std::int64_t>(is, path);
    f.patch.size = get<std::int32_t>(is, path);
    if (f.patch.size < 0 || f.patch.size > 4096) throw IoError("load_map: bad patch size in the map file", path);
    f.patch.pixels.resize(static_cast<std::size_t>(f.patch.size) * f.patch.size);
    is.read(reinterpret_cast<char*>(f.patch.pixels.data()), static_cast<std::streamsize>(f.patch.pixels.size()));
    if (!is) throw IoError("load_map: the map file is truncated", path);
    if (version >= 2) {
      f.patch.centre.x() = get<double>(is, path);
      f.patch.centre.y() = get<double>(is, path);
      // a feature without a patch (size 0) is saved with the default centre (0, 0)
      if (!f.patch.centre.allFinite() ||
          (f.patch.size > 0 && (f.patch.centre.minCoeff() < 0 || f.patch.centre.maxCoeff() > f.patch.size - 1)))
        throw IoError("load_map: bad patch centre in the map file", path);
      const auto has_pose = get<std::int32_t>(is, path);
      if (has_pose != 0 && has_pose != 1) throw IoError("load_map: bad patch pose flag in the map file", path);
      if (has_pose == 1 && version >= 3) {
        cga::Motord m;
        for (int i = 0; i < 8; ++i) m[i] = get<double>(is, path);
        if (!is_finite(m) || !(m.unit_error() <= camera::RigidTolerance<double>::unit))
          throw IoError("load_map: bad patch pose in the map file", path);
        f.patch.world_T_camera = m;
      } else if (has_pose == 1) {
        Mat3 R;
        Vec3 t;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) R(i, j) = get<double>(is, path);
        for (int i = 0; i < 3; ++i) t[i] = get<double>(is, path);
        try {
          f.patch.world_T_camera = camera::motor_from_rotation<double>(R, t);  // checks R is a rotation, finite
        } catch (const InvalidArgument&) {
          throw IoError("load_map: bad patch pose in the map file", path);
        }
      }
    } else {
      f.patch.centre = Vec2::Constant(f.patch.size / 2);  // version 1: the centre pixel
    }
    s.features.push_back(std::move(f));
  }
  if (version >= 4) {
    const auto nl = get<std::int32_t>(is, path);
    if (nl < 0 || nl > 100000) throw IoError("load_map: bad landmark count in the map file", path, std::to_string(nl));
    s.next_landmark_id = get<std::int32_t>(is, path);
    for (int k = 0; k < nl; ++k) {
      MapLandmark l;
      l.id = get<std::int32_t>(is, path);
      if (l.id < 0 || l.id >= s.next_landmark_id)
        throw IoError("load_map: bad landmark id in the map file", path, std::to_string(l.id));
      const auto len = get<std::int32_t>(is, path);
      if (len < 1 || len > kMaxLabel) throw IoError("load_map: bad landmark label length in the map file", path, std::to_string(len));
      l.label.resize(static_cast<std::size_t>(len));
      is.read(l.label.data(), len);
      if (!is) throw IoError("load_map: the map file is truncated", path);
      for (char c : l.label)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          throw IoError("load_map: a landmark label holds a control character", path, std::to_string(l.id));
      l.offset = get<std::int32_t>(is, path);
      for (int i = 0; i < 3; ++i) l.centre[i] = get<double>(is, path);
      for (int i = 0; i < 9; ++i) l.frame.data()[i] = get<double>(is, path);
      if (!l.centre.allFinite() || !is_landmark_frame(l.frame))
        throw IoError("load_map: a landmark is not finite or its normal frame is not a rotation", path, std::to_string(l.id));
      l.times_matched = get<std::int32_t>(is, path);
      l.last_matched = get<std::int64_t>(is, path);
      if (l.times_matched < 0) throw IoError("load_map: bad landmark counter in the map file", path, std::to_string(l.id));
      s.landmarks.push_back(std::move(l));
    }
  }
  // The covariance's size is what the state implies: the head's coordinates
  // and each feature's and landmark's, the blocks tiling it in offset order
  // (each list increasing), checked before the n x n matrix is allocated.
  std::vector<std::pair<long, long>> blocks;
  for (std::size_t k = 0; k < s.features.size(); ++k) {
    if (k > 0 && s.features[k].offset <= s.features[k - 1].offset)
      throw IoError("load_map: the features' covariance offsets do not increase", path, "feature " + std::to_string(k));
    blocks.emplace_back(s.features[k].offset, feature_dim(s.features[k].type));
  }
  for (std::size_t k = 0; k < s.landmarks.size(); ++k) {
    if (k > 0 && s.landmarks[k].offset <= s.landmarks[k - 1].offset)
      throw IoError("load_map: the landmarks' covariance offsets do not increase", path, "landmark " + std::to_string(k));
    blocks.emplace_back(s.landmarks[k].offset, kLandmarkDim);
  }
  std::sort(blocks.begin(), blocks.end());
  long dim = head_dim(s.variant);
  for (const auto& [off, d] : blocks) {
    if (off != dim)
      throw IoError("load_map: a feature's or landmark's covariance offset is not the sum of the sizes before it", path,
                    "offset " + std::to_string(off) + ", expected " + std::to_string(dim));
    dim += d;
  }
  const auto n = get<std::int32_t>(is, path);
  if (n != dim)
    throw IoError("load_map: the covariance size differs from the state's (head + features + landmarks)", path,
                  std::to_string(n) + " vs " + std::to_string(dim) + " for " + std::to_string(s.features.size()) +
                      " features");
  // The n x n doubles must be in the file before they are allocated: a
  // 1 MB file of small version-1 features implies n = 78000 (48 GB).
  {
    std::error_code ec;
    const auto total = std::filesystem::file_size(path, ec);
    const auto at = is.tellg();
    const long double need = static_cast<long double>(sizeof(double)) * n * n;
    if (ec || at < 0 || static_cast<long double>(at) + need > static_cast<long double>(total))
      throw IoError("load_map: the map file is truncated (shorter than its covariance)", path,
                    std::to_string(n) + "x" + std::to_string(n));
  }
  s.covariance.resize(n, n);
  is.read(reinterpret_cast<char*>(s.covariance.data()), static_cast<std::streamsize>(sizeof(double)) * n * n);
  if (!is) throw IoError("load_map: the map file is truncated", path);
  if (version < 3 && s.variant == Variant::Motor) {  // [R | R'] -> the core's [R | -R']
    for (int i = 4; i < 8; ++i) {
      s.head[i] = -s.head[i];
      s.covariance.row(i) *= -1.0;
      s.covariance.col(i) *= -1.0;
    }
  }
  return s;
}

void plot_trajectory_png(const std::string& path, const std::vector<FrameRecord>& records, const std::vector<Vec3>& truth,
                         const std::vector<Vec3>& map_points, const Vec3& world_up, int ellipse_every, int size_px) {
  if (records.empty()) throw InvalidArgument("plot_trajectory_png: no frames", path);
  if (!world_up.allFinite() || !(world_up.norm() > 0))
    throw InvalidArgument("plot_trajectory_png: world_up must be a finite non-zero vector", path);
  // Axes of the ground plane: `right` the world axis most orthogonal to up
  // (projected), `ahead` = up x right, so that the view is from above.
  const Vec3 up = world_up.normalized();
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(up[i]) < std::abs(up[axis])) axis = i;
  Vec3 right = Vec3::Unit(axis) - up[axis] * up;
  right.normalize();
  const Vec3 ahead = up.cross(right);
  const char* names[] = {"x", "y", "z"};
  auto axis_name = [&](const Vec3& a) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(a[i]) > std::abs(a[k])) k = i;
    return std::string(a[k] < 0 ? "-" : "") + names[k];
  };
  auto plane = [&](const Vec3& p) { return Eigen::Vector2d(right.dot(p), ahead.dot(p)); };
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  auto grow = [&](const Vec3& p3) {
    const Eigen::Vector2d p = plane(p3);
    umin = std::min(umin, p.x());
    umax = std::max(umax, p.x());
    vmin = std::min(vmin, p.y());
    vmax = std::max(vmax, p.y());
  };
  for (const FrameRecord& r : records) grow(translation_of(r.world_T_head));
  for (const Vec3& p : truth) grow(p);
  for (const Vec3& p : map_points) grow(p);
  const double span = std::max({umax - umin, vmax - vmin, 1e-3}) * 1.1;
  const double cu = 0.5 * (umin + umax), cv_ = 0.5 * (vmin + vmax);
  const double s = (size_px - 40) / span;
  auto px = [&](const Vec3& p3) {
    const Eigen::Vector2d p = plane(p3);
    return cv::Point2d(size_px / 2.0 + (p.x() - cu) * s, size_px / 2.0 - (p.y() - cv_) * s);
  };
  cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const Vec3& p : map_points) cv::circle(img, px(p), 2, cv::Scalar(60, 160, 60), cv::FILLED, cv::LINE_AA);
  for (std::size_t i = 1; i < truth.size(); ++i)
    cv::line(img, px(truth[i - 1]), px(truth[i]), cv::Scalar(150, 150, 150), 2, cv::LINE_AA);
  for (std::size_t i = 1; i < records.size(); ++i)
    cv::line(img, px(translation_of(records[i - 1].world_T_head)), px(translation_of(records[i].world_T_head)), cv::Scalar(200, 60, 20), 2,
             cv::LINE_AA);
  const int every = std::max(1, ellipse_every);
  Eigen::Matrix<double, 3, 2> E;
  E << right, ahead;
  for (std::size_t i = 0; i < records.size(); i += static_cast<std::size_t>(every)) {
    const Mat3& P = records[i].pose_covariance.bottomRightCorner<3, 3>();
    const Eigen::Matrix2d C = E.transpose() * P * E;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    const double a = 3 * std::sqrt(std::max(0.0, es.eigenvalues()[1])) * s;
    const double b = 3 * std::sqrt(std::max(0.0, es.eigenvalues()[0])) * s;
    const Eigen::Vector2d e = es.eigenvectors().col(1);
    const double ang = std::atan2(-e.y(), e.x()) * 180.0 / std::numbers::pi;  // image y points down
    cv::ellipse(img, cv::RotatedRect(cv::Point2f(px(translation_of(records[i].world_T_head))), cv::Size2f(float(2 * a), float(2 * b)), float(ang)),
                cv::Scalar(30, 30, 220), 1, cv::LINE_AA);
  }
  std::ostringstream legend;
  legend << "top view (" << axis_name(right) << " right, " << axis_name(ahead) << " up), 3-sigma position ellipses every "
         << every << " frames; 1 m = " << std::fixed << std::setprecision(0) << s << " px";
  cv::putText(img, legend.str(), cv::Point(10, 20), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<uchar> buf;
  if (!cv::imencode(".png", img, buf)) throw IoError("plot_trajectory_png: PNG encoding failed", path);
  horopter::detail::write_stream_atomically(path, [&](std::ostream& os) { os.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size())); }, true);
}

}  // namespace horopter::slam
