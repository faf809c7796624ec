#pragma once
/// @file
/// The scene: textured triangles built from quads, boxes, cylinders, spheres,
/// staircases and triangle meshes, the landmark posters whose image boxes the
/// simulator reports, the lights, and the objects that move: geometry added
/// between begin_object() and end_object() is in that object's frame and
/// moves with its ObjectMotion; the rest is the static world (world frame, z up).

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "horopter/sim/lighting.hpp"
#include "horopter/sim/mesh_io.hpp"
#include "horopter/sim/motion.hpp"
#include "horopter/sim/texture.hpp"

namespace horopter::sim {

struct Material {
  int texture = -1;                            ///< index into Scene::textures(), -1 = untextured
  Eigen::Vector3f color{1.f, 1.f, 1.f};        ///< RGB multiplier of the texture
  double tile = 0;  ///< metres per texture repeat; 0 = the texture spans the face once
};

/// One vertex as the renderer draws it: position (world, or the frame of its
/// object), texture coordinate, the outward normal of its face (flat
/// shading; the renderer lights it one-sided every frame), material colour.
struct Vertex {
  float x, y, z, u, v, nx, ny, nz, r, g, b;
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
  std::array<Eigen::Vector3d, 4> corners;  ///< world, or the frame of `object`
  int object = -1;                         ///< index into Scene::objects(), -1 = static
};

/// An object that moves (or is tracked): its geometry in its own frame.
struct SceneObject {
  std::string name;
  ObjectMotion motion;
  std::vector<Batch> batches;
  Eigen::AlignedBox3d bounds;  ///< of its vertices, object frame
};

/// Id of the pixels of the renderer's id image (View::ids): 0 = background,
/// 1 = static world, object k = k + 2.
inline constexpr int kBackgroundId = 0;
inline constexpr int kStaticId = 1;
[[nodiscard]] constexpr int object_id(int object) noexcept { return object + 2; }
inline constexpr int kMaxObjects = 253;

/// The moving parts at one instant.
struct WorldState {
  double t = 0;
  std::vector<Eigen::Isometry3d> world_T_object;  ///< one per Scene::objects()
  std::vector<LightState> lights;
};

class Scene {
 public:
  int add_texture(const TextureSpec& spec);  ///< generates it now; returns its index
  int add_texture(const cv::Mat& rgb);       ///< an 8-bit RGB image (CV_8UC3, R first); returns its index
  /// Quad with corners c0..c3 (in order around it). With tile > 0 the texture
  /// coordinates are metres along c0->c1 and c0->c3 divided by tile. Its
  /// front (lit) side is the one from which c0 is top-left, c1 top-right and
  /// c3 bottom-left: normal (c3 - c0) x (c1 - c0).
  void add_quad(const std::array<Eigen::Vector3d, 4>& c, const Material& m);
  /// Axis-aligned box of the given size centred at the origin of world_T_box.
  void add_box(const Eigen::Isometry3d& world_T_box, const Eigen::Vector3d& size, const Material& m);
  /// Cylinder along the local z axis from z = 0 to height, with caps.
  void add_cylinder(const Eigen::Isometry3d& world_T_obj, double radius, double height, int segments,
                    const Material& m);
  void add_sphere(const Eigen::Isometry3d& world_T_obj, double radius, int segments, const Material& m);
  /// Flat-shaded mesh, vertices scaled by scale then moved by world_T_obj;
  /// texture coordinates by planar projection (x, z)/tile in the object frame.
  /// Faces are counter-clockwise seen from outside (PLY/OFF convention).
  void add_mesh(const TriangleMesh& mesh, const Eigen::Isometry3d& world_T_obj, double scale, const Material& m);
  /// Staircase of `steps` boxes rising along the local +x axis (run, rise,
  /// width along y), local z up, first step starting at the local origin.
  void add_stairs(const Eigen::Isometry3d& world_T_obj, int steps, double run, double rise, double width,
                  const Material& m);
  /// A poster: a quad (texture spanning it once) that is also a landmark.
  void add_landmark(const Landmark& l, const Material& m);

  /// Geometry (and posters) added from now until end_object() belong to a new
  /// object named `name`, given in its own frame, placed by `motion`. Returns
  /// its index. Throws InvalidArgument when an object is already open, the
  /// name repeats or there would be more than kMaxObjects.
  /// Positions (and normals) of the geometry are mapped by object_T_input
  /// first (e.g. the inverse of a placement the geometry is built at).
  int begin_object(const std::string& name, ObjectMotion motion,
                   const Eigen::Isometry3d& object_T_input = Eigen::Isometry3d::Identity());
  void end_object();

  /// Object poses and lights at time t.
  [[nodiscard]] WorldState state(double t) const;

  [[nodiscard]] const std::vector<cv::Mat>& textures() const noexcept { return textures_; }
  [[nodiscard]] const std::vector<Batch>& batches() const noexcept { return batches_; }
  [[nodiscard]] const std::vector<Landmark>& landmarks() const noexcept { return landmarks_; }
  [[nodiscard]] const std::vector<SceneObject>& objects() const noexcept { return objects_; }
  [[nodiscard]] std::size_t triangle_count() const noexcept;  ///< static world and objects

  /// Evaluated per frame by the renderer (may be changed at any time).
  Lighting lighting;
  Eigen::Vector3f background{0.5f, 0.6f, 0.7f};  ///< RGB of pixels that see nothing

 private:
  // `outward` is any vector on the visible (lit) side of the face: the normal is flipped to agree with it.
  void triangle(const Material& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector2d& ta, const Eigen::Vector2d& tb, const Eigen::Vector2d& tc,
                const Eigen::Vector3d& outward);
  void add_quad(const std::array<Eigen::Vector3d, 4>& c, const Material& m, const Eigen::Vector3d& outward);
  Batch& batch(int texture);
  std::vector<SceneObject> objects_;
  int open_ = -1;
  Eigen::Isometry3d input_ = Eigen::Isometry3d::Identity();
  std::vector<cv::Mat> textures_;
  std::vector<Batch> batches_;
  std::vector<Landmark> landmarks_;
};

}  // namespace horopter::sim
