#pragma once
/// @file
/// The check every file goes through before cv::FileStorage parses it (the
/// stereo calibration and cascade readers): OpenCV's YAML/XML/JSON parsers
/// (Debian's OpenCV 4.6) crash with SIGSEGV, or throw std::length_error, on
/// some files with NUL bytes (found by fuzzing: docs/fuzzing.md). Those
/// formats are text, which never holds a NUL byte, so such a file is refused
/// before OpenCV sees it.
/// Internal: included by compiled sources, not by installed headers, and not installed.

#include "horopter/error.hpp"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace horopter::detail {

/// @throws IoError "<function>: the file is not text (a NUL byte at offset N)"
///         naming the file; a file that cannot be read is left to the parser.
inline void check_storage_text(const std::filesystem::path& file, const std::string& function) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  std::size_t offset = 0;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it, ++offset)
    if (*it == '\0')
      throw IoError(function + ": the file is not text (a NUL byte at offset " + std::to_string(offset) + ")",
                    file.string());
}

}  // namespace horopter::detail
