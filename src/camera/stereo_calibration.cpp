#include "horopter/camera/stereo_calibration.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <system_error>

#include <opencv2/core/eigen.hpp>

#include "horopter/camera/convert.hpp"
#include "horopter/camera/epipolar.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/storage_text.hpp"
#include "horopter/error.hpp"

namespace horopter::camera {
namespace {

namespace fs = std::filesystem;

struct Shape {
  std::string_view key;
  int rows, cols;
};
// Distortion vectors are checked separately (1xN or Nx1).
constexpr Shape kShapes[] = {{"M1", 3, 3}, {"M2", 3, 3}, {"R", 3, 3},  {"T", 3, 1},  {"E", 3, 3}, {"F", 3, 3},
                             {"R1", 3, 3}, {"R2", 3, 3}, {"P1", 3, 4}, {"P2", 3, 4}, {"Q", 4, 4}};

std::string shape_text(const cv::Mat& m) { return std::to_string(m.rows) + "x" + std::to_string(m.cols); }
std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

bool distortion_ok(const cv::Mat& d) {
  if (d.rows != 1 && d.cols != 1) return false;
  const auto n = d.total();
  return n == 4 || n == 5 || n == 8 || n == 12 || n == 14;
}

/// Both or neither of the two integer keys; throws IoError otherwise.
std::optional<cv::Size> read_size(const cv::FileStorage& fsr, const char* wk, const char* hk, const fs::path& file) {
  const cv::FileNode w = fsr[wk], h = fsr[hk];
  if (w.empty() && h.empty()) return std::nullopt;
  if (w.empty() || h.empty())
    throw IoError("camera::read_stereo_calibration: only one of " + std::string(wk) + "/" + hk + " is given",
                  file.string());
  if (!w.isInt() || !h.isInt())
    throw IoError("camera::read_stereo_calibration: " + std::string(wk) + "/" + hk + " must be integers",
                  file.string());
  return cv::Size(static_cast<int>(w), static_cast<int>(h));
}

cv::Mat to_cv(const Eigen::Matrix3d& m) {
  cv::Mat o;
  cv::eigen2cv(m, o);
  return o;
}

}  // namespace

cv::Mat* StereoCalibration::matrix(std::string_view k) {
  return const_cast<cv::Mat*>(static_cast<const StereoCalibration&>(*this).matrix(k));
}

const cv::Mat* StereoCalibration::matrix(std::string_view k) const {
  const cv::Mat* const m[] = {&M1, &D1, &M2, &D2, &R, &T, &E, &F, &R1, &R2, &P1, &P2, &Q};
  for (std::size_t i = 0; i < std::size(kStereoCalibrationKeys); ++i)
    if (kStereoCalibrationKeys[i] == k) return m[i];
  return nullptr;
}

void validate(const StereoCalibration& c) {
  const std::string where = "camera::validate(StereoCalibration)";
  for (const auto& s : kShapes) {
    const cv::Mat& m = *c.matrix(s.key);
    if (m.empty()) continue;
    if (m.rows != s.rows || m.cols != s.cols || m.type() != CV_64F)
      throw InvalidArgument(where + ": " + std::string(s.key) + " must be " + std::to_string(s.rows) + "x" +
                                std::to_string(s.cols) + " CV_64F",
                            {}, std::string(s.key) + " " + shape_text(m));
    if (!cv::checkRange(m)) throw InvalidArgument(where + ": " + std::string(s.key) + " is not finite", {}, std::string(s.key));
  }
  for (const char* n : {"D1", "D2"}) {
    const cv::Mat& d = *c.matrix(n);
    if (d.empty()) continue;
    if (!distortion_ok(d) || d.type() != CV_64F)
      throw InvalidArgument(where + ": " + n + " must be 1xN or Nx1 CV_64F with N in {4, 5, 8, 12, 14}", {},
                            std::string(n) + " " + shape_text(d));
    if (!cv::checkRange(d)) throw InvalidArgument(where + ": " + std::string(n) + " is not finite", {}, n);
  }
  for (const auto& s : {c.image_size, c.image_size_2})
    if (s && (s->width <= 0 || s->height <= 0))
      throw InvalidArgument(where + ": image sizes must be positive", {}, size_text(*s));
}

StereoCalibration read_stereo_calibration(const fs::path& file, std::initializer_list<std::string_view> required,
                                          std::vector<std::string>* notes) {
  const std::string where = "camera::read_stereo_calibration";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw IoError(where + ": the calibration file does not exist", file.string());
  for (const auto k : required)
    if (k != "image_size" && StereoCalibration{}.matrix(k) == nullptr)
      throw InvalidArgument(where + ": unknown required key", file.string(), std::string(k));
  horopter::detail::check_storage_text(file, where);  // NUL bytes crash OpenCV (docs/fuzzing.md)
  StereoCalibration c;
  try {
    cv::FileStorage fsr;
    if (!fsr.open(file.string(), cv::FileStorage::READ))
      throw IoError(where + ": the calibration file cannot be opened", file.string());
    for (const auto k : kStereoCalibrationKeys) {
      const cv::FileNode node = fsr[std::string(k)];
      if (node.empty()) continue;
      if (!node.isMap())  // an OpenCV matrix is a map (rows, cols, dt, data)
        throw IoError(where + ": the entry is not a one-channel matrix", file.string(), std::string(k));
      // Its size before OpenCV allocates it (rows: 100000, cols: 100000 was
      // an 80 GB allocation): every calibration matrix is at most 4 x 4 or 1 x 14.
      const cv::FileNode rows = node["rows"], cols = node["cols"];
      if (!rows.isInt() || !cols.isInt() || static_cast<int>(rows) < 1 || static_cast<int>(rows) > 16 ||
          static_cast<int>(cols) < 1 || static_cast<int>(cols) > 16)
        throw IoError(where + ": the entry is not a matrix of 1 to 16 rows and columns", file.string(),
                      std::string(k) + (rows.isInt() && cols.isInt() ? " " + std::to_string(static_cast<int>(rows)) + "x" +
                                                                           std::to_string(static_cast<int>(cols))
                                                                     : ""));
      cv::Mat m;
      node >> m;
      if (m.empty() || m.channels() != 1)
        throw IoError(where + ": the entry is not a one-channel matrix", file.string(), std::string(k));
      m.convertTo(*c.matrix(k), CV_64F);
    }
    c.image_size = read_size(fsr, "image_width", "image_height", file);
    c.image_size_2 = read_size(fsr, "image_width_2", "image_height_2", file);
  } catch (const Error&) {
    throw;
  } catch (const cv::Exception& e) {
    throw IoError(where + ": the calibration file cannot be parsed: " + std::string(e.what()), file.string());
  } catch (const std::exception& e) {
    // OpenCV's parsers also let standard exceptions out on some malformed
    // files (std::length_error from cv::FileStorage::open, found by fuzzing).
    throw IoError(where + ": the calibration file cannot be parsed: " + std::string(e.what()), file.string());
  }
  for (const auto k : required) {
    const bool present = k == "image_size" ? c.image_size.has_value() : !c.matrix(k)->empty();
    if (!present) throw IoError(where + ": a required entry is missing", file.string(), std::string(k));
  }
  if (!c.image_size && notes != nullptr)
    notes->push_back("The calibration file " + file.string() +
                     " lacks image_width/image_height; the size is taken from the first image.");
  try {
    validate(c);
  } catch (const InvalidArgument& e) {
    throw IoError(where + ": the calibration file is malformed: " + std::string(e.what()), file.string(), e.value());
  }
  return c;
}

void write_stereo_calibration(const fs::path& file, const StereoCalibration& c) {
  const std::string where = "camera::write_stereo_calibration";
  validate(c);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext != ".xml" && ext != ".yml" && ext != ".yaml")
    throw InvalidArgument(where + ": the file name must end in .xml, .yml or .yaml", file.string());
  horopter::detail::write_atomically(file, [&](const fs::path& tmp) {
    try {
      cv::FileStorage out(tmp.string(), cv::FileStorage::WRITE);
      if (!out.isOpened()) throw IoError(where + ": the calibration file cannot be created", file.string());
      if (c.image_size) out << "image_width" << c.image_size->width << "image_height" << c.image_size->height;
      for (const auto k : kStereoCalibrationKeys) {
        const cv::Mat& m = *c.matrix(k);
        if (!m.empty()) out << std::string(k) << m;
      }
      if (c.image_size_2)
        out << "image_width_2" << c.image_size_2->width << "image_height_2" << c.image_size_2->height;
      out.release();
    } catch (const cv::Exception& e) {
      throw IoError(where + ": the calibration file cannot be written: " + std::string(e.what()), file.string());
    }
    return true;
  });
}

Rigd rig_from_calibration(const StereoCalibration& c) {
  const std::string where = "camera::rig_from_calibration";
  for (const char* k : {"M1", "D1", "M2", "D2", "R", "T"})
    if (c.matrix(k)->empty()) throw InvalidArgument(where + ": the calibration lacks a matrix", {}, k);
  if (!c.image_size) throw InvalidArgument(where + ": the calibration has no image size");
  return rig_from_opencv(c.M1, c.D1, c.M2, c.D2, c.R, c.T, *c.image_size, *c.right_image_size());
}

StereoCalibration stereo_calibration(const Rigd& rig, std::size_t left, std::size_t right) {
  if (left == right)
    throw InvalidArgument("camera::stereo_calibration: the two cameras must differ", {}, std::to_string(left));
  const auto& l = rig.camera(left);
  const auto& r = rig.camera(right);
  StereoCalibration c;
  to_opencv(l.model, c.M1, c.D1);
  to_opencv(r.model, c.M2, c.D2);
  const cga::Motord right_T_left = rig.camera_T_camera(right, left);
  to_opencv(right_T_left, c.R, c.T);
  c.E = to_cv(essential_matrix(right_T_left));
  Eigen::Matrix3d F = fundamental_matrix(l.model, r.model, right_T_left);
  if (std::abs(F(2, 2)) > 1e-12) F /= F(2, 2);
  c.F = to_cv(F);
  c.image_size = cv::Size(l.model.width(), l.model.height());
  if (r.model.width() != l.model.width() || r.model.height() != l.model.height())
    c.image_size_2 = cv::Size(r.model.width(), r.model.height());
  return c;
}

}  // namespace horopter::camera
