#pragma once
/// @file
/// Lights of the scene: an ambient term and directional or point lights whose
/// direction (or position) and intensity may follow keyframes. Shading is
/// one-sided Lambert evaluated every frame by the renderer
/// (docs/sim.md, "Lighting"):
///   I = a * min(1, ambient + sum_i intensity_i * att_i * max(0, n . l_i)) * texture,
/// a the material colour, n the outward face normal, l_i the unit vector
/// towards light i (a point light: from the surface point, att_i =
/// 1 / (c0 + c1 d + c2 d^2) at distance d; a directional light: att_i = 1).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "horopter/camera/sequence_files.hpp"
#include "horopter/sim/detail/interpolate.hpp"

namespace horopter::sim {

/// One keyframe of a light: `vector` is the direction towards the light
/// (directional; normalised on use) or the position (point; world).
struct LightKey {
  double t = 0;
  Eigen::Vector3d vector{0.3, 0.2, 1.0};
  double intensity = 0.45;
};

struct Light {
  using Kind = camera::LightKind;  ///< Directional or Point (the type of lights.csv's kind column)
  Kind kind = Kind::Directional;
  std::vector<LightKey> keys{LightKey{}};  ///< at least one; strictly increasing t
  Interpolation interpolation = Interpolation::Linear;
  Eigen::Vector3d attenuation{1, 0, 0};  ///< point lights: c0, c1, c2
};

/// A light at one instant.
struct LightState {
  Light::Kind kind = Light::Kind::Directional;
  Eigen::Vector3d vector{0.3, 0.2, 1.0};  ///< unit direction towards the light, or the position
  double intensity = 0.45;
  Eigen::Vector3d attenuation{1, 0, 0};
};

struct Lighting {
  double ambient = 0.55;
  /// The default light when `lights` is empty: directional, towards
  /// `direction`, intensity `diffuse` (the scene file's short form).
  Eigen::Vector3d direction{0.3, 0.2, 1.0};
  double diffuse = 0.45;
  std::vector<Light> lights;  ///< at most 8 (OpenGL's fixed-function lights)

  /// The lights at time t (the default light when `lights` is empty).
  /// Throws InvalidArgument for a light without keys or with a zero direction.
  [[nodiscard]] std::vector<LightState> at(double t) const;
};

}  // namespace horopter::sim
