#pragma once
/// @file
/// The sim's camera is the shared camera model (camera::PinholeCamera:
/// pinhole with skew γ and OpenCV's distortion k1 k2 p1 p2 k3, OpenCV's pixel
/// convention), and the OpenGL projection matrix that renders exactly that
/// camera's undistorted image in OpenCV's pixel convention (docs/sim.md,
/// "Pixel convention").

#include <Eigen/Core>

#include "horopter/camera/pinhole.hpp"

namespace horopter::sim {

/// Camera frame: OpenCV convention (x right, y down, z forward along the
/// optical axis). Pixel (0,0) has its centre at image coordinates (0,0).
using PinholeCamera = camera::PinholeCamerad;

/// The default camera of a scene: 640 x 480, fx = fy = 500, principal point at
/// the image centre (319.5, 239.5), no skew, no distortion.
[[nodiscard]] PinholeCamera default_camera();

/// The OpenGL projection matrix (column-vector convention, as glLoadMatrix
/// takes it after transposition to column-major) that maps camera coordinates
/// (OpenCV frame, z forward) to clip coordinates such that
///  - window x = u + 1/2 and window y = v + 1/2, where (u, v) is the pixel of
///    the camera's undistorted pinhole model A = [fx γ cx; 0 fy cy; 0 0 1]
///    (the skew γ included: it is linear, like the rest of A). OpenGL samples
///    pixel i at window coordinate i + 1/2 (the half-pixel offset), so row v
///    of the buffer glReadPixels returns is image row v (no vertical flip);
///  - window depth d = (A + B/z + 1)/2 with A = (f+n)/(f-n), B = -2fn/(f-n).
/// The viewport is the camera's width x height. Handedness flips (image y
/// down), so front faces are clockwise; the renderer does not cull. The
/// distortion is not part of it (the renderer remaps afterwards).
[[nodiscard]] Eigen::Matrix4d gl_projection(const PinholeCamera& camera, double near, double far);

/// Inverse of the depth mapping of gl_projection: camera z (metres) of a window depth d in [0, 1].
[[nodiscard]] double linearise_depth(double d, double near, double far) noexcept;

}  // namespace horopter::sim
