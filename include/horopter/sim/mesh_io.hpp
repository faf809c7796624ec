#pragma once
/// @file
/// Triangle meshes read from PLY (ascii, binary_little_endian, binary_big_endian)
/// and OFF (ascii) files: vertex positions and polygon faces (fan-triangulated).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace horopter::sim {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<int, 3>> faces;
};

/// Reads .ply or .off (by extension, case-insensitive). Throws horopter::IoError
/// for a missing file, an unknown format, a truncated file or a face index out of range.
[[nodiscard]] TriangleMesh load_mesh(const std::string& path);
[[nodiscard]] TriangleMesh load_ply(const std::string& path);
[[nodiscard]] TriangleMesh load_off(const std::string& path);

}  // namespace horopter::sim
