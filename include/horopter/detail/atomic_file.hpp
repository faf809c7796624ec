#pragma once
/// @file
/// Writing a file so that it is either complete or absent (docs/architecture.md, Errors:
/// bad input or a failed write loses nothing and leaves no partial output):
/// the content goes to a temporary file in the same folder, which is renamed
/// over the destination only once it was written completely. Every module
/// that writes files uses this (header-only, standard library only; ships
/// with the core next to horopter/error.hpp).

#include "horopter/error.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace horopter::detail {

/// ".<stem>.tmp<ext>" next to `path`: hidden, in the same folder (so the
/// rename stays on one file system), with the extension last because
/// cv::FileStorage and cv::imwrite choose the format from it.
inline std::filesystem::path temporary_path(const std::filesystem::path& path) {
  // Appended piece by piece: g++ 12 reports a false -Wrestrict for "." + std::string
  // (GCC bug 105329).
  std::string name(1, '.');
  name += path.stem().string();
  name += ".tmp";
  name += path.extension().string();
  return path.parent_path() / name;
}

/// Calls `write(tmp)`, which creates and fills the temporary file and returns
/// true on success, then renames it to `path`. If `write` returns false or
/// throws, or the rename fails, the temporary file is removed and a file
/// already at `path` is left as it was; exceptions from `write` propagate
/// unchanged, the other failures throw IoError naming `path`.
template <class Write>
void write_atomically(const std::filesystem::path& path, Write&& write) {
  const std::filesystem::path tmp = temporary_path(path);
  std::error_code ec;
  bool ok = false;
  try {
    ok = std::forward<Write>(write)(tmp);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw IoError("write_atomically: cannot write the file", path.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw IoError("write_atomically: cannot move the temporary file into place", path.string(), why);
  }
}

/// write_atomically() through a std::ofstream: `fill(os)` writes the content;
/// the stream's state after a flush decides success.
template <class Fill>
void write_stream_atomically(const std::filesystem::path& path, Fill&& fill, bool binary = false) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream os(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!os) return false;
    std::forward<Fill>(fill)(os);
    os.flush();
    return static_cast<bool>(os);
  });
}

}  // namespace horopter::detail
