#pragma once
/// @file
/// Off-screen OpenGL renderer (Mesa OSMesa, llvmpipe) of a Scene through a
/// PinholeCamera: renders the undistorted image with gl_projection, reads
/// colour and depth, box-filters supersampled renders down, then applies the
/// lens distortion with cv::remap (docs/sim.md, "Rendering").

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "horopter/sim/camera.hpp"
#include "horopter/sim/scene.hpp"

namespace horopter::sim {

struct RenderOptions {
  int supersampling = 1;  ///< s: render at s x s the resolution and box-filter down (anti-aliasing); 1..4
  double near = 0.05;     ///< clip planes in metres
  double far = 200.0;
  /// Mipmap filtering: trilinear (GL_LINEAR_MIPMAP_LINEAR) or, when false,
  /// bilinear within the nearest level (GL_LINEAR_MIPMAP_NEAREST, about 20 %
  /// faster in llvmpipe; with supersampling the level seams are hardly visible).
  bool trilinear = true;
  int anisotropy = 1;     ///< texture anisotropic filtering (1 = off; 8 costs about 5x in llvmpipe)
  /// Silhouettes (View::silhouette_pixels): skip an object's alone pass when
  /// the full render shows that nothing occludes it (every other pixel of its
  /// box lies at or beyond where the pixel's ray leaves its bounding box);
  /// false always draws it alone (the tests compare the two).
  bool silhouette_shortcut = true;
};

/// One rendered view.
struct View {
  cv::Mat image;  ///< CV_8UC3, BGR (cv::imwrite order)
  /// CV_32F camera z in metres (z-depth along the optical axis, not the ray
  /// length); 0 where nothing is seen or where the pixel straddles a depth
  /// discontinuity of more than 1% (see docs/sim.md).
  cv::Mat depth;
  /// CV_8U id image: kBackgroundId, kStaticId or object_id(k) of what each
  /// pixel sees (the majority of a supersampled block; nearest neighbour
  /// through the distortion), from the alpha channel of the render.
  cv::Mat ids;
  /// With silhouettes requested: per scene object, the pixels of its
  /// unoccluded silhouette inside the image (the object drawn alone, same
  /// pipeline as `ids`); empty otherwise.
  std::vector<int> silhouette_pixels;
};

class Renderer {
 public:
  /// Creates the OSMesa context and uploads the scene (textures with mipmaps,
  /// one display list per texture batch). Throws horopter::Error when OSMesa
  /// cannot create a context. One Renderer per thread (OSMesa contexts are
  /// current per thread; render() makes this one current).
  explicit Renderer(const Scene& scene, RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the scene seen by `camera` at pose world_T_cam (camera frame:
  /// OpenCV convention). Deterministic: the same inputs give the same bytes.
  [[nodiscard]] View render(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_cam);
  /// The same with the objects and lights of `state` (one pose per scene
  /// object, else InvalidArgument); with `silhouettes`, every object is also
  /// drawn alone for View::silhouette_pixels (one extra pass per object,
  /// scissored to its projected bounding box). The render() above uses the
  /// scene's state at t = 0 without silhouettes.
  [[nodiscard]] View render(const PinholeCamera& camera, const Eigen::Isometry3d& world_T_cam, const WorldState& state,
                            bool silhouettes = false);

  [[nodiscard]] const RenderOptions& options() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace horopter::sim
