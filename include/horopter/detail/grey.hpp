#pragma once
/// @file
/// The one grey conversion of the project: every module that takes colour
/// images (stereo's features and ZNCC matcher, slam's front end) and every
/// reader of image files (stereo::read_grey, the programs) goes through
/// to_grey(), so that an image read from a file and the same image handed
/// over in memory give the same grey levels (cv::cvtColor's BGR weights;
/// a grey file decodes to exactly its own levels).
/// Internal (OpenCV core + imgproc + imgcodecs): included by compiled
/// sources and programs, not by installed headers, and not installed.

#include "horopter/error.hpp"

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace horopter::detail {

/// One-channel image of `image`: returned as it is when it has one channel,
/// cv::cvtColor(BGR2GRAY / BGRA2GRAY) for three or four channels (the depth
/// is kept). `function` names the caller in the error message.
/// @throws InvalidArgument an empty image or another channel count.
inline cv::Mat to_grey(const cv::Mat& image, const std::string& function) {
  if (image.empty()) throw InvalidArgument(function + ": the image is empty");
  if (image.channels() == 1) return image;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    throw InvalidArgument(function + ": the image must have 1, 3 or 4 channels", {},
                          std::to_string(image.channels()));
  return grey;
}

/// An image file as 8-bit grey: decoded as 8-bit BGR (a grey file is
/// replicated), then to_grey().
/// @throws IoError a missing or undecodable file.
inline cv::Mat read_grey(const std::filesystem::path& file, const std::string& function) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(function + ": the image file does not exist", file.string());
  const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw IoError(function + ": the image file cannot be decoded", file.string());
  return to_grey(bgr, function);
}

}  // namespace horopter::detail
