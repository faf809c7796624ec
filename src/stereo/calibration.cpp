#include "horopter/stereo/calibration.hpp"

#include "horopter/detail/grey.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "horopter/error.hpp"

namespace horopter::stereo {
namespace fs = std::filesystem;

namespace {

void check_stereo_rules(const StereoCalibration& c, const char* function) {
  for (const char* n : {"M1", "D1", "M2", "D2", "R", "T", "E", "F"})
    if (c.matrix(n)->empty())
      throw InvalidArgument(std::string(function) + ": the calibration lacks a required matrix", {}, n);
  const int n_rect = !c.R1.empty() + !c.R2.empty() + !c.P1.empty() + !c.P2.empty() + !c.Q.empty();
  if (n_rect != 0 && n_rect != 5)
    throw InvalidArgument(std::string(function) + ": the rectification matrices R1 R2 P1 P2 Q must be given all or none");
}

// The radial part of OpenCV's model, r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6) /
// (1 + k4 r^2 + k5 r^4 + k6 r^6), over the image (r from 0 to the farthest
// corner's normalised radius, from the image size or, without one, from the
// principal point): the factor r_d / r must stay in [1/kMaxDistortionFactor,
// kMaxDistortionFactor] and r_d must increase with r. A lens model outside
// that folds the image over or moves its corners by orders of magnitude
// (a k1 of 1e6 maps the corner of a 640x480 image 1e5 focal lengths out):
// it is not a lens.
constexpr double kMaxDistortionFactor = 4.0;
void check_distortion_meaning(const StereoCalibration& c, const std::string& where) {
  for (int cam = 0; cam < 2; ++cam) {
    const cv::Mat& M = cam == 0 ? c.M1 : c.M2;
    const cv::Mat& D = cam == 0 ? c.D1 : c.D2;
    const char* dn = cam == 0 ? "D1" : "D2";
    const double fx = M.at<double>(0, 0), fy = M.at<double>(1, 1), cx = M.at<double>(0, 2), cy = M.at<double>(1, 2);
    const auto& size = cam == 1 && c.image_size_2 ? c.image_size_2 : c.image_size;
    const double du = size ? std::max(std::abs(cx), std::abs(size->width - 1 - cx)) : std::abs(cx);
    const double dv = size ? std::max(std::abs(cy), std::abs(size->height - 1 - cy)) : std::abs(cy);
    const double r_max = std::hypot(du / fx, dv / fy);
    const auto k = [&](int i) { return static_cast<int>(D.total()) > i ? D.at<double>(i) : 0.0; };
    const double k1 = k(0), k2 = k(1), k3 = k(4), k4 = k(5), k5 = k(6), k6 = k(7);
    double prev = 0;
    constexpr int kSteps = 256;
    for (int i = 1; i <= kSteps; ++i) {
      const double r = r_max * i / kSteps, r2 = r * r;
      const double factor = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)));
      const double rd = r * factor;
      if (!(factor >= 1 / kMaxDistortionFactor && factor <= kMaxDistortionFactor) || !(rd > prev)) {
        std::ostringstream v;
        v << dn << " radial factor " << factor << " at normalised radius " << r << " of " << r_max;
        throw InvalidArgument(where + ": the distortion " + dn +
                                  " is not a lens over the image (its radial factor must stay in [1/4, 4] and "
                                  "increase the radius monotonically)",
                              {}, v.str());
      }
      prev = rd;
    }
  }
}

// The meaning of the matrices (their shapes are checked already): fx, fy > 0
// in M1 and M2, R a rotation (|R^T R - I| <= 1e-6 entrywise, det R > 0), a
// non-zero baseline T. cv::stereoRectify throws (or divides by |T|) otherwise.
void check_stereo_meaning(const StereoCalibration& c, const char* function) {
  const std::string where(function);
  for (const char* n : {"M1", "M2"}) {
    const cv::Mat& M = *c.matrix(n);
    const double fx = M.at<double>(0, 0), fy = M.at<double>(1, 1);
    if (!(fx > 0 && fy > 0))
      throw InvalidArgument(where + ": the focal lengths fx, fy of " + n + " must be > 0", {},
                            std::string(n) + " fx " + std::to_string(fx) + " fy " + std::to_string(fy));
  }
  cv::Matx33d R;
  c.R.copyTo(cv::Mat(3, 3, CV_64F, R.val));
  const double off = cv::norm(R.t() * R - cv::Matx33d::eye(), cv::NORM_INF);
  if (!(off <= 1e-6) || !(cv::determinant(R) > 0))
    throw InvalidArgument(where + ": R must be a rotation (orthonormal, det +1)", {},
                          "|R^T R - I| " + std::to_string(off) + ", det " + std::to_string(cv::determinant(R)));
  const double baseline = cv::norm(c.T);
  if (!(baseline > 0)) throw InvalidArgument(where + ": the baseline |T| must be non-zero", {}, "T " + std::to_string(baseline));
  check_distortion_meaning(c, where);
}

}  // namespace

void validate(const StereoCalibration& calib) {
  check_stereo_rules(calib, "validate");
  camera::validate(calib);
  check_stereo_meaning(calib, "validate");
}

StereoCalibration read_calibration(const fs::path& file, std::vector<std::string>* notes) {
  StereoCalibration c =
      camera::read_stereo_calibration(file, {"M1", "D1", "M2", "D2", "R", "T", "E", "F"}, notes);
  try {
    check_stereo_rules(c, "read_calibration");
    check_stereo_meaning(c, "read_calibration");
  } catch (const InvalidArgument& e) {
    throw IoError("read_calibration: the file is malformed: " + e.message(), file.string(), e.value());
  }
  return c;
}

void write_calibration(const fs::path& file, const StereoCalibration& calib) {
  stereo::validate(calib);
  if (!calib.image_size)
    throw InvalidArgument("write_calibration: the calibration has no image size", file.string());
  camera::write_stereo_calibration(file, calib);
}

cv::Size resolve_image_size(StereoCalibration& calib, cv::Size first_image) {
  if (first_image.width <= 0 || first_image.height <= 0)
    throw InvalidArgument("resolve_image_size: the first image is empty");
  if (calib.image_size && *calib.image_size != first_image)
    throw InvalidArgument("resolve_image_size: the images do not have the size stated by the calibration", {},
                          std::to_string(first_image.width) + "x" +
                              std::to_string(first_image.height) + " vs " +
                              std::to_string(calib.image_size->width) + "x" +
                              std::to_string(calib.image_size->height));
  for (const cv::Mat* M : {&calib.M1, &calib.M2}) {
    const double cx = M->at<double>(0, 2), cy = M->at<double>(1, 2);
    if (!(cx > 0 && cx < first_image.width && cy > 0 && cy < first_image.height))
      throw InvalidArgument("resolve_image_size: the calibration does not fit the images: principal point outside",
                            {}, std::to_string(cx) + "," + std::to_string(cy));
  }
  calib.image_size = first_image;
  return first_image;
}

void check_pair(const StereoCalibration& calib, const cv::Mat& left, const cv::Mat& right) {
  if (left.empty() || right.empty()) throw InvalidArgument("check_pair: an image of the pair is empty");
  if (left.size() != right.size())
    throw InvalidArgument("check_pair: the two images of the pair have different sizes", {},
                          std::to_string(left.cols) + "x" + std::to_string(left.rows) + " vs " +
                              std::to_string(right.cols) + "x" + std::to_string(right.rows));
  if (calib.image_size && left.size() != *calib.image_size)
    throw InvalidArgument("check_pair: the pair does not have the calibration's image size", {},
                          std::to_string(left.cols) + "x" + std::to_string(left.rows));
}

cv::Mat read_grey(const fs::path& file) { return horopter::detail::read_grey(file, "read_grey"); }

std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& grey, cv::Size board) {
  std::vector<cv::Point2f> corners;
  const bool found = cv::findChessboardCorners(
      grey, board, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found || corners.size() != static_cast<std::size_t>(board.area())) return std::nullopt;
  cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
  return corners;
}

void validate(const ChessboardOptions& opt) {
  if (opt.board.width < 2 || opt.board.height < 2 || opt.board.width > 1000 || opt.board.height > 1000)
    throw InvalidArgument("validate(ChessboardOptions): the board must have 2 to 1000 inner corners per side", {},
                          std::to_string(opt.board.width) + "x" + std::to_string(opt.board.height));
  if (!(std::isfinite(opt.square_size) && opt.square_size > 0 && opt.square_size <= kMaxChessboardSquare)) {
    std::ostringstream v;
    v << opt.square_size;
    throw InvalidArgument("validate(ChessboardOptions): square_size must be finite, > 0 and <= 1e6", {}, v.str());
  }
  if (!(opt.rectify_alpha >= -1 && opt.rectify_alpha <= 1))
    throw InvalidArgument("validate(ChessboardOptions): rectify_alpha must be in [-1, 1]", {},
                          std::to_string(opt.rectify_alpha));
}

ChessboardCalibration calibrate_chessboard(
    const std::vector<std::pair<fs::path, fs::path>>& pairs, const ChessboardOptions& opt) {
  stereo::validate(opt);
  ChessboardCalibration out;
  std::optional<cv::Size> size;
  std::vector<std::vector<cv::Point2f>> pts_l, pts_r;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [lf, rf] = pairs[i];
    cv::Mat img[2];
    bool ok = true;
    for (int s = 0; s < 2 && ok; ++s) {
      const fs::path& f = s == 0 ? lf : rf;
      try {
        img[s] = read_grey(f);
      } catch (const IoError& e) {
        out.failures.push_back({i, f, e.what()});
        ok = false;
      }
    }
    if (!ok) continue;
    if (img[0].size() != img[1].size()) {
      out.failures.push_back({i, rf, "The right image has another size than the left image."});
      continue;
    }
    if (size && img[0].size() != *size) {
      out.failures.push_back({i, lf, "The pair has another size than the first usable pair."});
      continue;
    }
    std::optional<std::vector<cv::Point2f>> c[2];
    for (int s = 0; s < 2 && ok; ++s) {
      c[s] = find_chessboard(img[s], opt.board);
      if (!c[s]) {
        out.failures.push_back({i, s == 0 ? lf : rf,
                                std::string("The chessboard was not found in the ") +
                                    (s == 0 ? "left" : "right") + " image."});
        ok = false;
      }
    }
    if (!ok) continue;
    size = img[0].size();
    pts_l.push_back(std::move(*c[0]));
    pts_r.push_back(std::move(*c[1]));
    out.used.push_back(i);
  }
  if (out.used.size() < 3) {
    // The reasons are what the user needs now: in the message, one per pair.
    std::string why;
    for (const auto& f : out.failures) why += "; " + f.file.filename().string() + ": " + f.reason;
    throw InvalidArgument("calibrate_chessboard: fewer than 3 usable chessboard pairs of " + std::to_string(pairs.size()) +
                              why,
                          {}, std::to_string(out.used.size()));
  }

  std::vector<cv::Point3f> board;
  for (int r = 0; r < opt.board.height; ++r)
    for (int c = 0; c < opt.board.width; ++c)
      board.emplace_back(static_cast<float>(c * opt.square_size),
                         static_cast<float>(r * opt.square_size), 0.f);
  std::vector<std::vector<cv::Point3f>> obj(out.used.size(), board);

  StereoCalibration& k = out.calib;
  std::vector<cv::Mat> rv, tv;
  const auto crit = cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-6);
  out.rms_left = cv::calibrateCamera(obj, pts_l, *size, k.M1, k.D1, rv, tv, 0, crit);
  out.rms_right = cv::calibrateCamera(obj, pts_r, *size, k.M2, k.D2, rv, tv, 0, crit);
  out.rms = cv::stereoCalibrate(obj, pts_l, pts_r, k.M1, k.D1, k.M2, k.D2, *size, k.R, k.T, k.E,
                                k.F, cv::CALIB_USE_INTRINSIC_GUESS, crit);
  cv::stereoRectify(k.M1, k.D1, k.M2, k.D2, *size, k.R, k.T, k.R1, k.R2, k.P1, k.P2, k.Q,
                    cv::CALIB_ZERO_DISPARITY, opt.rectify_alpha);
  for (cv::Mat* m : {&k.M1, &k.D1, &k.M2, &k.D2, &k.R, &k.T, &k.E, &k.F, &k.R1, &k.R2, &k.P1,
                     &k.P2, &k.Q})
    m->convertTo(*m, CV_64F);
  k.D1 = k.D1.reshape(1, 1);
  k.D2 = k.D2.reshape(1, 1);
  k.image_size = *size;
  try {
    stereo::validate(k);
  } catch (const InvalidArgument& e) {
    // OpenCV converged on something that is not a camera pair: say what the
    // reprojection errors were, the usual cause being pairs that are not pairs.
    std::ostringstream m;
    m << "calibrate_chessboard: the calibration is not a camera pair (stereo RMS " << out.rms << " px, left alone "
      << out.rms_left << ", right alone " << out.rms_right << "; are the left and right images paired?): "
      << e.message();
    throw InvalidArgument(m.str(), {}, e.value());
  }
  return out;
}

}  // namespace horopter::stereo
