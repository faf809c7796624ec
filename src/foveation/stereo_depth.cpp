#include "horopter/foveation/stereo_depth.hpp"

#include <string>

#include "horopter/camera/convert.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/error.hpp"
#include "horopter/foveation/wide_narrow.hpp"
#include "horopter/stereo/triangulation.hpp"

namespace horopter::foveation {

namespace {

std::string pixel_text(const Eigen::Vector2d& uv) {
  return "(" + detail::number_text(uv.x()) + ", " + detail::number_text(uv.y()) + ")";
}

/// P = K [R | t] of camera i, mapping head coordinates to its ideal pixels.
Eigen::Matrix<double, 3, 4> projection_from_head(const camera::Rigd& rig, std::size_t i) {
  const cga::Motord camera_T_head = rig.camera(i).head_T_camera.inverse();
  Eigen::Matrix<double, 3, 4> Rt;
  Rt.leftCols<3>() = camera::rotation_matrix(camera_T_head);
  Rt.col(3) = cga::to_eigen(camera_T_head.translation());
  return rig.camera(i).model.K() * Rt;
}

Eigen::Vector2d ideal_pixel(const camera::Rigd& rig, std::size_t i, const Eigen::Vector2d& uv, const std::string& where) {
  if (!uv.allFinite()) throw InvalidArgument(where + ": pixel is not finite", {}, rig.camera(i).name);
  const auto ideal = rig.camera(i).model.undistort_pixel(uv);
  if (!ideal)
    throw InvalidArgument(where + ": pixel has no ray in camera '" + rig.camera(i).name + "' (beyond its distortion's fold)",
                          {}, pixel_text(uv));
  return *ideal;
}

}  // namespace

WideStereoPoint triangulate_wide(const camera::Rigd& rig, std::size_t wide_left, std::size_t wide_right,
                                 const Eigen::Vector2d& uv_left, const Eigen::Vector2d& uv_right, double sigma_px) {
  const std::string where = "foveation::triangulate_wide";
  if (rig.camera(wide_left).eye != camera::Eye::Left || rig.camera(wide_right).eye != camera::Eye::Right)
    throw InvalidArgument(where + ": need a camera of the left eye and one of the right eye", {},
                          rig.camera(wide_left).name + ", " + rig.camera(wide_right).name);
  const Eigen::Vector2d xl = ideal_pixel(rig, wide_left, uv_left, where);
  const Eigen::Vector2d xr = ideal_pixel(rig, wide_right, uv_right, where);
  const auto p = stereo::triangulate_dlt(projection_from_head(rig, wide_left), projection_from_head(rig, wide_right), xl,
                                         xr, sigma_px);
  if (!p)
    throw InvalidArgument(where + ": the rays of the wide pair do not meet (parallel): the point is not seen from two "
                                  "directions",
                          {}, pixel_text(uv_left) + " " + pixel_text(uv_right));
  for (const std::size_t i : {wide_left, wide_right}) {
    const cga::Vec3<double> Xc = rig.camera(i).head_T_camera.inverse().transform(cga::to_vec3(p->X));
    if (!(Xc.z > 0))
      throw InvalidArgument(where + ": the triangulated point is behind wide camera '" + rig.camera(i).name + "'", {},
                            "depth " + detail::number_text(Xc.z));
  }
  return {p->X, p->cov};
}

double narrow_depth(const camera::Rigd& rig, std::size_t wide, std::size_t narrow, const Eigen::Vector3d& head_point) {
  const std::string where = "foveation::narrow_depth";
  if (rig.camera(wide).eye != rig.camera(narrow).eye)
    throw InvalidArgument(where + ": the wide and the narrow camera are on different eyes", {},
                          rig.camera(wide).name + ", " + rig.camera(narrow).name);
  const auto xf = WideFromNarrow<double>::from_rig(rig, wide, narrow);
  const Eigen::Vector3d M_w =
      cga::to_eigen(rig.camera(wide).head_T_camera.inverse().transform(cga::to_vec3(head_point)));
  const double Z = xf.narrow_depth(M_w);  // e3·(Rᵀ M_w + t)
  if (!(Z > 0))
    throw InvalidArgument(where + ": the object is behind narrow camera '" + rig.camera(narrow).name + "' (Z <= 0)",
                          {}, detail::number_text(Z));
  return Z;
}

double narrow_depth_from_stereo(const camera::Rigd& rig, std::size_t wide_left, std::size_t wide_right,
                                const Eigen::Vector2d& uv_left, const Eigen::Vector2d& uv_right, std::size_t wide,
                                std::size_t narrow) {
  if (wide != wide_left && wide != wide_right)
    throw InvalidArgument("foveation::narrow_depth_from_stereo: `wide` must be one of the two wide cameras", {},
                          rig.camera(wide).name);
  return narrow_depth(rig, wide, narrow, triangulate_wide(rig, wide_left, wide_right, uv_left, uv_right).head_point);
}

}  // namespace horopter::foveation
