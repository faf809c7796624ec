#include "horopter/sim/writer.hpp"

#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/tum.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>

#include "horopter/error.hpp"

namespace horopter::sim {
namespace fs = std::filesystem;
namespace {

// TUM line (horopter/detail/tum.hpp: the quaternion kept on the hemisphere of
// the previous one of the same stream, so plots stay continuous).
std::string tum(double t, const Eigen::Isometry3d& T, Eigen::Quaterniond& prev) {
  return horopter::detail::tum_line(t, T.translation(), T.linear(), prev);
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
  write_stereo_calibration((fs::path(dir_) / "calib.yml").string(), stereo_calibration(spec_, pl, pr));
  std::vector<int> lefts, rights;
  for (int i = 0; i < static_cast<int>(spec_.cameras.size()); ++i)
    (spec_.cameras[static_cast<std::size_t>(i)].eye == Eye::Left ? lefts : rights).push_back(i);
  for (std::size_t k = 0; k < std::min(lefts.size(), rights.size()); ++k) {
    if (lefts[k] == pl && rights[k] == pr) continue;
    const std::string name = "calib_" + spec_.cameras[static_cast<std::size_t>(lefts[k])].name + "_" +
                             spec_.cameras[static_cast<std::size_t>(rights[k])].name + ".yml";
    write_stereo_calibration((fs::path(dir_) / name).string(), stereo_calibration(spec_, lefts[k], rights[k]));
  }
  joints_ = "frame,t,pan,tilt,vergence_left,vergence_right\n";
  landmarks_ = "frame,t,camera,name,x_min,y_min,x_max,y_max,visible_fraction\n";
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
    extr_[c] += tum(f.truth.t, f.truth.head_T_cam[c], q_prev_[c + 1]);
  }
  gt_ += tum(f.truth.t, f.truth.world_T_head, q_prev_[0]);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%ld,%.6f,%.12f,%.12f,%.12f,%.12f\n", f.truth.index, f.truth.t, f.truth.joints.pan,
                f.truth.joints.tilt, f.truth.joints.vergence_left, f.truth.joints.vergence_right);
  joints_ += buf;
  for (const auto& b : f.landmarks) {
    std::snprintf(buf, sizeof buf, "%ld,%.6f,%s,%s,%.3f,%.3f,%.3f,%.3f,%.4f\n", f.truth.index, f.truth.t,
                  spec_.cameras[static_cast<std::size_t>(b.camera)].name.c_str(), b.name.c_str(), b.x_min, b.y_min,
                  b.x_max, b.y_max, b.visible_fraction);
    landmarks_ += buf;
  }
  ++frames_;
}

void SequenceWriter::finish() {
  const fs::path d(dir_);
  write_file_atomic((d / "groundtruth.txt").string(), gt_);
  write_file_atomic((d / "joints.csv").string(), joints_);
  write_file_atomic((d / "landmarks.csv").string(), landmarks_);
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
