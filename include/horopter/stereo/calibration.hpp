#pragma once
/// @file
/// Stereo calibration: the cv::stereoCalibrate quantities, their OpenCV
/// FileStorage (YAML/XML) form, and a chessboard calibration wrapper.
///
/// Convention (docs/frames.md, "Stereo calibration"): X_right = R X_left + T; E and F map left
/// image points to right epipolar lines (x_r^T F x_l = 0).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "horopter/camera/stereo_calibration.hpp"

namespace horopter::stereo {

/// A stereo calibration with the names cv::stereoCalibrate users have: the
/// camera module's one type (camera/stereo_calibration.hpp). stereo's
/// functions below require M1 D1 M2 D2 R T E F and the rectification R1 R2
/// P1 P2 Q all or none; image_size is empty when the file did not state it
/// (see resolve_image_size()).
using StereoCalibration = camera::StereoCalibration;

/// Reads a calibration from an OpenCV FileStorage file (.yml/.yaml/.xml, by
/// content) with camera::read_stereo_calibration. Required: M1 D1 M2 D2 R T E F. Optional: R1 R2 P1 P2 Q (all or
/// none), image_width/image_height. When the size is missing, a sentence
/// saying so is appended to *notes (if given) and image_size stays empty, so
/// that the caller takes it from the first image (resolve_image_size()).
/// @throws horopter::IoError missing/unreadable file, missing or malformed matrix.
[[nodiscard]] StereoCalibration read_calibration(const std::filesystem::path& file,
                                                 std::vector<std::string>* notes = nullptr);

/// Writes the calibration with camera::write_stereo_calibration (format from
/// the extension: .xml or .yml/.yaml) through a temporary file that is
/// renamed, so a failure leaves nothing; validate() first.
/// image_width/image_height are always written.
/// @throws horopter::InvalidArgument invalid calibration (shapes, missing size);
///         horopter::IoError the file cannot be written.
void write_calibration(const std::filesystem::path& file, const StereoCalibration& calib);

/// camera::validate (shapes and finiteness of the matrices present) plus
/// stereo's rules: M1 D1 M2 D2 R T E F present, R1 R2 P1 P2 Q all or none,
/// and what they mean: fx, fy > 0 in M1 and M2, R a rotation
/// (|R^T R - I| <= 1e-6 entrywise, det R > 0), a non-zero baseline |T|
/// (read_calibration() checks the same, so make_rectification() never hands
/// cv::stereoRectify a degenerate rig).
/// @throws horopter::InvalidArgument naming the offending matrix.
void validate(const StereoCalibration& calib);

/// The image size rule: when the calibration states its size the
/// first image must have that size; when it does not, the size of the first
/// image is taken (and stored into calib). In both cases the principal points
/// must lie inside the image, which catches a calibration that does not fit.
/// @throws horopter::InvalidArgument on a mismatch.
cv::Size resolve_image_size(StereoCalibration& calib, cv::Size first_image);

/// Checks a pair against the calibration's (resolved) size.
/// @throws horopter::InvalidArgument empty images, different sizes, or size
///         different from calib.image_size.
void check_pair(const StereoCalibration& calib, const cv::Mat& left, const cv::Mat& right);

/// Reads one image as 8-bit grey.
/// @throws horopter::IoError missing or unreadable file.
[[nodiscard]] cv::Mat read_grey(const std::filesystem::path& file);

/// Why an image pair was left out of a chessboard calibration.
struct PairFailure {
  std::size_t index;            ///< index into the input list
  std::filesystem::path file;   ///< the image that failed
  std::string reason;           ///< full sentence
};

/// Options of calibrate_chessboard().
struct ChessboardOptions {
  cv::Size board{9, 6};      ///< inner corners (columns, rows)
  double square_size = 1.0;  ///< edge of a square, in the unit wanted for T
  double rectify_alpha = 0.0;  ///< passed to cv::stereoRectify (0: only valid pixels)
};

/// Largest square edge calibrate_chessboard() accepts (in the unit of T):
/// 1e6 (a kilometre in metres, a metre in micrometres); the board's object
/// points, their squares and products stay far from overflow.
inline constexpr double kMaxChessboardSquare = 1e6;

/// Checks the options before any image is read: at least 2x2 inner corners,
/// at most 1000 per side, square_size finite in (0, kMaxChessboardSquare],
/// rectify_alpha in [-1, 1] (-1: OpenCV's default scaling).
/// @throws horopter::InvalidArgument naming the field and its value.
void validate(const ChessboardOptions& options);

/// Result of calibrate_chessboard(): calibration (with rectification), the
/// RMS reprojection error of cv::stereoCalibrate, the pairs used and those
/// left out with the reason.
struct ChessboardCalibration {
  StereoCalibration calib;
  double rms = 0.0;             ///< px, over both images of all used pairs
  double rms_left = 0.0;        ///< px, mono calibration of the left camera
  double rms_right = 0.0;       ///< px, mono calibration of the right camera
  std::vector<std::size_t> used;
  std::vector<PairFailure> failures;
};

/// Calibrates a stereo pair from chessboard image pairs (left, right):
/// cv::findChessboardCorners + cv::cornerSubPix in each image, one
/// cv::calibrateCamera per camera, then cv::stereoCalibrate
/// (CALIB_USE_INTRINSIC_GUESS) and cv::stereoRectify. Pairs whose images are
/// missing, of another size than the first readable pair, or without a
/// detected board are reported in failures and left out.
/// @throws horopter::InvalidArgument bad options (validate()), fewer than 3 usable
///   pairs (the message names each pair left out and why).
[[nodiscard]] ChessboardCalibration calibrate_chessboard(
    const std::vector<std::pair<std::filesystem::path, std::filesystem::path>>& pairs,
    const ChessboardOptions& options = {});

/// Finds the inner corners of a chessboard with sub-pixel refinement
/// (cornerSubPix, 11x11 window). Empty optional when not found.
[[nodiscard]] std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& grey,
                                                                      cv::Size board);

}  // namespace horopter::stereo
