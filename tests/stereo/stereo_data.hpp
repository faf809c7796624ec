#pragma once
// Test helpers of horopter::stereo: where the real data lives, the
// skip-or-fail rule for missing data, the calibration of the 10 training
// chessboard pairs (computed once), and a small .npz (zip + .npy) reader.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <zlib.h>

#include <opencv2/core.hpp>

#include "horopter/stereo.hpp"

namespace stereo_test {

namespace fs = std::filesystem;

inline fs::path cache(const std::string& rel) { return fs::path(HOROPTER_DATA_CACHE) / "stereo" / rel; }

inline bool ci() {
  const char* c = std::getenv("CI");
  return c && std::string(c) == "true";
}

/// Missing real data: FAIL under CI=true, otherwise SKIP (never pass).
#define STEREO_REQUIRE(path)                                                              \
  do {                                                                                    \
    if (!std::filesystem::exists(path)) {                                                 \
      if (::stereo_test::ci()) FAIL() << "missing test data " << (path)                   \
                                      << " (run scripts/fetch-data.sh)";                  \
      GTEST_SKIP() << "missing test data " << (path) << " (run scripts/fetch-data.sh)";   \
    }                                                                                     \
  } while (0)

inline std::string pair_name(const char* side, int i) {
  char b[32];
  std::snprintf(b, sizeof b, "chessboard/%s%02d.jpg", side, i);
  return b;
}

inline std::vector<int> training_ids() { return {1, 2, 3, 4, 5, 6, 7, 8, 9, 11}; }
inline std::vector<int> held_out_ids() { return {12, 13, 14}; }

/// Calibration from the 10 training pairs, computed once per process.
/// Square size 0.025 m (left_intrinsics.yml of opencv-doc).
inline const horopter::stereo::ChessboardCalibration& training_calibration() {
  static const horopter::stereo::ChessboardCalibration c = [] {
    std::vector<std::pair<fs::path, fs::path>> pairs;
    for (int i : training_ids()) pairs.emplace_back(cache(pair_name("left", i)), cache(pair_name("right", i)));
    horopter::stereo::ChessboardOptions o;
    o.board = {9, 6};
    o.square_size = 0.025;
    return horopter::stereo::calibrate_chessboard(pairs, o);
  }();
  return c;
}

/// Reads the first array of an .npz written by numpy (stored or deflated
/// member, little-endian <f4 or <f8, C order) as CV_32F.
inline cv::Mat read_npz_first_array(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> z((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto u16 = [&](std::size_t o) { return static_cast<unsigned>(z.at(o) | (z.at(o + 1) << 8)); };
  auto u32 = [&](std::size_t o) { return static_cast<std::uint32_t>(u16(o) | (u16(o + 2) << 16)); };
  if (z.size() < 30 || u32(0) != 0x04034b50u) throw std::runtime_error("not a zip file");
  const unsigned flags = u16(6), method = u16(8);
  const std::uint32_t csize = u32(18), usize = u32(22);
  const std::size_t data = 30 + u16(26) + u16(28);
  if (flags & 8u) throw std::runtime_error("zip data descriptor not supported");
  std::vector<unsigned char> npy(usize);
  if (method == 0) {
    std::memcpy(npy.data(), z.data() + data, usize);
  } else if (method == 8) {
    z_stream s{};
    if (inflateInit2(&s, -MAX_WBITS) != Z_OK) throw std::runtime_error("inflateInit2");
    s.next_in = z.data() + data;
    s.avail_in = csize;
    s.next_out = npy.data();
    s.avail_out = usize;
    const int r = inflate(&s, Z_FINISH);
    inflateEnd(&s);
    if (r != Z_STREAM_END) throw std::runtime_error("inflate failed");
  } else {
    throw std::runtime_error("unsupported zip method");
  }
  if (npy.size() < 10 || std::memcmp(npy.data(), "\x93NUMPY", 6) != 0) throw std::runtime_error("not npy");
  const int major = npy[6];
  const std::size_t hlen = major == 1 ? (npy[8] | (npy[9] << 8)) : (npy[8] | (npy[9] << 8) | (npy[10] << 16) | (static_cast<std::size_t>(npy[11]) << 24));
  const std::size_t hstart = major == 1 ? 10 : 12;
  const std::string header(reinterpret_cast<const char*>(npy.data() + hstart), hlen);
  const bool f4 = header.find("'<f4'") != std::string::npos, f8 = header.find("'<f8'") != std::string::npos;
  if ((!f4 && !f8) || header.find("'fortran_order': False") == std::string::npos)
    throw std::runtime_error("unsupported npy header " + header);
  const auto p = header.find("'shape': (");
  int rows = 0, cols = 0;
  if (p == std::string::npos || std::sscanf(header.c_str() + p, "'shape': (%d, %d", &rows, &cols) != 2)
    throw std::runtime_error("unsupported npy shape " + header);
  const unsigned char* body = npy.data() + hstart + hlen;
  cv::Mat m(rows, cols, f4 ? CV_32F : CV_64F);
  const std::size_t bytes = static_cast<std::size_t>(rows) * cols * (f4 ? 4 : 8);
  if (hstart + hlen + bytes > npy.size()) throw std::runtime_error("npy truncated");
  std::memcpy(m.data, body, bytes);
  if (f8) m.convertTo(m, CV_32F);
  return m;
}

}  // namespace stereo_test
