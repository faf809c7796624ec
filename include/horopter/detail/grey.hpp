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

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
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

/// The image-size budget of every image file the project reads: at most
/// 2^26 pixels (8192 x 8192; a 20000 x 20000 PNG would decode to 1.2 GB of
/// BGR). OpenCV's own limit (OPENCV_IO_MAX_IMAGE_PIXELS) is 2^30 by default.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t{1} << 26;

/// Width and height from the header of a PNG (IHDR), JPEG (the first SOFn
/// segment) or binary/ASCII PNM (P1-P6) file, read with a few bytes and
/// without decoding; nullopt for another format or an unreadable header
/// (the decoder then reports it).
inline std::optional<std::array<std::uint64_t, 2>> image_header_size(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  auto byte = [&]() -> int { const int c = in.get(); return c == std::char_traits<char>::eof() ? -1 : c; };
  auto be = [&](int n) -> std::optional<std::uint64_t> {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) {
      const int c = byte();
      if (c < 0) return std::nullopt;
      v = (v << 8) | static_cast<std::uint64_t>(c);
    }
    return v;
  };
  const int b0 = byte(), b1 = byte();
  if (b0 == 0x89 && b1 == 'P') {  // PNG: signature (8), IHDR length (4), "IHDR", width, height
    char rest[14];
    if (!in.read(rest, sizeof rest) || std::string(rest, 2) != "NG" || std::string(rest + 10, 4) != "IHDR") return std::nullopt;
    const auto w = be(4), h = be(4);
    if (!w || !h) return std::nullopt;
    return std::array<std::uint64_t, 2>{*w, *h};
  }
  if (b0 == 0xFF && b1 == 0xD8) {  // JPEG: segments up to the first start-of-frame
    for (int guard = 0; guard < 10000; ++guard) {
      int m = byte();
      if (m != 0xFF) return std::nullopt;
      while (m == 0xFF) m = byte();  // fill bytes
      if (m < 0) return std::nullopt;
      if (m == 0x01 || (m >= 0xD0 && m <= 0xD9)) continue;  // markers without a length
      const auto len = be(2);
      if (!len || *len < 2) return std::nullopt;
      const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
      if (sof) {
        if (byte() < 0) return std::nullopt;  // sample precision
        const auto h = be(2), w = be(2);
        if (!w || !h) return std::nullopt;
        return std::array<std::uint64_t, 2>{*w, *h};
      }
      in.seekg(static_cast<std::streamoff>(*len - 2), std::ios::cur);
      if (!in) return std::nullopt;
    }
    return std::nullopt;
  }
  if (b0 == 'P' && b1 >= '1' && b1 <= '6') {  // PNM: whitespace and # comments, width, height
    std::uint64_t v[2] = {0, 0};
    for (auto& x : v) {
      int c = byte();
      while (c == '#' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        if (c == '#')
          while (c >= 0 && c != '\n') c = byte();
        c = byte();
      }
      if (c < '0' || c > '9') return std::nullopt;
      for (int digits = 0; c >= '0' && c <= '9'; c = byte())
        if (++digits > 12) return std::nullopt;
        else x = 10 * x + static_cast<std::uint64_t>(c - '0');
    }
    return std::array<std::uint64_t, 2>{v[0], v[1]};
  }
  return std::nullopt;
}

/// Refuses an image file whose header states more than kMaxImagePixels
/// pixels, before it is decoded; `function` names the caller.
/// @throws IoError naming the file and its size WxH.
inline void check_image_budget(const std::filesystem::path& file, const std::string& function) {
  const auto size = image_header_size(file);
  if (size && (*size)[0] * (*size)[1] > kMaxImagePixels)
    throw IoError(function + ": the image is larger than the budget of 2^26 pixels (8192 x 8192)", file.string(),
                  std::to_string((*size)[0]) + "x" + std::to_string((*size)[1]));
}

/// cv::imread(file, flags) within the image-size budget: check_image_budget()
/// first, then the decoded size as well (for formats whose header is not read).
/// @throws IoError a missing, too large or undecodable file.
inline cv::Mat read_image_file(const std::filesystem::path& file, int flags, const std::string& function) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw IoError(function + ": the image file does not exist", file.string());
  check_image_budget(file, function);
  cv::Mat m = cv::imread(file.string(), flags);
  if (m.empty()) throw IoError(function + ": the image file cannot be decoded", file.string());
  if (static_cast<std::uint64_t>(m.total()) > kMaxImagePixels)
    throw IoError(function + ": the image is larger than the budget of 2^26 pixels (8192 x 8192)", file.string(),
                  std::to_string(m.cols) + "x" + std::to_string(m.rows));
  return m;
}

/// An image file as 8-bit grey: decoded as 8-bit BGR (a grey file is
/// replicated) within the image-size budget (read_image_file), then to_grey().
/// @throws IoError a missing, too large or undecodable file.
inline cv::Mat read_grey(const std::filesystem::path& file, const std::string& function) {
  const cv::Mat bgr = read_image_file(file, cv::IMREAD_COLOR, function);
  return to_grey(bgr, function);
}

}  // namespace horopter::detail
