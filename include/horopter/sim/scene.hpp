#pragma once
/// @file
/// The static scene: textured triangles in world coordinates (z up) built from
/// quads, boxes, cylinders, spheres, staircases and triangle meshes, plus the
/// landmark posters whose image boxes the simulator reports.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/sim/mesh_io.hpp"
#include "horopter/sim/texture.hpp"

namespace horopter::sim {

struct Material {
  int texture = -1;                            ///< index into Scene::textures(), -1 = untextured
  Eigen::Vector3f color{1.f, 1.f, 1.f};        ///< RGB multiplier of the texture
  double tile = 0;  ///< metres per texture repeat; 0 = the texture spans the face once
};

/// One vertex as the renderer draws it: position (world), texture coordinate,
/// colour with the (baked, two-sided Lambert) shading.
struct Vertex {
  float x, y, z, u, v, r, g, b;
};

/// Triangles of one texture.
struct Batch {
  int texture = -1;
  std::vector<Vertex> vertices;  ///< 3 per triangle
};

/// A planar quad that serves as a landmark (poster). Corners c0..c3 go around
/// the quad; the texture's top-left is at c0, top-right at c1.
struct Landmark {
  std::string name;
  std::array<Eigen::Vector3d, 4> corners;
};

struct Lighting {
  Eigen::Vector3d direction{0.3, 0.2, 1.0};  ///< towards the light (world), normalised on use
  double ambient = 0.55;
  double diffuse = 0.45;
};

class Scene {
 public:
  int add_texture(const TextureSpec& spec);  ///< generates it now; returns its index
  int add_texture(const cv::Mat& rgb);       ///< an 8-bit RGB image (CV_8UC3, R first); returns its index
  /// Quad with corners c0..c3 (in order around it). With tile > 0 the texture
  /// coordinates are metres along c0->c1 and c0->c3 divided by tile.
  void add_quad(const std::array<Eigen::Vector3d, 4>& c, const Material& m);
  /// Axis-aligned box of the given size centred at the origin of world_T_box.
  void add_box(const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& size, const Material& m);
  /// Cylinder along the local z axis from z = 0 to height, with caps.
  void add_cylinder(const Eigen::Isometry3d& world_T_obj, double radius, double height, int segments,
                    const Material& m);
  void add_sphere(const Eigen::Isometry3d& world_T_obj, double radius, int segments, const Material& m);
  /// Flat-shaded mesh, vertices scaled by scale then moved by world_T_obj;
  /// texture coordinates by planar projection (x, z)/tile in the object frame.
  void add_mesh(const TriangleMesh& mesh, const Eigen::Isometry3d& world_T_obj, double scale, const Material& m);
  /// Staircase of `steps` boxes rising along the local +x axis (run, rise,
  /// width along y), local z up, first step starting at the local origin.
  void add_stairs(const Eigen::Isometry3d& world_T_obj, int steps, double run, double rise, double width,
                  const Material& m);
  /// A poster: a quad (texture spanning it once) that is also a landmark.
  void add_landmark(const Landmark& l, const Material& m);

  [[nodiscard]] const std::vector<cv::Mat>& textures() const noexcept { return textures_; }
  [[nodiscard]] const std::vector<Batch>& batches() const noexcept { return batches_; }
  [[nodiscard]] const std::vector<Landmark>& landmarks() const noexcept { return landmarks_; }
  [[nodiscard]] std::size_t triangle_count() const noexcept;

  /// Baked into the vertex colours when geometry is added: set it first.
  Lighting lighting;
  Eigen::Vector3f background{0.5f, 0.6f, 0.7f};  ///< RGB of pixels that see nothing

 private:
  void triangle(const Material& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector2d& ta, const Eigen::Vector2d& tb, const Eigen::Vector2d& tc);
  Batch& batch(int texture);
  std::vector<cv::Mat> textures_;
  std::vector<Batch> batches_;
  std::vector<Landmark> landmarks_;
};

}  // namespace horopter::sim
