#pragma once
/// @file
/// Viola–Jones landmark detection on a stereo pair (paper Sec. 4.2): an
/// adapter over cv::CascadeClassifier (HAAR and LBP cascades) that detects in
/// the left image, then searches the right image only along the epipolar band
/// of each left detection and pairs the boxes by the epipolar constraint,
/// their scale and their cascade scores. A pair's I_L, I_R boxes and the
/// disparity of their centres are what the 3D landmark step (landmark3d.hpp)
/// starts from: the centre disparity is the prior of its [d_min, d_max].
///
/// Pixel convention (camera/pinhole.hpp): pixel (i, j) has its centre at
/// (u, v) = (i, j); a box cv::Rect(x, y, w, h) covers columns x .. x + w − 1,
/// so its centre is (x + (w − 1)/2, y + (h − 1)/2).
/// Disparity: d = u_left − u_right of the box centres (stereo/zncc.hpp's
/// convention: ZNCC candidates lie at u_right = u_left − d on the epipolar line).
///
/// Images must be undistorted with the rig's own camera matrices
/// (undistort_pair()) when the rig has lens distortion: the epipolar band
/// uses the fundamental matrix of the undistorted pixels.
///
/// Errors: horopter::IoError for a missing or malformed cascade file,
/// horopter::InvalidArgument for an empty image, a left/right size that
/// differs from the rig's cameras, or options out of range.
/// A CascadeDetector is not thread-safe (cv::CascadeClassifier is not).

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

#include "horopter/camera/rig.hpp"

namespace horopter::recognition {

/// The folders searched for a cascade given by name: where Debian's
/// opencv-data installs the stock cascades (/usr/share/opencv4/haarcascades
/// and /usr/share/opencv4/lbpcascades), then Horopter's own cascades (e.g.
/// "poster_long_tour", docs/recognition.md): the folder in the environment
/// variable HOROPTER_CASCADE_DIR when set, the installed
/// <prefix>/share/horopter/cascades and the source tree's data/cascades.
[[nodiscard]] std::vector<std::filesystem::path> stock_cascade_dirs();

/// The file of a cascade: `name_or_path` itself when it names an existing
/// file, else `<dir>/<name>.xml` (or `<dir>/<name>` when it already ends in
/// .xml) in stock_cascade_dirs(), e.g. "haarcascade_frontalface_default" or
/// "lbpcascade_frontalface_improved".
/// @throws horopter::IoError no such file (the message lists where it looked).
[[nodiscard]] std::filesystem::path resolve_cascade(const std::string& name_or_path);

enum class CascadeKind { Haar, Lbp };

/// Parameters of the cascade search (cv::CascadeClassifier::detectMultiScale3)
/// and of the stereo pairing.
struct DetectorOptions {
  double scale_factor = 1.1;  ///< image pyramid step, > 1
  int min_neighbors = 3;      ///< grouping threshold, >= 0
  cv::Size min_size{0, 0};    ///< smallest box searched (0: the cascade's window)
  cv::Size max_size{0, 0};    ///< largest box searched (0: the image)
  bool equalize = false;      ///< cv::equalizeHist before the search
  /// Also score every box with the cascade's level weight (a second search,
  /// detectMultiScale3 with reject levels, matched to the boxes by overlap).
  bool level_weights = true;

  // --- stereo ---
  /// Depth range of the landmark along the left detection's ray (metres, in
  /// the left camera frame); the band is the image of that segment of the
  /// ray in the right image. max_depth may be infinite.
  double min_depth = 0.3;
  double max_depth = 20.0;
  /// A right box is paired only when its size is within [1/r, r] of the
  /// left box's (and the right band is searched only for those sizes).
  double max_scale_ratio = 1.3;
  /// Largest distance of the right box centre from the epipolar line of the
  /// left box centre: epipolar_tolerance_px + epipolar_tolerance_fraction × box height.
  double epipolar_tolerance_px = 2.0;
  double epipolar_tolerance_fraction = 0.1;
  /// Half width of the disparity prior handed to the 3D step:
  /// [d − m, d + m], m = disparity_margin_px + disparity_margin_fraction × box width.
  double disparity_margin_px = 3.0;
  double disparity_margin_fraction = 0.15;
  /// Smallest ZNCC of the two boxes' grey levels (the right box resampled to
  /// the left box's size) for a pair: against look-alikes on the same
  /// epipolar line (a row of faces) when the true partner was missed.
  double min_box_zncc = 0.6;
  /// Physical size of the landmark class (m): a pair is kept only when its
  /// box height at the triangulated depth, h z / f_y, is within these limits
  /// (e.g. 0.12 .. 0.35 for real faces). The defaults keep every size.
  double min_object_size = 0.0;
  double max_object_size = std::numeric_limits<double>::infinity();
};

/// Throws horopter::InvalidArgument naming the first field out of range.
void validate(const DetectorOptions& o);

/// One cascade detection.
struct Detection {
  cv::Rect box;        ///< as cv::CascadeClassifier::detectMultiScale groups them
  int neighbors = 0;   ///< raw windows grouped into the box (detectMultiScale2's numDetections)
  /// The level weight (sum of the last stage's weak classifiers; larger =
  /// more confident) and reject level of the reject-levels box overlapping
  /// this one (IoU > 0.5), when DetectorOptions::level_weights found one.
  bool has_weight = false;
  double weight = 0;
  int level = 0;
};

/// A left detection and the right detection paired with it.
struct StereoDetection {
  std::size_t left_index = 0;  ///< index into StereoDetections::left
  Detection left, right;
  double disparity = 0;        ///< u_left − u_right of the box centres (px)
  int d_min = 0, d_max = 0;    ///< the disparity prior [d − m, d + m] (rounded outwards)
  double epipolar_error = 0;   ///< px, distance of the right centre from the epipolar line
  double scale_ratio = 1;      ///< right box height / left box height
  double depth = 0;            ///< depth of the triangulated box centres in the left camera (m)
  double object_size = 0;      ///< the left box's height at that depth, h z / f_y (m)
  double zncc = 0;             ///< ZNCC of the two boxes' contents
  double cost = 0;             ///< pairing cost (lower is better), see detect_stereo()
};

/// A left-image region to search (detect_stereo's predicted-region form):
/// the region and the box sizes searched in it (0 = the options').
struct DetectionRegion {
  cv::Rect roi;
  cv::Size min_size{0, 0}, max_size{0, 0};
  /// Depth range (m, left camera) of the right image's band for the boxes
  /// found here (0 = the options' min_depth / max_depth), e.g. the predicted
  /// depth of the landmark within a tolerance.
  double min_depth = 0, max_depth = 0;
};

struct StereoDetections {
  std::vector<Detection> left;              ///< every left detection
  std::vector<cv::Rect> bands;              ///< per left detection: the right ROI searched (empty when none)
  std::vector<Detection> right;             ///< every right detection found in the bands
  std::vector<StereoDetection> pairs;       ///< one-to-one pairs, by increasing cost
};

class CascadeDetector {
 public:
  /// Loads a cascade (file path, or a stock name: resolve_cascade()).
  /// @throws horopter::IoError missing or malformed cascade file;
  ///         horopter::InvalidArgument options out of range.
  explicit CascadeDetector(const std::string& name_or_path, const DetectorOptions& options = {});

  [[nodiscard]] CascadeKind kind() const { return kind_; }
  [[nodiscard]] cv::Size window() const { return window_; }  ///< the cascade's training window
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] const DetectorOptions& options() const { return options_; }

  /// Detections in an 8-bit grey or BGR image, optionally inside roi only
  /// and with box sizes in [min_size, max_size] (0 = the options'); boxes
  /// in full-image coordinates.
  /// @throws horopter::InvalidArgument empty image, roi not inside the image.
  [[nodiscard]] std::vector<Detection> detect(const cv::Mat& image, std::optional<cv::Rect> roi = std::nullopt,
                                              cv::Size min_size = {}, cv::Size max_size = {});

  /// The stereo detection of Sec. 4.2: detect in the left image; for each
  /// left box search the right image inside its band only — the bounding box
  /// of the image of the ray segment [min_depth, max_depth] through the box
  /// centre (left camera frame; with verging eyes the band is slanted, not a
  /// row), widened by half the largest box size paired, for box sizes within
  /// max_scale_ratio — and pair. A right box is a candidate of a left box when
  /// its centre lies within the epipolar tolerance of the left centre's
  /// epipolar line (F of the rig's primary pair, camera/epipolar.hpp), its
  /// size ratio is within [1/r, r] and the centres triangulate to a depth in
  /// [min_depth, max_depth] in front of both cameras, and the boxes' contents
  /// correlate (ZNCC z ≥ min_box_zncc) and the box's height at that depth is
  /// within [min_object_size, max_object_size]. Cost of a candidate:
  ///   (e / e_tol)² + (ln s / ln r)² + |w_L − w_R| / (|w_L| + |w_R| + 1) + (1 − z),
  /// e the epipolar error, s the size ratio, w the level weights (the
  /// neighbour counts when a box has none); pairs are
  /// taken greedily by increasing cost, each box at most once.
  /// @throws horopter::InvalidArgument empty image, image sizes that differ
  ///         from the rig's primary cameras.
  [[nodiscard]] StereoDetections detect_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig);

  /// The same with the left image searched only inside `regions` (e.g.
  /// where a mapped landmark is predicted), each with its own box sizes;
  /// regions are clipped to the image (empty ones skipped), boxes found in
  /// several overlapping regions (IoU > 0.7) kept once. The right image is
  /// searched in the epipolar band of each left box, as above.
  /// @throws horopter::InvalidArgument as above.
  [[nodiscard]] StereoDetections detect_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                                               const std::vector<DetectionRegion>& regions);

  /// The right-image band searched for a left box (empty rect when the
  /// segment is not in front of the right camera or misses the image).
  [[nodiscard]] cv::Rect epipolar_band(const cv::Rect& left_box, const camera::Rigd& rig) const;
  /// The same for the depth range [min_depth, max_depth] (m) instead of the options'.
  [[nodiscard]] cv::Rect epipolar_band(const cv::Rect& left_box, const camera::Rigd& rig, double min_depth,
                                       double max_depth) const;

 private:
  /// The right-image search and pairing of detect_stereo for the left boxes `left_boxes`.
  /// `depths`: per left box, the band's depth range (empty: the options').
  StereoDetections pair_stereo(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig,
                               std::vector<Detection> left_boxes,
                               const std::vector<std::pair<double, double>>& depths = {});
  cv::CascadeClassifier cascade_;
  std::filesystem::path file_;
  CascadeKind kind_ = CascadeKind::Haar;
  cv::Size window_;
  DetectorOptions options_;
};

/// Centre of a box in pixel-centre coordinates: (x + (w − 1)/2, y + (h − 1)/2).
[[nodiscard]] Eigen::Vector2d box_centre(const cv::Rect& box);

/// Intersection over union of two boxes (0 when either is empty).
[[nodiscard]] double iou(const cv::Rect& a, const cv::Rect& b);

/// Both images undistorted with the rig's primary cameras, each keeping its
/// own camera matrix (cv::undistort(img, out, K, D, K)); returned as they
/// are when the rig has no distortion.
/// @throws horopter::InvalidArgument empty images or sizes that differ from the rig's.
void undistort_pair(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, cv::Mat& left_out,
                    cv::Mat& right_out);

/// Checks that left and right are non-empty and of the rig's primary cameras'
/// sizes. `function` names the caller in the message.
void check_stereo_images(const cv::Mat& left, const cv::Mat& right, const camera::Rigd& rig, const std::string& function);

}  // namespace horopter::recognition
