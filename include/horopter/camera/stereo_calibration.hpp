#pragma once
/// @file
/// StereoCalibration: the quantities of cv::stereoCalibrate (and
/// cv::stereoRectify) under OpenCV's names, and the one reader and writer of
/// their OpenCV FileStorage files (YAML/XML) — compiled in
/// src/camera/stereo_calibration.cpp.
///
/// Keys: M1 D1 M2 D2 (camera matrices and distortion of the left and right
/// camera), R T (X_r = R X_l + T), E F (x_rᵀ F x_l = 0), the rectification
/// R1 R2 P1 P2 Q, image_width image_height, and
/// image_width_2 image_height_2 for a right camera of another size. A file
/// may hold any subset (e.g. the extrinsics.yml of OpenCV's stereo_calib
/// sample: R T R1 R2 P1 P2 Q); the reader is told which keys the caller needs.
///
/// To and from the shared types: rig_from_calibration() (the primary pair of
/// a Rig) and stereo_calibration(rig, l, r).

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/camera/rig.hpp"

namespace horopter::camera {

/// All matrices CV_64F; a matrix that is absent is empty.
struct StereoCalibration {
  cv::Mat M1, D1, M2, D2;     ///< camera matrices (3×3) and distortion (1×N or N×1, N in 4, 5, 8, 12, 14)
  cv::Mat R, T;               ///< right_T_left: 3×3 rotation and 3×1 translation, X_r = R X_l + T
  cv::Mat E, F;               ///< essential and fundamental matrices (3×3)
  cv::Mat R1, R2, P1, P2, Q;  ///< rectification (3×3, 3×3, 3×4, 3×4, 4×4); has_rectification() when all are there
  std::optional<cv::Size> image_size;    ///< image_width/image_height (the left camera's, and the right's unless image_size_2)
  std::optional<cv::Size> image_size_2;  ///< image_width_2/image_height_2: the right camera's when it differs

  [[nodiscard]] bool has_rectification() const {
    return !R1.empty() && !R2.empty() && !P1.empty() && !P2.empty() && !Q.empty();
  }
  /// The matrix of a key ("M1", ..., "Q"); nullptr for an unknown key.
  [[nodiscard]] cv::Mat* matrix(std::string_view key);
  [[nodiscard]] const cv::Mat* matrix(std::string_view key) const;
  /// The right camera's image size: image_size_2, else image_size.
  [[nodiscard]] std::optional<cv::Size> right_image_size() const { return image_size_2 ? image_size_2 : image_size; }
};

/// The matrix keys in file order.
inline constexpr std::string_view kStereoCalibrationKeys[] = {"M1", "D1", "M2", "D2", "R",  "T", "E",
                                                              "F",  "R1", "R2", "P1", "P2", "Q"};

/// Checks the matrices that are present: shapes, CV_64F, finiteness,
/// positive image sizes. (Which must be present is the caller's business:
/// read_stereo_calibration's `required`.)
/// @throws horopter::InvalidArgument naming the matrix.
void validate(const StereoCalibration& calib);

/// Reads a calibration file (.yml/.yaml/.xml, by content); every key listed
/// in `required` must be present. When the image size is missing, a sentence
/// saying so is appended to *notes (if given).
/// @throws horopter::IoError missing/unreadable file, a required key missing,
///         an entry that is not a matrix, or a malformed matrix (naming the key);
///         horopter::InvalidArgument a key in `required` that is not one of
///         kStereoCalibrationKeys or "image_size".
[[nodiscard]] StereoCalibration read_stereo_calibration(const std::filesystem::path& file,
                                                        std::initializer_list<std::string_view> required = {},
                                                        std::vector<std::string>* notes = nullptr);

/// Writes the keys that are present (image_width/height first, the matrices
/// in kStereoCalibrationKeys order, image_width_2/height_2 last), format from
/// the extension (.xml, .yml, .yaml), through a temporary file that is renamed.
/// @throws horopter::InvalidArgument invalid calibration or extension;
///         horopter::IoError the file cannot be written.
void write_stereo_calibration(const std::filesystem::path& file, const StereoCalibration& calib);

/// The primary pair of a rig from M1 D1 M2 D2 R T and the image size(s).
/// @throws horopter::InvalidArgument when one is missing or invalid (see convert.hpp).
[[nodiscard]] Rigd rig_from_calibration(const StereoCalibration& calib);

/// The calibration of cameras `left`, `right` of a rig: M1 D1 M2 D2, R T of
/// right_T_left, E and F (F scaled to F(2,2) = 1 when |F(2,2)| > 1e-12, as
/// OpenCV writes it), the image size(s).
/// @throws horopter::InvalidArgument for a camera with skew (no OpenCV form), a bad
///         index or left == right.
[[nodiscard]] StereoCalibration stereo_calibration(const Rigd& rig, std::size_t left = 0, std::size_t right = 1);

}  // namespace horopter::camera
