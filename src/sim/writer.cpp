#include "horopter/sim/writer.hpp"

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/tum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>

#include "horopter/cga/eigen.hpp"
#include "horopter/error.hpp"

namespace horopter::sim {
namespace fs = std::filesystem;
namespace {

// TUM line (horopter/detail/tum.hpp: the quaternion kept on the hemisphere of
// the previous one of the same stream, so plots stay continuous).
std::string tum(double t, const Eigen::Isometry3d& T, Eigen::Quaterniond& prev) {
  return horopter::detail::tum_line(t, T.translation(), T.linear(), prev);
}

const auto& kJointNames = camera::kSequenceJointNames;
const char* const kObjectsHeader = camera::kObjectsCsvHeader;
const char* const kLightsHeader = camera::kLightsCsvHeader;
const char* const kCommandsHeader = camera::kCommandsCsvHeader;
const char* const kEventsHeader = camera::kEventsCsvHeader;

// The calibration of cameras l, r at zero joint angles. OpenCV's K has no
// skew: for a camera with skew γ, M1/M2 hold its fx, fy, cx, cy (K(0,1) = 0)
// and γ goes into the extra key M1_skew / M2_skew, which OpenCV's readers
// ignore; R, T, E are exact and F = A_r^-T E A_l^-1 (scaled to F(2,2) = 1)
// uses the true A with γ, so x_r^T F x_l = 0 holds for the rendered pixels.
void write_pair_calibration(const std::string& path, const SimulationSpec& spec, int l, int r) {
  const double gl = spec.cameras[static_cast<std::size_t>(l)].camera.skew(),
               gr = spec.cameras[static_cast<std::size_t>(r)].camera.skew();
  if (gl == 0 && gr == 0) {
    write_stereo_calibration(path, stereo_calibration(spec, l, r));
    return;
  }
  std::vector<EyeCamera> cams = spec.cameras;
  for (auto& c : cams) {
    camera::Intrinsics<double> k = c.camera.intrinsics();
    k.skew = 0;
    c.camera = PinholeCamera(c.camera.width(), c.camera.height(), k, c.camera.distortion());
  }
  camera::StereoCalibration cal = camera::stereo_calibration(
      head_rig(spec.head, cams, {}, static_cast<std::size_t>(spec.stereo_pair[0]), static_cast<std::size_t>(spec.stereo_pair[1])),
      static_cast<std::size_t>(l), static_cast<std::size_t>(r));
  cv::Mat Al, Ar;
  cv::eigen2cv(Eigen::Matrix3d(spec.cameras[static_cast<std::size_t>(l)].camera.K()), Al);
  cv::eigen2cv(Eigen::Matrix3d(spec.cameras[static_cast<std::size_t>(r)].camera.K()), Ar);
  cv::Mat F = Ar.inv().t() * cal.E * Al.inv();
  if (std::abs(F.at<double>(2, 2)) > 1e-12) F /= F.at<double>(2, 2);
  cal.F = F;
  const fs::path p(path);
  const std::string tmp = (p.parent_path() / ("." + p.filename().string() + ".skew.tmp.yml")).string();
  write_stereo_calibration(tmp, cal);
  {
    cv::FileStorage fsw(tmp, cv::FileStorage::APPEND);
    if (!fsw.isOpened()) throw IoError("SequenceWriter: cannot append the skew to the calibration", tmp);
    fsw << "M1_skew" << gl << "M2_skew" << gr;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw IoError("SequenceWriter: cannot rename the calibration file", path);
}

std::string frame_name(long i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06ld", i);
  return buf;
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& bytes) {
  horopter::detail::write_stream_atomically(
      path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }, true);
}

void write_image_atomic(const std::string& path, const cv::Mat& image) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(fs::path(path).extension().string(), image, buf))
    throw IoError("write_image_atomic: cannot encode the image", path);
  write_file_atomic(path, std::string(buf.begin(), buf.end()));
}

void write_pfm(const std::string& path, const cv::Mat& image) {
  if (image.type() != CV_32F) throw InvalidArgument("write_pfm: the image must be CV_32F", path);
  std::string s = "Pf\n" + std::to_string(image.cols) + " " + std::to_string(image.rows) + "\n-1.0\n";
  const std::size_t row = static_cast<std::size_t>(image.cols) * sizeof(float);
  const std::size_t head = s.size();
  s.resize(head + row * static_cast<std::size_t>(image.rows));
  for (int y = 0; y < image.rows; ++y)  // bottom row first; x86 is little-endian (scale -1.0)
    std::memcpy(&s[head + row * static_cast<std::size_t>(image.rows - 1 - y)], image.ptr<float>(y), row);
  write_file_atomic(path, s);
}

cv::Mat read_pfm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("read_pfm: cannot open the file", path);
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  in >> magic >> w >> h >> scale;
  in.get();
  if (magic != "Pf" || w <= 0 || h <= 0 || scale >= 0) throw IoError("read_pfm: not a little-endian one-channel PFM file", path);
  // The size's budget, before the image is allocated: the project's 2^26
  // pixels an image, and no more pixels than the file holds.
  const std::uint64_t pixels = static_cast<std::uint64_t>(w) * static_cast<std::uint64_t>(h);
  if (pixels > (std::uint64_t{1} << 26))
    throw IoError("read_pfm: the image is larger than the budget of 2^26 pixels (8192 x 8192)", path,
                  std::to_string(w) + "x" + std::to_string(h));
  std::error_code ec;
  const auto total = std::filesystem::file_size(path, ec);
  const auto at = in.tellg();
  if (ec || at < 0 || static_cast<std::uint64_t>(at) + pixels * sizeof(float) > total)
    throw IoError("read_pfm: the file is truncated", path, std::to_string(w) + "x" + std::to_string(h));
  cv::Mat m(h, w, CV_32F);
  for (int y = h - 1; y >= 0; --y)
    if (!in.read(reinterpret_cast<char*>(m.ptr<float>(y)), static_cast<std::streamsize>(w * sizeof(float))))
      throw IoError("read_pfm: the file is truncated", path);
  return m;
}

SequenceWriter::SequenceWriter(std::string dir, const SimulationSpec& spec, WriterOptions options)
    : dir_(std::move(dir)), spec_(spec), opt_(options), extr_(spec.cameras.size()),
      q_prev_(spec.cameras.size() + 1, Eigen::Quaterniond::Identity()) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError("SequenceWriter: cannot create the output folder", dir_);
  for (const auto& c : spec_.cameras) {
    fs::create_directories(fs::path(dir_) / c.name, ec);
    if (!ec && opt_.depth != DepthFormat::None) fs::create_directories(fs::path(dir_) / ("depth_" + c.name), ec);
    if (ec) throw IoError("SequenceWriter: cannot create the output folder", (fs::path(dir_) / c.name).string());
  }
  const auto [pl, pr] = spec_.stereo_pair;
  write_pair_calibration((fs::path(dir_) / "calib.yml").string(), spec_, pl, pr);
  std::vector<int> lefts, rights;
  for (int i = 0; i < static_cast<int>(spec_.cameras.size()); ++i)
    (spec_.cameras[static_cast<std::size_t>(i)].eye == Eye::Left ? lefts : rights).push_back(i);
  for (std::size_t k = 0; k < std::min(lefts.size(), rights.size()); ++k) {
    if (lefts[k] == pl && rights[k] == pr) continue;
    const std::string name = "calib_" + spec_.cameras[static_cast<std::size_t>(lefts[k])].name + "_" +
                             spec_.cameras[static_cast<std::size_t>(rights[k])].name + ".yml";
    write_pair_calibration((fs::path(dir_) / name).string(), spec_, lefts[k], rights[k]);
  }
  joints_ = "frame,t,pan,tilt,vergence_left,vergence_right\n";
  landmarks_ = "frame,t,camera,name,x_min,y_min,x_max,y_max,visible_fraction\n";
  objects_ = std::string(kObjectsHeader) + "\n";
  lights_ = std::string(kLightsHeader) + "\n";
  commands_ = std::string(kCommandsHeader) + "\n";
  events_ = std::string(kEventsHeader) + "\n";
  if (!spec_.scene.objects().empty())
    for (const auto& c : spec_.cameras) {
      fs::create_directories(fs::path(dir_) / ("ids_" + c.name), ec);
      if (ec) throw IoError("SequenceWriter: cannot create the output folder", (fs::path(dir_) / ("ids_" + c.name)).string());
    }
  gt_ = "# world_T_head (TUM: timestamp tx ty tz qx qy qz qw), world z up, head frame x right y down z forward\n";
  for (std::size_t i = 0; i < extr_.size(); ++i)
    extr_[i] = "# head_T_" + spec_.cameras[i].name + " (TUM: timestamp tx ty tz qx qy qz qw)\n";
}

void SequenceWriter::write(const Frame& f) {
  const std::string n = frame_name(f.truth.index);
  for (std::size_t c = 0; c < spec_.cameras.size() && c < f.views.size(); ++c) {
    const std::string& cam = spec_.cameras[c].name;
    write_image_atomic((fs::path(dir_) / cam / (n + ".png")).string(), f.views[c].image);
    if (opt_.depth == DepthFormat::Png16) {
      cv::Mat mm(f.views[c].depth.size(), CV_16U);
      for (int y = 0; y < mm.rows; ++y)
        for (int x = 0; x < mm.cols; ++x) {
          const double z = f.views[c].depth.at<float>(y, x) * 1000.0;
          mm.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(z > 0 && z < 65535 ? std::lround(z) : 0);
        }
      write_image_atomic((fs::path(dir_) / ("depth_" + cam) / (n + ".png")).string(), mm);
    } else if (opt_.depth == DepthFormat::Pfm) {
      write_pfm((fs::path(dir_) / ("depth_" + cam) / (n + ".pfm")).string(), f.views[c].depth);
    }
    if (!spec_.scene.objects().empty() && !f.views[c].ids.empty())
      write_image_atomic((fs::path(dir_) / ("ids_" + cam) / (n + ".png")).string(), f.views[c].ids);
    extr_[c] += tum(f.truth.t, f.truth.head_T_cam[c], q_prev_[c + 1]);
  }
  gt_ += tum(f.truth.t, f.truth.world_T_head, q_prev_[0]);
  char buf[512];
  // joints.csv holds what the encoders report: the open-loop joints, or a driven head's encoders.
  const JointAngles& enc = f.drive ? f.drive->encoders : f.truth.joints;
  std::snprintf(buf, sizeof buf, "%ld,%.6f,%.12f,%.12f,%.12f,%.12f\n", f.truth.index, f.truth.t, enc.pan, enc.tilt,
                enc.vergence_left, enc.vergence_right);
  joints_ += buf;
  for (const auto& o : f.object_views) {
    const Eigen::Isometry3d T = cga::to_isometry(f.objects.at(static_cast<std::size_t>(o.object)).world_T_object);
    Eigen::Quaterniond q(T.linear());
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%s,%d,%s,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f,%.1f,%.1f,%.1f,%.1f,%d,%d,%.6f\n",
                  f.truth.index, f.truth.t, spec_.cameras[static_cast<std::size_t>(o.camera)].name.c_str(), o.object,
                  o.name.c_str(), T.translation().x(), T.translation().y(), T.translation().z(), q.x(), q.y(), q.z(),
                  q.w(), o.x_min, o.y_min, o.x_max, o.y_max, o.visible_pixels, o.silhouette_pixels, o.visible_fraction);
    objects_ += buf;
  }
  for (std::size_t l = 0; l < f.lights.size(); ++l) {
    const LightState& L = f.lights[l];
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%zu,%s,%.9f,%.9f,%.9f,%.9f\n", f.truth.index, f.truth.t, l,
                  L.kind == Light::Kind::Point ? "point" : "directional", L.vector.x(), L.vector.y(), L.vector.z(),
                  L.intensity);
    lights_ += buf;
  }
  if (f.drive) {
    const auto q = joint_array(f.drive->joints), v = joint_array(f.drive->velocity), e = joint_array(f.drive->encoders);
    for (std::size_t j = 0; j < kJoints; ++j) {
      std::snprintf(buf, sizeof buf, "%ld,%.6f,%s,%s,%.12f,%.12f,%.12f,%.12f,%.12f\n", f.truth.index, f.truth.t,
                    kJointNames[j], f.drive->command.mode[j] == CommandMode::Velocity ? "velocity" : "position",
                    f.drive->command.value[j], f.drive->applied.value[j], q[j], v[j], e[j]);
      commands_ += buf;
    }
    driven_ = true;
  }
  if (f.truth.black || f.truth.jumped) {
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%d,%d\n", f.truth.index, f.truth.t, f.truth.black ? 1 : 0,
                  f.truth.jumped ? 1 : 0);
    events_ += buf;
  }
  for (const auto& b : f.landmarks) {
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%s,%s,%.3f,%.3f,%.3f,%.3f,%.4f\n", f.truth.index, f.truth.t,
                  spec_.cameras[static_cast<std::size_t>(b.camera)].name.c_str(), b.name.c_str(), b.x_min, b.y_min,
                  b.x_max, b.y_max, b.visible_fraction);
    landmarks_ += buf;
  }
  ++frames_;
}

std::vector<std::string> SequenceWriter::entries(const std::vector<std::string>& camera_names) {
  std::vector<std::string> out;
  for (const std::string& n : camera_names)
    for (const std::string& e : {n, "depth_" + n, "ids_" + n, "head_T_" + n + ".txt"}) out.push_back(e);
  out.emplace_back("calib.yml");
  for (const std::string& l : camera_names)
    for (const std::string& r : camera_names)
      if (l != r) out.push_back("calib_" + l + "_" + r + ".yml");
  for (const char* f : {"groundtruth.txt", "joints.csv", "landmarks.csv", "lights.csv", "objects.csv", "commands.csv",
                        "events.csv"})
    out.emplace_back(f);
  out.emplace_back("info.json");
  return out;
}

void SequenceWriter::finish() {
  const fs::path d(dir_);
  write_file_atomic((d / "groundtruth.txt").string(), gt_);
  write_file_atomic((d / "joints.csv").string(), joints_);
  write_file_atomic((d / "landmarks.csv").string(), landmarks_);
  write_file_atomic((d / "lights.csv").string(), lights_);
  if (!spec_.scene.objects().empty()) write_file_atomic((d / "objects.csv").string(), objects_);
  if (driven_) write_file_atomic((d / "commands.csv").string(), commands_);
  if (!spec_.kidnaps.empty()) write_file_atomic((d / "events.csv").string(), events_);
  for (std::size_t c = 0; c < extr_.size(); ++c)
    write_file_atomic((d / ("head_T_" + spec_.cameras[c].name + ".txt")).string(), extr_[c]);
  nlohmann::json info;
  info["source"] = spec_.source;
  info["seed"] = spec_.seed;
  info["frames_written"] = frames_;
  info["fps"] = spec_.fps;
  info["depth"] = opt_.depth == DepthFormat::Png16 ? "png16_millimetres" : opt_.depth == DepthFormat::Pfm ? "pfm_float32_metres" : "none";
  info["stereo_pair"] = {spec_.cameras[static_cast<std::size_t>(spec_.stereo_pair[0])].name,
                         spec_.cameras[static_cast<std::size_t>(spec_.stereo_pair[1])].name};
  for (const auto& c : spec_.cameras) info["cameras"].push_back(c.name);
  info["warnings"] = spec_.warnings;
  write_file_atomic((d / "info.json").string(), info.dump(2) + "\n");
}

}  // namespace horopter::sim
