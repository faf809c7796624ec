#pragma once
/// @file
/// Textures: procedural ones (solid, checker, fractal value noise, random
/// blocks for distinctive posters, bricks) made deterministically from a
/// seed, and photographs read from image files.

#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace horopter::sim {

struct TextureSpec {
  enum class Kind { Solid, Checker, Noise, Blocks, Bricks, Image };
  Kind kind = Kind::Checker;
  Eigen::Vector3f color_a{0.9f, 0.9f, 0.9f};  ///< RGB in [0, 1]
  Eigen::Vector3f color_b{0.1f, 0.1f, 0.1f};
  int size = 256;          ///< square texture side in texels (procedural kinds)
  int cells = 8;           ///< checker / blocks: cells per side; bricks: rows per side
  double scale = 8;        ///< noise: features per side at the coarsest octave
  int octaves = 4;         ///< noise
  std::string path;        ///< image: file (read with cv::imread)
  std::uint64_t seed = 0;  ///< noise / blocks / bricks (the scene seed is mixed in by the scene file reader)
};

/// The texture as an 8-bit RGB image (CV_8UC3, R first). Throws
/// horopter::IoError for an unreadable image file and horopter::InvalidArgument
/// for a bad size.
[[nodiscard]] cv::Mat make_texture(const TextureSpec& spec);

}  // namespace horopter::sim
