#pragma once
/// @file
/// The check every file goes through before cv::FileStorage parses it (the
/// stereo calibration and cascade readers): OpenCV's YAML/XML/JSON parsers
/// (Debian's OpenCV 4.6) crash with SIGSEGV, or throw std::length_error, on
/// some files with NUL bytes (found by fuzzing: docs/fuzzing.md). Those
/// formats are text, which never holds a NUL byte, so such a file is refused
/// before OpenCV sees it; so is a YAML file with a line OpenCV's parser
/// loops on (below).
/// Internal: included by compiled sources, not by installed headers, and not installed.

#include "horopter/error.hpp"

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace horopter::detail {

/// Also, in a file that is not XML or JSON (its first non-blank byte is not
/// '<' or '{'): a line that starts with "---" followed by a character other
/// than blank space. OpenCV 4.6's YAML parser loops forever on two such lines
/// ("%YAML:1.0\n----x\n----y\n", found by fuzzing); a YAML document marker is
/// "---" followed by a blank or the end of the line, and no file OpenCV or
/// Horopter writes has another line starting with "---".
/// @throws IoError "<function>: the file is not text (a NUL byte at offset N)"
///         or "<function>: a line starts with --- but is not a YAML document
///         marker (line N)", naming the file; a file that cannot be read is
///         left to the parser.
inline void check_storage_text(const std::filesystem::path& file, const std::string& function) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw IoError(function + ": the file is not text (a NUL byte at offset " + std::to_string(nul) + ")",
                  file.string());
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] == '<' || text[first] == '{') return;
  std::size_t line = 1;
  for (std::size_t at = 0; at < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    if (end - at > 3 && text.compare(at, 3, "---") == 0) {
      const char c = text[at + 3];
      if (c != ' ' && c != '\t' && c != '\r')
        throw IoError(function + ": a line starts with --- but is not a YAML document marker (line " +
                          std::to_string(line) + ")",
                      file.string());
    }
    at = end + 1;
  }
}

}  // namespace horopter::detail
