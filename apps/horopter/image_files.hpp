#pragma once
/// @file
/// Which files of a folder the subcommands read as images: one rule for all
/// of them (stereo calibrate, landmarks, landmarks locate, recognize, retina).

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "horopter/error.hpp"

namespace horopter::cli {

/// A regular file, not hidden (no leading '.'), whose extension is one that
/// cv::imread reads here: .png .jpg .jpeg .pgm .ppm .bmp .tif .tiff, any case.
inline bool is_image_file(const std::filesystem::directory_entry& e) {
  const std::string name = e.path().filename().string();
  if (!e.is_regular_file() || name.empty() || name[0] == '.') return false;
  std::string ext = e.path().extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* x : {".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".bmp", ".tif", ".tiff"})
    if (ext == x) return true;
  return false;
}

/// The image files of `dir` (is_image_file), sorted by name. IoError naming
/// `who` when `dir` is not a folder; an empty folder gives an empty list.
inline std::vector<std::filesystem::path> image_files_in(const std::filesystem::path& dir, const std::string& who) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw IoError(who + ": not a folder", dir.string());
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (is_image_file(e)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace horopter::cli
