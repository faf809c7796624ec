#pragma once
/// @file
/// The wide/narrow camera geometry of Ude & Asfour (2008), Sec. 2, Eqs. 1–8,
/// on the shared camera model (camera::PinholeCamera: α β γ x0 y0 and
/// OpenCV's distortion).
///
/// Each eye carries a wide-angle camera and a narrow-angle ("foveal") camera
/// rigidly attached to it. An object is centred in the narrow view (it
/// projects onto the narrow principal point) exactly when it lies on the
/// narrow optical axis; the wide-view pixel where such a point appears
/// depends on its distance, and the gaze controller drives the object's
/// wide-view image to that pixel (the wide view keeps the object in sight
/// when the narrow one would lose it).
///
/// Frames: camera frames are OpenCV's (x right, y down, z forward). M_n and
/// M_w are one point in the narrow and the wide camera frame. Eq. 2:
///
///     M_w = R (M_n − t),
///
/// R rotates narrow coordinates into wide ones (its rows r1 r2 r3 are the
/// wide basis vectors in narrow coordinates) and t is the wide optical
/// centre in narrow coordinates. As a Motor this is wide_T_narrow with
/// rotation R and translation −R t (WideFromNarrow::wide_T_narrow()).
///
/// Errors (horopter::InvalidArgument, message "foveation::<function>: what
/// (value)"): a depth Z that is not finite and > 0; a point on the narrow
/// axis in the wide camera's focal plane (the zero denominator
/// r3·t − r33 Z = 0 of Eqs. 7–8); a point behind the wide camera (the
/// denominator's sign); a non-rigid transform; a wide/narrow pair whose
/// views do not overlap over the working depth range (WideNarrowPair).

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Core>

#include "horopter/camera/convert.hpp"
#include "horopter/camera/head_frame.hpp"
#include "horopter/camera/pinhole.hpp"
#include "horopter/camera/rig.hpp"
#include "horopter/cga/eigen.hpp"
#include "horopter/cga/motor.hpp"
#include "horopter/error.hpp"

namespace horopter::foveation {

namespace detail {
template <class T>
std::string number_text(T v) {
  std::ostringstream s;
  s.precision(std::numeric_limits<T>::digits10 + 1);
  s << v;
  return s.str();
}
/// Z finite and > 0, else InvalidArgument from `where`.
template <class T>
void check_narrow_depth(T Z, const std::string& where) {
  if (!(std::isfinite(Z) && Z > T(0)))
    throw InvalidArgument(where + ": the narrow-camera depth Z must be finite and > 0 (the object must be in front "
                                  "of the narrow camera)",
                          {}, number_text(Z));
}
}  // namespace detail

/// Eq. 2 as a type: M_w = R (M_n − t). Invariant: R is a rotation, both finite.
template <class T = double>
struct WideFromNarrow {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  Matrix3 R = Matrix3::Identity();  ///< narrow → wide rotation; rows r1 r2 r3
  Vector3 t = Vector3::Zero();      ///< wide optical centre in narrow coordinates

  /// From R and t of Eq. 2 (R checked to be a rotation; InvalidArgument otherwise).
  static WideFromNarrow from_rt(const Matrix3& R, const Vector3& t) {
    (void)camera::detail::checked_motor(R, t, "foveation::WideFromNarrow::from_rt");  // R a rotation, t finite
    return WideFromNarrow{R, t};
  }
  /// From the Motor wide_T_narrow (narrow coordinates → wide coordinates):
  /// M_w = R_wn M_n + t_wn = R_wn (M_n − t) with t = −R_wnᵀ t_wn.
  static WideFromNarrow from_motor(const cga::Motor<T>& wide_T_narrow) {
    camera::detail::check_rigid(wide_T_narrow, "foveation::WideFromNarrow::from_motor", "wide_T_narrow");
    const Matrix3 Rm = camera::rotation_matrix(wide_T_narrow);
    const Vector3 twn = cga::to_eigen(wide_T_narrow.translation());
    return WideFromNarrow{Rm, Vector3(-Rm.transpose() * twn)};
  }
  /// From two cameras of a rig (usually the wide and the narrow camera of one eye).
  static WideFromNarrow from_rig(const camera::Rig<T>& rig, std::size_t wide, std::size_t narrow) {
    return from_motor(rig.camera_T_camera(wide, narrow));
  }
  [[nodiscard]] cga::Motor<T> wide_T_narrow() const {
    return camera::motor_from_rotation<T>(R, Vector3(-R * t));
  }

  /// Eq. 2: M_w = R (M_n − t).
  [[nodiscard]] Vector3 wide_from_narrow(const Vector3& M_n) const { return R * (M_n - t); }
  /// The inverse: M_n = Rᵀ M_w + t.
  [[nodiscard]] Vector3 narrow_from_wide(const Vector3& M_w) const { return R.transpose() * M_w + t; }
  /// The narrow-camera depth of a point given in wide coordinates: Z = e3·(Rᵀ M_w + t).
  [[nodiscard]] T narrow_depth(const Vector3& M_w) const { return R.col(2).dot(M_w) + t.z(); }
  /// Depth in the wide camera of the point at narrow depth Z on the narrow
  /// optical axis: r3·(Z e3 − t) = r33 Z − r3·t (minus the denominator of Eqs. 7–8).
  [[nodiscard]] T wide_depth_on_axis(T Z) const { return R(2, 2) * Z - R.row(2).dot(t); }
};

/// The ideal (undistorted) wide-view pixel of the point at narrow depth Z on
/// the narrow optical axis: Eqs. 7–8 generalised to a principal point
/// (x0, y0) ≠ 0 and skew γ. The narrow camera's intrinsics do not enter
/// (its optical axis is the ray through its principal point, whatever α, β,
/// γ and the distortion, which vanishes on the axis).
///
/// Derivation. On the narrow axis X = Y = 0 (Eqs. 3–4 with x_n = x0n,
/// y_n = y0n and Z > 0), so M_n = Z e3 and Eq. 2 gives
///     M_w = R (Z e3 − t),   r_i·(M_n − t) = r_i3 Z − r_i·t.
/// Eq. 1 for the wide camera, without dropping its principal point:
///     x_w = [α_w r1·(M_n − t) + γ_w r2·(M_n − t)] / r3·(M_n − t) + x0_w,
///     y_w =  β_w r2·(M_n − t)                     / r3·(M_n − t) + y0_w,
/// and inserting r_i·(M_n − t) = r_i3 Z − r_i·t, with numerator and
/// denominator multiplied by −1 to match the paper's form,
///     x_w = [α_w r1·t + γ_w r2·t − (α_w r13 + γ_w r23) Z] / (r3·t − r33 Z) + x0_w   (7')
///     y_w = [β_w r2·t − β_w r23 Z]                       / (r3·t − r33 Z) + y0_w   (8')
/// With x0_w = y0_w = 0 these are Eqs. 7–8. The denominator is minus the
/// point's depth in the wide camera: zero puts the point in the wide
/// camera's focal plane (no image), positive behind the wide camera.
///
/// Throws InvalidArgument for Z not finite and > 0, a zero denominator
/// (|r3·t − r33 Z| ≤ 64 ε (Z + |t|)), or a point behind the wide camera.
template <class T>
[[nodiscard]] Eigen::Matrix<T, 2, 1> ideal_wide_position(const camera::Intrinsics<T>& wide,
                                                         const WideFromNarrow<T>& xf, T Z) {
  const std::string where = "foveation::ideal_wide_position";
  detail::check_narrow_depth(Z, where);
  const auto& R = xf.R;
  const auto& t = xf.t;
  const T r1t = R.row(0).dot(t), r2t = R.row(1).dot(t), r3t = R.row(2).dot(t);
  const T den = r3t - R(2, 2) * Z;  // = −(depth in the wide camera)
  const T tol = T(64) * std::numeric_limits<T>::epsilon() * (Z + t.norm());
  if (!(std::abs(den) > tol))
    throw InvalidArgument(where + ": zero denominator r3·t − r33 Z = 0: the point on the narrow axis lies in the "
                                  "wide camera's focal plane and has no wide image",
                          {}, "Z = " + detail::number_text(Z) + ", r3·t − r33 Z = " + detail::number_text(den));
  if (den > T(0))
    throw InvalidArgument(where + ": the point on the narrow axis is behind the wide camera (r3·t − r33 Z > 0)", {},
                          "Z = " + detail::number_text(Z) + ", wide depth = " + detail::number_text(-den));
  const T xw = (wide.fx * r1t + wide.skew * r2t - (wide.fx * R(0, 2) + wide.skew * R(1, 2)) * Z) / den + wide.cx;
  const T yw = (wide.fy * r2t - wide.fy * R(1, 2) * Z) / den + wide.cy;
  return {xw, yw};
}

/// The wide-view pixel of the same point with the wide camera's distortion:
/// the ideal point of ideal_wide_position() mapped back to normalised
/// coordinates (A⁻¹), distorted, and mapped through A again (the pixel that
/// wide.project(M_w) gives). Same errors.
template <class T>
[[nodiscard]] Eigen::Matrix<T, 2, 1> wide_position(const camera::PinholeCamera<T>& wide, const WideFromNarrow<T>& xf,
                                                   T Z) {
  const Eigen::Matrix<T, 2, 1> ideal = ideal_wide_position(wide.intrinsics(), xf, Z);
  if (!wide.has_distortion()) return ideal;
  // A⁻¹ of the ideal pixel is the undistorted normalised point (x, y) = M_w,xy / M_w,z.
  return wide.pixel_from_normalised(wide.distort(wide.normalised_from_pixel(ideal)));
}

/// A wide and a narrow camera on one eye with their Eq. 2 transform and the
/// depth range [z_min, z_max] (narrow-camera depth) the pair works over.
///
/// The constructor checks that the views overlap over that range: the
/// narrow optical axis from z_min to z_max must stay in front of the wide
/// camera and inside the wide image (for the ideal projection, a segment;
/// with distortion the distorted end points and 16 points between them are
/// checked too). Throws InvalidArgument otherwise, naming the depth that leaves the view.
template <class T = double>
class WideNarrowPair {
 public:
  using Vector2 = Eigen::Matrix<T, 2, 1>;

  WideNarrowPair(camera::PinholeCamera<T> wide, camera::PinholeCamera<T> narrow, const WideFromNarrow<T>& xf,
                 T z_min = T(0.2), T z_max = T(10))
      : wide_(std::move(wide)), narrow_(std::move(narrow)), xf_(xf), z_min_(z_min), z_max_(z_max) {
    const std::string where = "foveation::WideNarrowPair";
    if (!(std::isfinite(z_min) && std::isfinite(z_max) && z_min > T(0) && z_max >= z_min))
      throw InvalidArgument(where + ": the depth range must satisfy 0 < z_min <= z_max, both finite", {},
                            detail::number_text(z_min) + " .. " + detail::number_text(z_max));
    constexpr int kSamples = 18;
    for (int i = 0; i < kSamples; ++i) {
      // geometric spacing: the image moves fastest at small Z
      const T Z = z_min * std::pow(z_max / z_min, T(i) / T(kSamples - 1));
      if (!(xf_.wide_depth_on_axis(Z) > T(0)))
        throw InvalidArgument(where + ": the cameras do not overlap: the narrow optical axis is behind the wide "
                                      "camera at this depth",
                              {}, "Z = " + detail::number_text(Z));
      const Vector2 uv = wide_position(wide_, xf_, Z);
      if (!wide_.in_image(uv, T(-0.5)))
        throw InvalidArgument(where + ": the cameras do not overlap: the narrow optical axis leaves the wide image at "
                                      "this depth",
                              {},
                              "Z = " + detail::number_text(Z) + ", wide pixel (" + detail::number_text(uv.x()) +
                                  ", " + detail::number_text(uv.y()) + ")");
    }
  }
  /// From a rig: cameras `wide` and `narrow` (indices), on the same eye.
  static WideNarrowPair from_rig(const camera::Rig<T>& rig, std::size_t wide, std::size_t narrow, T z_min = T(0.2),
                                 T z_max = T(10)) {
    if (rig.camera(wide).eye != rig.camera(narrow).eye)
      throw InvalidArgument("foveation::WideNarrowPair::from_rig: the wide and the narrow camera are on different eyes",
                            {}, rig.camera(wide).name + ", " + rig.camera(narrow).name);
    return WideNarrowPair(rig.camera(wide).model, rig.camera(narrow).model, WideFromNarrow<T>::from_rig(rig, wide, narrow),
                          z_min, z_max);
  }

  [[nodiscard]] const camera::PinholeCamera<T>& wide() const { return wide_; }
  [[nodiscard]] const camera::PinholeCamera<T>& narrow() const { return narrow_; }
  [[nodiscard]] const WideFromNarrow<T>& wide_from_narrow() const { return xf_; }
  [[nodiscard]] T z_min() const { return z_min_; }
  [[nodiscard]] T z_max() const { return z_max_; }
  /// Where the narrow principal point sits in the wide view at narrow depth
  /// Z: the wide-view target of the gaze controller (distorted pixel).
  [[nodiscard]] Vector2 wide_target(T Z) const { return wide_position(wide_, xf_, Z); }
  /// The same without the wide camera's distortion (Eqs. 7'–8').
  [[nodiscard]] Vector2 ideal_wide_target(T Z) const { return ideal_wide_position(wide_.intrinsics(), xf_, Z); }
  /// The narrow principal point (x0n, y0n): where the object is to appear.
  [[nodiscard]] Vector2 narrow_principal_point() const { return {narrow_.cx(), narrow_.cy()}; }

 private:
  camera::PinholeCamera<T> wide_, narrow_;
  WideFromNarrow<T> xf_;
  T z_min_, z_max_;
};

}  // namespace horopter::foveation
